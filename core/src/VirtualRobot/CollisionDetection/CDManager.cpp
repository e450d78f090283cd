#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <limits>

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
    : checker_(checker ? std::move(checker) : CollisionChecker::getGlobalCollisionChecker())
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

bool CDManager::isInCollision()
{
    for (const GroupPair& pair : allPairs())
        if (checker_->checkCollision(modelsOf(pair.a), modelsOf(pair.b)))
            return true;
    return false;
}

float CDManager::getDistance(Eigen::Vector3f& p1, Eigen::Vector3f& p2)
{
    float best = std::numeric_limits<float>::infinity();
    Eigen::Vector3f q1, q2;
    for (const GroupPair& pair : allPairs())
    {
        const float d = checker_->calculateDistance(modelsOf(pair.a), modelsOf(pair.b), q1, q2);
        if (d < best)
        {
            best = d;
            p1 = q1;
            p2 = q2;
        }
    }
    return best;
}

float CDManager::getDistance()
{
    Eigen::Vector3f p1, p2;
    return getDistance(p1, p2);
}

} // namespace VirtualRobot
