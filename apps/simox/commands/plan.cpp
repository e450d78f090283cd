// simox plan SCENE.xml --rns SET [...]: a collision-free motion of one robot of a scene, by any
// planner the registry found (built-in, ompl, a third party's), shortcut and written out.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"
#include "option_values.hpp"
#include "scene_planning.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/math/pose.hpp>
#include <simox/planning/ik_goal_sampler.hpp>
#include <simox/planning/joint_state_space.hpp>
#include <simox/planning/path.hpp>
#include <simox/planning/path_shortcutting.hpp>
#include <simox/planning/planner.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_options.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp =
    R"(usage: simox plan SCENE.xml --rns SET [--robot NAME]
                  [--start CONFIG | --start-q V,V,...]
                  (--goal CONFIG | --goal-q V,V,... | --grasp OBJECT:GRASP)
                  [--planner NAME] [--param KEY=VALUE ...] [--seed N] [--time-limit S]
                  [--resolution R] [--shortcut N] [--no-self-collision] [-o OUT.xml] [--json]
                  [--data-path DIR] [--config FILE]

Plans a collision-free motion of the joints of node set SET of the scene's robot NAME (the
first robot by default) from the start (a configuration of the scene, the values V in radians
or mm in the set's order, or the robot's current values) to the goal (a configuration, values,
or a grasp of a manipulation object of the scene, reached by IK). Everything else in the scene
stands still: pairs in which no body moves with SET's joints (a base on a table) are not
checked; --no-self-collision leaves out the robot's pairs with itself (for coarse models whose
links overlap, as the Panda boxes of ../shared/bench). Every path is re-checked at a quarter of --resolution (the edge-checking step in the
joint space's metric, default 0.05) and shortcut N times (default 100; 0: not at all).

--planner takes any planner the registry found: rrt, birrt (default; ik-rrt with --grasp),
ik-rrt, ompl:ALGORITHM (e.g. ompl:RRTConnect), or a plugin's name. --param sets one of its
declared parameters (simox config lists them); the config's [planner.NAME] table applies first.
With --grasp the goal configurations come from IK: the config's [ik-solver], else lm when
present, else the built-in jacobian. --time-limit is in wall-clock seconds (default 10). -o writes the scene with the path added as a
<Trajectory> (atomically).

Exit status: 0 solved, 1 no solution within the limit, 2 bad input. --json prints {"status",
"planner", "time_ms", "states_checked", "iterations", "path": [[v, ...], ...] (after
shortcutting), "length_raw", "length_shortcut", "shortcut_ms", "resolution"}.
)";

std::vector<double> parseValueList(const std::string& option, const std::string& text)
{
    std::vector<double> values;
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ','))
        values.push_back(parseNumberOption(option, item));
    if (values.empty())
        throw UsageError(option + ": expected comma-separated values, got '" + text + "'");
    return values;
}

plugin::OptionValue parseParamValue(const std::string& text)
{
    if (text == "true")
        return true;
    if (text == "false")
        return false;
    // The whole text as an integer, else as a finite number (C locale, no hex floats), else a
    // string: the plugin's declared parameter then checks the type and range.
    const char* end = text.data() + text.size();
    std::int64_t integer = 0;
    if (const auto r = std::from_chars(text.data(), end, integer); r.ec == std::errc() && r.ptr == end)
        return integer;
    double number = 0.0;
    if (const auto r = std::from_chars(text.data(), end, number);
        r.ec == std::errc() && r.ptr == end && std::isfinite(number))
        return number;
    return text;
}

