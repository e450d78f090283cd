#pragma once
// What the planning panel does, without the GUI: one robot's node set in a scene (or a robot on
// its own) made ready for planning (makeScenePlanning, as `simox plan` does); the scene's
// configurations as states of the set; the planners the plugin registry found; a plan with a time
// limit and a seed; the path played back at t in [0, 1] and its TCP trace for the view.

#include "scene_planning.hpp"

#include <VirtualRobot/VirtualRobot.h>

#include <simox/planning/path.hpp>
#include <simox/planning/planner_status.hpp>
#include <simox/planning/state_space.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <simox/visualization/draw_list.hpp>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

namespace simox::viewer
{

/// One plan: which planner, from where to where, how long it may take.
struct PlanRequest
{
    /// A name of PlanningSession::planners() ("birrt", "rrt", "ompl", ...).
    std::string planner = "birrt";
    planning::State start;
    planning::State goal;
    /// Wall-clock seconds for the planner (> 0).
    double timeLimitSeconds = 5.0;
    /// Given to planners that declare a "seed" parameter; the shortcut's seed too.
    std::uint64_t seed = 0;
    /// Shortcut attempts on a solved path (0: the planner's path as it is).
    int shortcutAttempts = 100;
};

/// What a plan gave: the status, the planner's time, and the (shortcut) path.
struct PlanOutcome
{
    planning::PlannerStatus status;
    /// The planner's solve(), in milliseconds (the shortcut not included).
    double timeMs = 0.0;
    /// Start to goal; empty without a solution.
    planning::Path path;
    /// The path's length in the joint space's metric (0 without a path).
    double length = 0.0;
    bool solved() const { return status.solved(); }
    /// "birrt: Exact solution in 12.3 ms, 5 states, length 1.23" (or the status' reason).
    std::string summary(const std::string& planner) const;
};

class PlanningSession
{
  public:
    /// Plans `setName` of `robot` among everything else of `scene` (null: the robot alone).
    /// Plugins and the collision backend come from `config` (as the `simox` tool reads it).
    /// Throws simox::Exception (or tool::UsageError) for an unknown set or a set with a fixed
    /// node.
    PlanningSession(VirtualRobot::ScenePtr scene, VirtualRobot::RobotPtr robot,
                    const std::string& setName, const plugin::Config& config,
                    const tool::ScenePlanningOptions& options = {});

    const VirtualRobot::RobotPtr& robot() const { return robot_; }
    const VirtualRobot::RobotNodeSetPtr& nodeSet() const { return set_; }
    /// The set's joints, in its order (a state's dimensions).
    const std::vector<model::NodeIndex>& joints() const { return setup_.joints; }
    const planning::StateSpace& space() const;

    /// The scene's configurations of the robot, in the file's order (empty without a scene).
    std::vector<std::string> configurationNames() const;
    /// The set's values in configuration `name` (joints the configuration leaves out keep the
    /// robot's current values). Throws simox::Exception naming the known ones for an unknown
    /// name.
    planning::State configuration(const std::string& name) const;
    /// The set's current values on the robot (the joint sliders' values).
    planning::State currentState() const;
    /// "is valid", "is out of the joint limits" or "is in collision (A with B)".
    std::string whyInvalid(const planning::State& state) const;

    /// Every planner the registry found (built-in and plugins), sorted.
    std::vector<std::string> planners() const;

    /// Runs the request's planner (bounded by its time limit, or sooner when `cancel` turns
    /// true), shortcuts a solution and keeps it as path(). An invalid start or goal, an unknown
    /// planner or a bad time limit give an InvalidStart / InvalidGoal / Error status, never an
    /// exception. Not to be called from two threads at once; the robot is not touched, so the
    /// GUI may keep moving it meanwhile.
    PlanOutcome plan(const PlanRequest& request, const std::atomic<bool>* cancel = nullptr);

    /// The last solved path (empty before one, or after a plan without a solution).
    const planning::Path& path() const { return path_; }
    void clearPath() { path_.clear(); }
    /// The path's state at fraction t of its length (clamped to [0, 1]). Throws
    /// simox::Exception when there is no path.
    planning::State stateAt(double t) const;
    /// Sets the robot's joints of the set to `state` (as the sliders do).
    void apply(const planning::State& state) const;

    /// The path's TCP trace (and a marker at each of its states) into `list`; nothing without a
    /// path or when the set has no TCP.
    void drawPath(visualization::DrawList& list) const;

  private:
    planning::State stateOf(const model::RobotData& data) const;

    VirtualRobot::ScenePtr scene_;
    VirtualRobot::RobotPtr robot_;
    VirtualRobot::RobotNodeSetPtr set_;
    plugin::Config config_;
    plugin::PluginRegistry registry_;
    tool::ScenePlanning setup_;
    planning::Path path_;
};

} // namespace simox::viewer
