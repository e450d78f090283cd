#pragma once
// A scene made ready for planning one robot's node set: the collision world (the robot moves,
// the rest stands at its poses), the pairs that can change, the validity checker and the space
// information. Shared by `simox plan`, `simox demo` and the viewer's planning panel so all check
// the same pairs.

#include <VirtualRobot/VirtualRobot.h>

#include <simox/collision/collision_world.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>
#include <simox/planning/space_information.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::tool
{

struct ScenePlanningOptions
{
    /// Leave out the robot's pairs with itself (coarse models whose links overlap).
    bool selfCollision = true;
    /// An object the end effector `endEffector` may touch (the grasped one).
    VirtualRobot::ManipulationObjectPtr graspedObject;
    std::string endEffector;
    /// The motion validator's step in the joint space's metric.
    double resolution = 0.05;
};

struct ScenePlanning
{
    collision::CollisionWorldPtr world;
    collision::PairSet pairs;
    std::vector<model::NodeIndex> joints;
    std::shared_ptr<planning::RobotStateValidityChecker> validity;
    std::shared_ptr<planning::SpaceInformation> information;

    /// Why `state` is not valid: "is out of the joint limits" or "is in collision (A with B)".
    std::string whyInvalid(const planning::State& state) const;
};

/// The IK solver that samples goal configurations for grasps: the config's [ik-solver] backend,
/// else lm when the plugin is there (random restarts: 100 % on ArmarIII's arm and torso in
/// bench_kinematics), else the built-in GenericIK (jacobian). The config's options applied.
std::shared_ptr<const ik::IkSolverPlugin> goalIkSolver(plugin::PluginRegistry& registry,
                                                       const plugin::Config& config);

/// Only pairs in which a body moves with the set's joints are checked (a base on a table
/// stands still). Throws UsageError for a node set with a fixed node.
ScenePlanning makeScenePlanning(const VirtualRobot::Scene& scene,
                                const VirtualRobot::RobotPtr& robot,
                                const VirtualRobot::RobotNodeSetPtr& set,
                                const VirtualRobot::CollisionCheckerPtr& checker,
                                const ScenePlanningOptions& options);

} // namespace simox::tool
