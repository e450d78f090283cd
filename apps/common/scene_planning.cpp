#include "scene_planning.hpp"

#include "command_line.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>

#include <simox/planning/joint_state_space.hpp>
#include <simox/plugin/plugin_options.hpp>

namespace simox::tool
{

namespace
{

/// Every checked pair of `world` in which at least one body moves with `joints`.
std::vector<collision::BodyPair> movingPairs(const collision::CollisionWorld& world,
                                             const model::RobotModel& model,
                                             const std::vector<model::NodeIndex>& joints)
{
    std::vector<model::NodeIndex> moved;
    for (std::size_t n = 0; n < model.numberOfNodes(); ++n)
        for (model::NodeIndex joint : joints)
            if (model.isAncestorOrSelf(joint, static_cast<model::NodeIndex>(n)))
            {
                moved.push_back(static_cast<model::NodeIndex>(n));
                break;
            }
    const collision::BodyGroup movers = world.bodiesOfNodes(moved);
    std::vector<collision::BodyPair> pairs;
    for (const collision::BodyPair& pair : world.allPairs().pairs())
        if (movers.contains(pair.first) || movers.contains(pair.second))
            pairs.push_back(pair);
    return pairs;
}

} // namespace

ScenePlanning makeScenePlanning(const VirtualRobot::Scene& scene,
                                const VirtualRobot::RobotPtr& robot,
                                const VirtualRobot::RobotNodeSetPtr& set,
                                const VirtualRobot::CollisionCheckerPtr& checker,
                                const ScenePlanningOptions& options)
{
    ScenePlanning planning;
    for (const VirtualRobot::RobotNodePtr& node : set->getAllRobotNodes())
    {
        if (robot->model().node(node->getIndex()).jointIndex == model::kNoIndex)
            throw UsageError("node '" + node->getName() + "' of set '" + set->getName() +
                             "' is fixed; plan over joints only");
        planning.joints.push_back(node->getIndex());
    }
    planning.world = VirtualRobot::buildCollisionWorld(scene, checker->getBackend(), robot->getName());
    const collision::CollisionWorld& world = *planning.world;
    std::vector<collision::BodyPair> pairs = movingPairs(world, robot->model(), planning.joints);

    auto drop = [&](auto&& leaveOut)
    {
        std::vector<collision::BodyPair> kept;
        for (const collision::BodyPair& pair : pairs)
            if (!leaveOut(pair))
                kept.push_back(pair);
        pairs = std::move(kept);
    };
    if (!options.selfCollision)
    {
        const collision::BodyGroup links = world.robotBodies();
        drop([&](const collision::BodyPair& p)
             { return links.contains(p.first) && links.contains(p.second); });
    }
    if (options.graspedObject)
    {
        const VirtualRobot::EndEffectorPtr eef = robot->getEndEffector(options.endEffector);
        if (!eef)
            throw UsageError("robot '" + robot->getName() + "' has no end effector '" +
                             options.endEffector + "'");
        std::vector<model::NodeIndex> hand;
        for (const VirtualRobot::RobotNodePtr& node : eef->getAllNodes())
            hand.push_back(node->getIndex());
        const collision::BodyGroup handBodies = world.bodiesOfNodes(hand);
        const collision::BodyIndex object = world.findBody(options.graspedObject->getName());
        drop([&](const collision::BodyPair& p)
             {
                 return (p.first == object && handBodies.contains(p.second)) ||
                        (p.second == object && handBodies.contains(p.first));
             });
    }
    planning.pairs = collision::PairSet(world.numberOfBodies(), std::move(pairs));
    planning.validity = std::make_shared<planning::RobotStateValidityChecker>(
        planning.world, planning.joints, robot->data(), planning.pairs);
    planning.information = std::make_shared<planning::SpaceInformation>(
        planning::jointStateSpace(robot->model(), planning.joints), planning.validity,
        options.resolution);
    return planning;
}

std::shared_ptr<const ik::IkSolverPlugin> goalIkSolver(plugin::PluginRegistry& registry,
                                                       const plugin::Config& config)
{
    const std::string configured = config.backend(ik::IkSolverPlugin::kPluginKind);
    const std::string name = !configured.empty()                                 ? configured
                             : registry.contains(ik::IkSolverPlugin::kPluginKind, "lm") ? "lm"
                                                                                    : "jacobian";
    return plugin::createConfigured<ik::IkSolverPlugin>(registry, config, name);
}

std::string ScenePlanning::whyInvalid(const planning::State& state) const
{
    if (!validity->withinLimits(state))
        return "is out of the joint limits";
    collision::WorldCollisionRequest request;
    request.stopAtFirst = true;
    request.scope.pairs = &pairs;
    const collision::WorldCollisionResult hits = world->collide(validity->dataAt(state), request);
    if (hits.pairs.empty())
        return "is valid";
    return "is in collision (" + world->body(hits.pairs.front().first).name + " with " +
           world->body(hits.pairs.front().second).name + ")";
}

} // namespace simox::tool