/// The scene configuration `name` of `robot`, or the values of `list`, as the set's state.
planning::State configurationState(const VirtualRobot::Scene& scene,
                                   const VirtualRobot::RobotPtr& robot,
                                   const VirtualRobot::RobotNodeSetPtr& set,
                                   const std::string& option, const std::string& name,
                                   const std::vector<double>& list)
{
    const std::size_t size = set->getSize();
    planning::State state(static_cast<Eigen::Index>(size));
    if (!list.empty())
    {
        if (list.size() != size)
            throw UsageError(option + ": the node set '" + set->getName() + "' has " +
                             std::to_string(size) + " joints, got " +
                             std::to_string(list.size()) + " values");
        for (std::size_t i = 0; i < size; ++i)
            state[static_cast<Eigen::Index>(i)] = list[i];
        return state;
    }
    model::RobotData data = robot->data();
    if (!name.empty())
    {
        const VirtualRobot::RobotConfigPtr config = scene.getRobotConfig(robot->getName(), name);
        if (!config)
        {
            std::string known;
            for (const auto& c : scene.getRobotConfigs(robot))
                known += (known.empty() ? "" : ", ") + c->getName();
            throw UsageError(option + ": the scene has no configuration '" + name +
                             "' of robot '" + robot->getName() + "'; it has: " +
                             (known.empty() ? "(none)" : known));
        }
        for (const VirtualRobot::RobotNodePtr& node : config->getNodes())
        {
            const model::NodeIndex index = node->getIndex();
            if (robot->model().node(index).jointIndex != model::kNoIndex)
                data.q[robot->model().node(index).jointIndex] = config->getConfig(node->getName());
        }
    }
    std::size_t i = 0;
    for (const VirtualRobot::RobotNodePtr& node : set->getAllRobotNodes())
        state[static_cast<Eigen::Index>(i++)] = model::jointValue(robot->model(), data, node->getIndex());
    return state;
}

std::string describeState(const planning::State& state)
{
    std::ostringstream out;
    for (Eigen::Index i = 0; i < state.size(); ++i)
        out << (i ? ", " : "") << state[i];
    return out.str();
}

} // namespace

