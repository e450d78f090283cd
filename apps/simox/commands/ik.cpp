// simox ik ROBOT --rns NAME --target X Y Z QW QX QY QZ [--solver NAME] [--seed S] [--json]
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"
#include "option_values.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/math/pose.hpp>
#include <simox/plugin/plugin_discovery.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <charconv>
#include <iostream>
#include <random>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp =
    R"(usage: simox ik ROBOT --rns NAME --target X Y Z QW QX QY QZ [--solver NAME] [--seed S]
                [--restarts N] [--pos-tol MM] [--rot-tol RAD] [--data-path DIR] [--json]

Solves the inverse kinematics of node set NAME for a TCP pose in the robot's base frame
(position in mm, unit quaternion w x y z). The search starts at the robot's initial joint
values; --seed S > 0 starts from a random configuration drawn with seed S instead.
--solver picks an ik-solver plugin (default: the config's [ik-solver] backend, else
"jacobian"); --restarts allows random restarts (default 20). Success needs position error
< --pos-tol (0.1 mm) and orientation error < --rot-tol (1e-3 rad) within the joint limits,
checked by forward kinematics. Exit code 0 on success, 1 when no solution was found.
With --json: {"success", "q" (node-set order), "pos_error_mm", "rot_error_rad", "time_us",
"solver", "iterations", "attempts"}.
)";

} // namespace

int runIk(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string file, setName, solverName;
    std::vector<double> target;
    long seed = 0;
    int restarts = 20;
    double posTol = 0.1, rotTol = 1e-3;
    const auto& rest = options.rest;
    auto value = [&](std::size_t& i, const std::string& option) -> const std::string& {
        if (i + 1 >= rest.size())
            throw UsageError(option + " needs a value");
        return rest[++i];
    };
    for (std::size_t i = 0; i < rest.size(); ++i)
    {
        const std::string& a = rest[i];
        if (a == "--rns")
            setName = value(i, a);
        else if (a == "--solver")
            solverName = value(i, a);
        else if (a == "--seed")
            seed = parseIntegerOption<long>(a, value(i, a));
        else if (a == "--restarts")
            restarts = parseIntegerOption<int>(a, value(i, a), 0);
        else if (a == "--pos-tol")
            posTol = parseNumberOption(a, value(i, a), NumberRange::positive());
        else if (a == "--rot-tol")
            rotTol = parseNumberOption(a, value(i, a), NumberRange::positive());
        else if (a == "--target")
        {
            for (int k = 0; k < 7; ++k)
                target.push_back(parseNumberOption("--target", value(i, a)));
        }
        else if (a.rfind("--", 0) == 0)
            throw UsageError("ik: unknown option '" + a + "'");
        else if (file.empty())
            file = a;
        else
            throw UsageError("ik: unexpected argument '" + a + "'");
    }
    if (file.empty())
        throw UsageError("ik: which robot? (simox ik ROBOT --rns NAME --target X Y Z QW QX QY QZ)");
    if (setName.empty())
        throw UsageError("ik: --rns NAME is required");
    if (target.size() != 7)
        throw UsageError("ik: --target needs 7 numbers (X Y Z QW QX QY QZ)");
    const Eigen::Quaterniond rotation(target[3], target[4], target[5], target[6]);
    if (std::abs(rotation.norm() - 1.0) > 1e-3)
        throw UsageError("ik: the target quaternion is not a unit quaternion (norm " +
                         std::to_string(rotation.norm()) + ")");

    const plugin::Config config = loadToolConfig(options);
    if (solverName.empty())
        solverName = config.backend(ik::IkSolverPlugin::kPluginKind);
    if (solverName.empty())
        solverName = "jacobian";
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    std::shared_ptr<ik::IkSolverPlugin> solver =
        plugin::createConfigured<ik::IkSolverPlugin>(registry, config, solverName);

    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(file, VirtualRobot::RobotIO::eStructure);
    const model::RobotModel& model = robot->model();
    const model::NodeSetSpec* set = model.findNodeSet(setName);
    if (!set)
        throw UsageError("ik: the robot has no node set '" + setName + "'");
    // Targets are in the base frame; the engine's poses are global.
    const Pose targetInBase = math::translation(Eigen::Vector3d(target[0], target[1], target[2])) *
                              math::rotation(rotation.normalized().toRotationMatrix());
    ik::IkProblem problem =
        ik::makeIkProblem(model, robot->data(), *set, robot->data().basePose * targetInBase);
    if (seed > 0)
    {
        std::mt19937_64 random(static_cast<std::uint64_t>(seed));
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (Eigen::Index i = 0; i < problem.seed.size(); ++i)
        {
            const double span = problem.upperLimits[i] - problem.lowerLimits[i];
            const double u = unit(random);
            if (std::isfinite(span)) // a free joint's translation has no range: it keeps its value
                problem.seed[i] = problem.lowerLimits[i] + span * u;
        }
    }
    problem.positionTolerance = posTol;
    problem.orientationTolerance = rotTol;
    problem.maxIterations = 500 * (restarts + 1);
    problem.maxRestarts = restarts;
    problem.randomSeed = static_cast<std::uint64_t>(seed);

    const auto start = std::chrono::steady_clock::now();
    const ik::IkResult result = solver->solve(problem);
    const double timeUs = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();

    if (options.json)
    {
        nlohmann::json q = nlohmann::json::array();
        for (Eigen::Index i = 0; i < result.q.size(); ++i)
            q.push_back(result.q[i]);
        std::cout << jsonText(nlohmann::json{{"success", result.success},
                                    {"q", q},
                                    {"pos_error_mm", result.positionError},
                                    {"rot_error_rad", result.orientationError},
                                    {"time_us", timeUs},
                                    {"solver", solverName},
                                    {"iterations", result.iterations},
                                    {"attempts", result.attempts},
                                    {"message", result.message}})
                  << '\n';
    }
    else
    {
        std::cout << (result.success ? "solved" : "no solution") << " (" << solverName << ", " << result.iterations
                  << " iterations, " << result.attempts << " attempts, " << timeUs << " us)\n"
                  << "position error " << result.positionError << " mm, orientation error "
                  << result.orientationError << " rad\n";
        if (!result.message.empty())
            std::cout << result.message << '\n';
        // One value per column: a multi-DoF joint prints its chart (translation, rotation vector).
        const kinematics::JointGroup group(model, set->nodes);
        for (std::size_t i = 0; i < set->nodes.size() && result.q.size() == group.size(); ++i)
        {
            const Eigen::Index first = group.column[i];
            const Eigen::Index end = i + 1 < set->nodes.size() ? group.column[i + 1] : group.size();
            std::cout << "  " << model.node(set->nodes[i]).name << " =";
            for (Eigen::Index k = first; k < end; ++k)
                std::cout << ' ' << result.q[k];
            std::cout << '\n';
        }
    }
    return result.success ? 0 : 1;
}

} // namespace simox::tool
