#include "planning_session.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>

#include <simox/core/exception.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/planning/path_shortcutting.hpp>
#include <simox/planning/planner.hpp>
#include <simox/planning/problem_definition.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/visualization/planning_drawing.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <tuple>

namespace simox::viewer
{

namespace
{

VirtualRobot::RobotNodeSetPtr findSet(const VirtualRobot::RobotPtr& robot, const std::string& name)
{
    if (!robot)
        throw simox::Exception("planning: no robot given");
    VirtualRobot::RobotNodeSetPtr set = robot->getRobotNodeSet(name);
    if (!set)
        throw simox::Exception("planning: robot '" + robot->getName() + "' has no node set '" +
                               name + "'");
    return set;
}

PlanOutcome failed(planning::PlannerStatus::Code code, const std::string& message)
{
    PlanOutcome outcome;
    outcome.status.code = code;
    outcome.status.message = message;
    return outcome;
}

} // namespace

std::string PlanOutcome::summary(const std::string& planner) const
{
    std::ostringstream out;
    out << planner << ": " << status.toString();
    if (solved())
        out << " in " << std::lround(timeMs) << " ms, " << path.size() << " states, length "
            << length;
    return out.str();
}

PlanningSession::PlanningSession(VirtualRobot::ScenePtr scene, VirtualRobot::RobotPtr robot,
                                 const std::string& setName, const plugin::Config& config,
                                 const tool::ScenePlanningOptions& options)
    : scene_(std::move(scene)), robot_(std::move(robot)), set_(findSet(robot_, setName)),
      config_(config), registry_(plugin::discoverPlugins(config))
{
    if (!scene_)
    {
        // A robot file: the robot alone (its pairs with itself).
        scene_ = std::make_shared<VirtualRobot::Scene>(robot_->getName());
        scene_->addRobot(robot_);
    }
    else if (!scene_->hasRobot(robot_))
        throw simox::Exception("planning: robot '" + robot_->getName() + "' is not in scene '" +
                               scene_->getName() + "'");
    setup_ = tool::makeScenePlanning(*scene_, robot_, set_,
                                     VirtualRobot::CollisionChecker::fromConfig(config_), options);
}

const planning::StateSpace& PlanningSession::space() const
{
    return setup_.information->space();
}

std::vector<std::string> PlanningSession::configurationNames() const
{
    std::vector<std::string> names;
    for (const VirtualRobot::RobotConfigPtr& config : scene_->getRobotConfigs(robot_))
        names.push_back(config->getName());
    return names;
}

planning::State PlanningSession::stateOf(const model::RobotData& data) const
{
    planning::State state(static_cast<Eigen::Index>(setup_.joints.size()));
    for (std::size_t i = 0; i < setup_.joints.size(); ++i)
        state[static_cast<Eigen::Index>(i)] =
            model::jointValue(robot_->model(), data, setup_.joints[i]);
    return state;
}

planning::State PlanningSession::configuration(const std::string& name) const
{
    const VirtualRobot::RobotConfigPtr config = scene_->getRobotConfig(robot_->getName(), name);
    if (!config)
    {
        std::string known;
        for (const std::string& c : configurationNames())
            known += (known.empty() ? "" : ", ") + c;
        throw simox::Exception("planning: no configuration '" + name + "' of robot '" +
                               robot_->getName() + "'; known: " +
                               (known.empty() ? "(none)" : known));
    }
    model::RobotData data = robot_->data();
    for (const VirtualRobot::RobotNodePtr& node : config->getNodes())
    {
        const model::JointIndex joint = robot_->model().node(node->getIndex()).jointIndex;
        if (joint != model::kNoIndex)
            data.q[joint] = config->getConfig(node->getName());
    }
    return stateOf(data);
}

planning::State PlanningSession::currentState() const
{
    return stateOf(robot_->data());
}

std::string PlanningSession::whyInvalid(const planning::State& state) const
{
    if (state.size() != static_cast<Eigen::Index>(setup_.joints.size()))
        return "has " + std::to_string(state.size()) + " values, expected " +
               std::to_string(setup_.joints.size());
    return setup_.whyInvalid(state);
}

std::vector<std::string> PlanningSession::planners() const
{
    std::vector<std::string> names = registry_.names(planning::Planner::kPluginKind);
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    return names;
}

PlanOutcome PlanningSession::plan(const PlanRequest& request, const std::atomic<bool>* cancel)
{
    using Code = planning::PlannerStatus::Code;
    path_.clear();
    if (!(request.timeLimitSeconds > 0.0) || !std::isfinite(request.timeLimitSeconds))
        return failed(Code::InvalidRequest, "the time limit must be > 0 s, got " +
                                                std::to_string(request.timeLimitSeconds));
    for (const auto& [what, state, code] :
         {std::tuple{"start", &request.start, Code::InvalidStart},
          std::tuple{"goal", &request.goal, Code::InvalidGoal}})
    {
        const std::string why = whyInvalid(*state);
        if (why != "is valid")
            return failed(code, std::string("the ") + what + " " + why);
    }
    std::shared_ptr<planning::Planner> planner;
    try
    {
        planner = plugin::createConfigured<planning::Planner>(registry_, config_, request.planner);
        if (planner->hasParam("seed"))
            planner->setParam("seed", static_cast<std::int64_t>(request.seed));
        planner->setup(setup_.information);
    }
    catch (const std::exception& e)
    {
        return failed(Code::Error, e.what());
    }
    planning::TerminationCondition termination =
        planning::TerminationCondition::afterSeconds(request.timeLimitSeconds);
    if (cancel)
        termination.stopRequested = [cancel] { return cancel->load(); };
    planning::PlannerResult result;
    try
    {
        result = planner->solve(
            planning::ProblemDefinition::between(space(), request.start, request.goal),
            termination);
    }
    catch (const std::exception& e)
    {
        return failed(Code::Error, e.what());
    }
    PlanOutcome outcome;
    outcome.status = result.status;
    outcome.timeMs = result.stats.timeMs;
    if (!result.status.solved())
        return outcome;
    outcome.path = result.path;
    if (request.shortcutAttempts > 0)
    {
        planning::ShortcutOptions shortcut;
        shortcut.attempts = request.shortcutAttempts;
        shortcut.seed = request.seed;
        outcome.path = planning::shortcutPath(*setup_.information, outcome.path, shortcut);
    }
    outcome.length = planning::pathLength(space(), outcome.path);
    path_ = outcome.path;
    return outcome;
}

planning::State PlanningSession::stateAt(double t) const
{
    if (path_.empty())
        throw simox::Exception("planning: no path to play back (plan first)");
    return planning::pathStateAt(space(), path_, std::clamp(t, 0.0, 1.0));
}

void PlanningSession::apply(const planning::State& state) const
{
    if (state.size() != static_cast<Eigen::Index>(setup_.joints.size()))
        throw simox::Exception("planning: expected " + std::to_string(setup_.joints.size()) +
                               " joint values, got " + std::to_string(state.size()));
    set_->setJointValues(Eigen::VectorXf(state.cast<float>()));
}

void PlanningSession::drawPath(visualization::DrawList& list) const
{
    const VirtualRobot::RobotNodePtr tcp = set_->getTCP();
    if (path_.empty() || !tcp)
        return;
    visualization::PathStyle style;
    style.nodeRadius = 8.0;
    visualization::addTcpTrace(list, robot_->model(), robot_->data(), setup_.joints,
                               tcp->getIndex(), path_, style);
}

} // namespace simox::viewer