int runPlan(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string file, robotName, setName, startName, goalName, graspText, plannerText, output;
    std::vector<double> startList, goalList;
    std::vector<std::pair<std::string, plugin::OptionValue>> params;
    double timeLimit = 10.0, resolution = 0.05;
    long long seed = 0;
    bool seedGiven = false;
    bool selfCollision = true;
    int shortcutAttempts = 100;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        auto value = [&](const char* what) -> std::string
        {
            if (i + 1 >= options.rest.size())
                throw UsageError("plan: " + a + " needs " + what);
            return options.rest[++i];
        };
        if (a == "--robot")
            robotName = value("a robot name");
        else if (a == "--rns")
            setName = value("a node set name");
        else if (a == "--start")
            startName = value("a configuration name");
        else if (a == "--start-q")
            startList = parseValueList("--start-q", value("values"));
        else if (a == "--goal")
            goalName = value("a configuration name");
        else if (a == "--goal-q")
            goalList = parseValueList("--goal-q", value("values"));
        else if (a == "--grasp")
            graspText = value("OBJECT:GRASP");
        else if (a == "--planner")
            plannerText = value("a planner name");
        else if (a == "--param")
        {
            const std::string text = value("KEY=VALUE");
            const auto eq = text.find('=');
            if (eq == std::string::npos || eq == 0)
                throw UsageError("plan: --param expects KEY=VALUE, got '" + text + "'");
            params.emplace_back(text.substr(0, eq), parseParamValue(text.substr(eq + 1)));
        }
        else if (a == "--seed")
        {
            seed = parseIntegerOption<long long>("--seed", value("a number"), 0);
            seedGiven = true;
        }
        else if (a == "--time-limit")
        {
            timeLimit = parseNumberOption("--time-limit", value("seconds"), NumberRange::positive());
        }
        else if (a == "--resolution")
        {
            resolution = parseNumberOption("--resolution", value("a step"), NumberRange::positive());
        }
        else if (a == "--shortcut")
        {
            shortcutAttempts = parseIntegerOption<int>("--shortcut", value("a count"), 0, 1000000);
        }
        else if (a == "--no-self-collision")
            selfCollision = false;
        else if (a == "-o" || a == "--output")
            output = value("a file");
        else if (a.rfind("-", 0) == 0)
            throw UsageError("plan: unknown option '" + a + "'");
        else if (file.empty())
            file = a;
        else
            throw UsageError("plan: unexpected argument '" + a + "'");
    }
    if (file.empty())
        throw UsageError("plan: which scene? (simox plan SCENE.xml --rns SET ...)");
    if (setName.empty())
        throw UsageError("plan: --rns SET names the joints to plan for");
    if (!startName.empty() && !startList.empty())
        throw UsageError("plan: give --start or --start-q, not both");
    const int goals = !goalName.empty() + !goalList.empty() + !graspText.empty();
    if (goals != 1)
        throw UsageError("plan: give exactly one of --goal, --goal-q and --grasp");

    plugin::Config config = loadToolConfig(options);
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(file);
    if (scene->getRobots().empty())
        throw UsageError("plan: the scene " + file + " has no robot");
    VirtualRobot::RobotPtr robot =
        robotName.empty() ? scene->getRobots().front() : scene->getRobot(robotName);
    if (!robot)
        throw UsageError("plan: the scene has no robot '" + robotName + "'");
    VirtualRobot::RobotNodeSetPtr set = robot->getRobotNodeSet(setName);
    if (!set)
        throw UsageError("plan: robot '" + robot->getName() + "' has no node set '" + setName + "'");
    // With --grasp, the hand of the grasp's end effector may touch the grasped object.
    ScenePlanningOptions planningOptions;
    planningOptions.selfCollision = selfCollision;
    planningOptions.resolution = resolution;
    VirtualRobot::GraspPtr grasp;
    if (!graspText.empty())
    {
        const auto colon = graspText.find(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == graspText.size())
            throw UsageError("plan: --grasp expects OBJECT:GRASP, got '" + graspText + "'");
        const std::string objectName = graspText.substr(0, colon);
        const std::string graspName = graspText.substr(colon + 1);
        planningOptions.graspedObject = scene->getManipulationObject(objectName);
        if (!planningOptions.graspedObject)
            throw UsageError("plan: the scene has no manipulation object '" + objectName + "'");
        for (const VirtualRobot::GraspSetPtr& candidate : planningOptions.graspedObject->getGraspSets())
            if (!grasp && candidate->getGrasp(graspName))
            {
                grasp = candidate->getGrasp(graspName);
                planningOptions.endEffector = candidate->getEndEffector();
            }
        if (!grasp)
            throw UsageError("plan: object '" + objectName + "' has no grasp '" + graspName + "'");
    }
    const VirtualRobot::CollisionCheckerPtr checker = VirtualRobot::CollisionChecker::fromConfig(config);
    ScenePlanning setup;
    try
    {
        setup = makeScenePlanning(*scene, robot, set, checker, planningOptions);
    }
    catch (const UsageError& e)
    {
        throw UsageError(std::string("plan: ") + e.what());
    }
    const std::vector<model::NodeIndex>& joints = setup.joints;
    const auto& validity = setup.validity;
    const auto& information = setup.information;
    const planning::StateSpace& space = information->space();

    const planning::State start =
        configurationState(*scene, robot, set, "--start", startName, startList);
    auto requireValid = [&](const std::string& what, const planning::State& state)
    {
        if (!information->isValid(state))
            throw UsageError("plan: the " + what + " (" + describeState(state) + ") " +
                             setup.whyInvalid(state));
    };
    requireValid("start", start);

    // The goal: a state, or IK samples for a grasp.
    planning::ProblemDefinition problem;
    std::string defaultPlanner = "birrt";
    if (graspText.empty())
    {
        const planning::State goal =
            configurationState(*scene, robot, set, "--goal", goalName, goalList);
        requireValid("goal", goal);
        problem = planning::ProblemDefinition::between(space, start, goal);
    }
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    if (!graspText.empty())
    {
        defaultPlanner = "ik-rrt";
        const std::string graspName = grasp->getName();
        const VirtualRobot::ManipulationObjectPtr object = planningOptions.graspedObject;
        if (!set->getTCP())
            throw UsageError("plan: --grasp needs a TCP; node set '" + setName + "' has none");
        std::shared_ptr<const ik::IkSolverPlugin> solver = goalIkSolver(registry, config);
        planning::IkGoalSamplerOptions samplerOptions;
        samplerOptions.restarts = 20;
        samplerOptions.attemptsPerTarget = 20;
        auto sampler = std::make_shared<planning::IkGoalSampler>(
            solver, robot->modelPtr(), robot->data(), joints, set->getTCP()->getIndex(),
            std::vector<planning::IkGoalTarget>{
                {graspName, math::fromMatrix4f(grasp->getTcpPoseGlobal(object->getGlobalPose()))}},
            validity, samplerOptions);
        problem = planning::ProblemDefinition(start, sampler);
    }

    // The planner: NAME or ompl:ALGORITHM, the config's table, then --param and --seed.
    std::string plannerName = plannerText.empty() ? defaultPlanner : plannerText;
    std::string algorithm;
    if (const auto colon = plannerName.find(':'); colon != std::string::npos)
    {
        algorithm = plannerName.substr(colon + 1);
        plannerName = plannerName.substr(0, colon);
    }
    std::shared_ptr<planning::Planner> planner;
    try
    {
        planner = plugin::createConfigured<planning::Planner>(registry, config, plannerName);
    }
    catch (const simox::Exception& e)
    {
        throw UsageError("plan: " + e.message());
    }
    try
    {
        if (!algorithm.empty())
            planner->setParam("algorithm", std::string(algorithm));
        for (const auto& [key, value] : params)
            planner->setParam(key, value);
        if (seedGiven)
            planner->setParam("seed", static_cast<std::int64_t>(seed));
    }
    catch (const simox::Exception& e)
    {
        throw UsageError("plan: " + e.message());
    }
    planner->setup(information);

    // Progress on stderr once a plan takes longer than a second.
    const auto began = std::chrono::steady_clock::now();
    auto lastReport = began;
    planning::TerminationCondition termination = planning::TerminationCondition::afterSeconds(timeLimit);
    termination.stopRequested = [&]
    {
        const auto now = std::chrono::steady_clock::now();
        if (now - lastReport > std::chrono::milliseconds(500) &&
            now - began > std::chrono::seconds(1))
        {
            lastReport = now;
            std::fprintf(stderr, "\rplanning (%s): %.1f s of %.1f s", planner->name().c_str(),
                         std::chrono::duration<double>(now - began).count(), timeLimit);
        }
        return false;
    };
    const planning::PlannerResult result = planner->solve(problem, termination);
    if (lastReport != began)
        std::fprintf(stderr, "\n");

    planning::Path path = result.path;
    double shortcutMs = 0.0;
    const double lengthRaw = result.status.solved() ? planning::pathLength(space, path) : 0.0;
    if (result.status.solved() && shortcutAttempts > 0)
    {
        const auto shortcutBegan = std::chrono::steady_clock::now();
        planning::ShortcutOptions shortcut;
        shortcut.attempts = shortcutAttempts;
        shortcut.seed = static_cast<std::uint64_t>(seed);
        path = planning::shortcutPath(*information, path, shortcut);
        shortcutMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                               shortcutBegan)
                         .count();
        // The shortcut path passes the same re-check as the planner's.
        if (planning::firstInvalidSegment(*information, path, information->recheckResolution()))
            throw simox::Exception("plan: the shortcut path failed the re-check (a bug)");
    }
    const double lengthShortcut = result.status.solved() ? planning::pathLength(space, path) : 0.0;

    if (result.status.solved() && !output.empty())
    {
        auto trajectory = std::make_shared<VirtualRobot::Trajectory>(set, "plan");
        for (const planning::State& state : path)
            trajectory->addPoint(state.cast<float>());
        scene->addTrajectory(trajectory);
        if (!VirtualRobot::SceneIO::saveScene(scene, output))
            throw simox::Exception("plan: cannot write " + output);
    }

    const std::string shownName = algorithm.empty() ? plannerName : plannerName + ":" + algorithm;
    if (options.json)
    {
        nlohmann::json jsonPath = nlohmann::json::array();
        for (const planning::State& state : path)
            jsonPath.push_back(std::vector<double>(state.data(), state.data() + state.size()));
        nlohmann::json out{{"status", planning::PlannerStatus::codeName(result.status.code)},
                           {"message", result.status.message},
                           {"planner", shownName},
                           {"time_ms", result.stats.timeMs},
                           {"states_checked", result.stats.statesChecked},
                           {"iterations", result.stats.iterations},
                           {"path", jsonPath},
                           {"length_raw", lengthRaw},
                           {"length_shortcut", lengthShortcut},
                           {"shortcut_ms", shortcutMs},
                           {"resolution", resolution}};
        std::cout << jsonText(out) << '\n';
    }
    else
    {
        std::cout << shownName << ": " << result.status.toString() << " in " << result.stats.timeMs
                  << " ms (" << result.stats.statesChecked << " states checked)\n";
        if (result.status.solved())
            std::cout << "path: " << result.path.size() << " states, length " << lengthRaw
                      << "; after " << shortcutAttempts << " shortcuts " << path.size()
                      << " states, length " << lengthShortcut << " (" << shortcutMs << " ms)\n";
        if (result.status.solved() && !output.empty())
            std::cout << "written: " << output << '\n';
    }
    using Code = planning::PlannerStatus::Code;
    switch (result.status.code)
    {
    case Code::ExactSolution:
    case Code::ApproximateSolution:
        return 0;
    case Code::Timeout:
        return 1;
    case Code::InvalidGoal:
        // A goal sampler that found no IK solution: no solution, not a bad command line.
        return graspText.empty() ? 2 : 1;
    default:
        throw simox::Exception("plan: " + result.status.toString());
    }
}

} // namespace simox::tool
