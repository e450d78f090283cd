#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <limits>
#include <simox/plugin/config.hpp>

namespace VirtualRobot
{

namespace
{

using Group = std::vector<SceneObjectPtr>;

Group groupOf(const SceneObjectSetPtr& set)
{
    if (!set)
        throw VirtualRobotException("CDManager: expected a scene object set, got null");
    return set->getSceneObjects();
}

Group groupOf(const RobotNodeSetPtr& set)
{
    if (!set)
        throw VirtualRobotException("CDManager: expected a robot node set, got null");
    Group group;
    for (const RobotNodePtr& node : set->getAllRobotNodes())
        group.push_back(node);
    return group;
}

Group groupOf(const SceneObjectPtr& object)
{
    if (!object)
        throw VirtualRobotException("CDManager: expected a scene object, got null");
    return {object};
}

std::vector<CollisionModelPtr> modelsOf(const Group& group)
{
    std::vector<CollisionModelPtr> models;
    for (const SceneObjectPtr& object : group)
        if (object && object->getCollisionModel())
            models.push_back(object->getCollisionModel());
    return models;
}

} // namespace

CDManager::CDManager(CollisionCheckerPtr checker)
    : checker_(checker ? std::move(checker)
                       : CollisionChecker::fromConfig(simox::plugin::loadConfig(
                             simox::plugin::ConfigSearch::fromEnvironment())))
{
}

void CDManager::addCollisionModel(const SceneObjectSetPtr& set)
{
    sets_.push_back(groupOf(set));
}
void CDManager::addCollisionModel(const RobotNodeSetPtr& set)
{
    sets_.push_back(groupOf(set));
}
void CDManager::addCollisionModel(const SceneObjectPtr& object)
{
    sets_.push_back(groupOf(object));
}

void CDManager::addCollisionPair(const SceneObjectPtr& a, const SceneObjectPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const SceneObjectSetPtr& a, const SceneObjectSetPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const RobotNodeSetPtr& a, const RobotNodeSetPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const RobotNodeSetPtr& a, const SceneObjectSetPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const SceneObjectSetPtr& a, const RobotNodeSetPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const SceneObjectPtr& a, const SceneObjectSetPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const SceneObjectSetPtr& a, const SceneObjectPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const SceneObjectPtr& a, const RobotNodeSetPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}
void CDManager::addCollisionPair(const RobotNodeSetPtr& a, const SceneObjectPtr& b)
{
    pairs_.push_back({groupOf(a), groupOf(b)});
}

std::vector<CDManager::GroupPair> CDManager::allPairs() const
{
    std::vector<GroupPair> pairs = pairs_;
    for (std::size_t i = 0; i < sets_.size(); ++i)
        for (std::size_t j = i + 1; j < sets_.size(); ++j)
            pairs.push_back({sets_[i], sets_[j]});
    return pairs;
}

std::vector<CollisionChecker::ModelListPair> CDManager::modelLists() const
{
    std::vector<CollisionChecker::ModelListPair> lists;
    for (const GroupPair& pair : allPairs())
        lists.emplace_back(modelsOf(pair.a), modelsOf(pair.b));
    return lists;
}

bool CDManager::isInCollision()
{
    // Every registered pair in one query: one broadphase over all the models.
    return checker_->checkCollision(modelLists());
}

float CDManager::getDistance(Eigen::Vector3f& p1, Eigen::Vector3f& p2)
{
    return checker_->calculateDistance(modelLists(), p1, p2);
}

CDManager::PlanningWorld CDManager::planningWorld(const Robot& robot) const
{
    auto isRobotLink = [&](const SceneObjectPtr& object) -> const RobotNode*
    {
        const auto* node = dynamic_cast<const RobotNode*>(object.get());
        return node && node->getRobot().get() == &robot ? node : nullptr;
    };
    std::vector<SceneObjectPtr> obstacles;
    auto collect = [&](const Group& group)
    {
        for (const SceneObjectPtr& object : group)
            if (object && !isRobotLink(object) &&
                std::find(obstacles.begin(), obstacles.end(), object) == obstacles.end())
                obstacles.push_back(object);
    };
    const std::vector<GroupPair> pairs = allPairs();
    for (const GroupPair& pair : pairs)
    {
        collect(pair.a);
        collect(pair.b);
    }
    PlanningWorld result;
    result.world = buildCollisionWorld(robot, checker_->getBackend(), obstacles);
    const simox::collision::CollisionWorld& world = *result.world;
    auto bodiesOf = [&](const Group& group)
    {
        std::vector<simox::collision::BodyIndex> bodies;
        for (const SceneObjectPtr& object : group)
        {
            if (const RobotNode* node = isRobotLink(object))
            {
                const long body = world.linkBody(node->getIndex());
                if (body >= 0)
                    bodies.push_back(static_cast<simox::collision::BodyIndex>(body));
            }
            else if (object && object->getCollisionModel())
                bodies.push_back(world.findBody(object->getName()));
        }
        return simox::collision::BodyGroup(world.numberOfBodies(), std::move(bodies));
    };
    std::vector<simox::collision::BodyPair> checked;
    for (const GroupPair& pair : pairs)
    {
        const simox::collision::PairSet between =
            world.pairsBetween(bodiesOf(pair.a), bodiesOf(pair.b));
        checked.insert(checked.end(), between.pairs().begin(), between.pairs().end());
    }
    result.pairs = simox::collision::PairSet(world.numberOfBodies(), std::move(checked));
    return result;
}

float CDManager::getDistance()
{
    Eigen::Vector3f p1, p2;
    return getDistance(p1, p2);
}

} // namespace VirtualRobot
