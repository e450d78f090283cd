// bench_planning [--problem DIR] [--planner NAME[:ALGORITHM] [--param KEY=VALUE]...]...
//                [--runs K] [--json]
//                [--resolution R] [--dense-step S] [--time-limit S] [--queries N]
//                [--shortcut-attempts N] [--no-baseline] [--validator discrete|clearance]
//                [--min-clearance MM] [--per-query]
//
// The 50 start/goal pairs of DIR/queries.csv (default ../shared/bench/planning: the Panda in front
// of a 5-board shelf) solved by each planner the registry finds (`birrt`, `rrt`, a plugin's;
// `ompl:RRTConnect` is the `ompl` plugin with algorithm = RRTConnect; --param sets a parameter of
// the --planner before it, its row named "NAME KEY=VALUE"), each query under a time
// limit (10 s) with a fixed seed per query and run. Validity: the engine's collision world (the
// Panda's 9 boxes against the 5 shelf boxes, no self-collision, as the bench says) through a
// RobotStateValidityChecker on the 7 arm joints; motions through the SpaceInformation's motion
// validator at --resolution (default 0.005 x the joint box's diagonal, 0.065185 rad: the states
// the baseline's setStateValidityCheckingResolution(0.005) checks). Per planner: solved count, median / mean / p95 time (over every
// run, unsolved ones at the time they took), collision checks per solve, raw and shortcut
// (shortcutPath, 100 attempts) path length in rad (sum of Euclidean joint distances), the
// shortcut time; every returned and shortcut path re-checked here every --dense-step rad
// (failures counted; must be 0). --validator clearance checks motions with the
// ClearanceMotionValidator (distance queries of the collision world over RobotClearance's
// lever-arm bounds; motions closer than --min-clearance, 1 mm, to the shelf are refused) instead
// of the discrete one; the baseline keeps OMPL's. --per-query prints each query's time, checks
// and status on stderr.
//
// Baseline in the same run (with OMPL and FCL): OMPL's RRTConnect through og::SimpleSetup with
// OMPL's DiscreteMotionValidator at setStateValidityCheckingResolution(0.005) (0.0652 rad, the
// bench's rule) and a validity checker on raw FCL: each of the 9 Panda boxes an fcl::Box at its
// link pose from the engine's forward kinematics, each shelf board an fcl::Box, every box pair
// with overlapping AABBs tested by fcl::collide, stopping at the first hit. Its length after
// OMPL's simplifySolution() stands in the shortcut columns.
//
// --json prints {"planners": {NAME: {queries, solved, median_ms, mean_ms, p95_ms, checks_median,
// length_raw_median, length_shortcut_median, shortcut_ms_median, recheck_failures}}, "baseline":
// {...}, "resolution": R, "dense_step": S, ...}; otherwise a table. Progress goes to stderr.

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/XML/SceneIO.h>
#include <simox/collision/collision_world.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/planning/clearance_motion_validator.hpp>
#include <simox/planning/joint_state_space.hpp>
#include <simox/planning/path.hpp>
#include <simox/planning/path_shortcutting.hpp>
#include <simox/planning/planner.hpp>
#include <simox/planning/robot_clearance.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include "bench_timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#ifdef SIMOX_BENCH_OMPL_FCL
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#endif

namespace
{

using namespace simox;
using planning::Path;
using planning::State;
using simox::bench::Clock;
using simox::bench::nsSince;

struct Query
{
    int id = 0;
    State start;
    State goal;
};

std::vector<Query> readQueries(const std::filesystem::path& file, int dof)
{
    std::ifstream in(file);
    if (!in)
        throw Exception("bench_planning: cannot read " + file.string());
    std::string line;
    std::getline(in, line); // header: id,kind,start_compartment,goal_compartment,start_q*,goal_q*,..
    std::vector<Query> queries;
    int lineNumber = 1;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (line.empty())
            continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream cells(line);
        Query q;
        double kind = 0, startCompartment = 0, goalCompartment = 0;
        cells >> q.id >> kind >> startCompartment >> goalCompartment;
        q.start.resize(dof);
        q.goal.resize(dof);
        for (int j = 0; j < dof; ++j)
            cells >> q.start[j];
        for (int j = 0; j < dof; ++j)
            cells >> q.goal[j];
        if (!cells)
            throw Exception(file.string() + ":" + std::to_string(lineNumber) + ": expected " +
                            std::to_string(4 + 2 * dof) + " numbers");
        queries.push_back(std::move(q));
    }
    return queries;
}

/// One run of one query.
struct Outcome
{
    bool solved = false;
    double ms = 0.0;
    double checks = 0.0;
    double lengthRaw = 0.0;
    double lengthShortcut = 0.0;
    double shortcutMs = 0.0;
    /// The returned or the shortcut path failed the dense re-check.
    bool recheckFailed = false;
    bool rawFailed = false;
};

struct Summary
{
    std::string name;
    std::size_t queries = 0;
    std::size_t solved = 0;
    double medianMs = 0, meanMs = 0, p95Ms = 0;
    double checksMedian = 0, lengthRawMedian = 0, lengthShortcutMedian = 0, shortcutMsMedian = 0;
    std::size_t recheckFailures = 0;
    /// Of those, the planner's own path (the rest: only the shortcut one).
    std::size_t rawFailures = 0;
};

double percentile(std::vector<double> values, double p)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

Summary summarize(const std::string& name, const std::vector<Outcome>& outcomes)
{
    Summary s;
    s.name = name;
    s.queries = outcomes.size();
    std::vector<double> ms, checks, raw, shortcut, shortcutMs;
    for (const Outcome& o : outcomes)
    {
        ms.push_back(o.ms);
        s.recheckFailures += o.recheckFailed ? 1 : 0;
        s.rawFailures += o.rawFailed ? 1 : 0;
        if (!o.solved)
            continue;
        ++s.solved;
        checks.push_back(o.checks);
        raw.push_back(o.lengthRaw);
        shortcut.push_back(o.lengthShortcut);
        shortcutMs.push_back(o.shortcutMs);
    }
    s.medianMs = bench::median(ms);
    s.meanMs = ms.empty() ? 0.0 : std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    s.p95Ms = percentile(ms, 0.95);
    s.checksMedian = bench::median(checks);
    s.lengthRawMedian = bench::median(raw);
    s.lengthShortcutMedian = bench::median(shortcut);
    s.shortcutMsMedian = bench::median(shortcutMs);
    return s;
}

/// The benchmark's own dense check: every state `step` rad apart (unweighted joint distance)
/// along each segment, by the checker itself (limits and the collision world).
bool denselyValid(const planning::StateSpace& space, const planning::StateValidityChecker& checker,
                  const Path& path, double step)
{
    if (path.empty())
        return false;
    State s;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const double length = space.unweightedDistance(path[i], path[i + 1]);
        const long n = std::max(1L, static_cast<long>(std::ceil(length / step)));
        for (long k = 0; k <= n; ++k)
        {
            space.interpolate(path[i], path[i + 1], static_cast<double>(k) / static_cast<double>(n), s);
            if (!space.satisfiesBounds(s) || !checker.isValid(s))
                return false;
        }
    }
    return true;
}

/// What every planner of the run shares: the scene's world, the checker, the space.
struct Setup
{
    VirtualRobot::ScenePtr scene;
    VirtualRobot::RobotPtr robot;
    std::vector<model::NodeIndex> arm;
    collision::CollisionWorldPtr world;
    std::shared_ptr<const planning::StateSpace> space;
    std::shared_ptr<const planning::RobotStateValidityChecker> checker;
    std::shared_ptr<const planning::SpaceInformation> si;
    /// The motion validator's resolution (rad).
    double resolution = 0.0;
};

Setup makeSetup(const std::filesystem::path& problem, double resolution, bool certified,
                double minClearance)
{
    Setup setup;
    setup.scene = VirtualRobot::SceneIO::loadScene((problem / "shelf_scene.xml").string());
    setup.robot = setup.scene->getRobots().at(0);
    const model::RobotModel& model = setup.robot->model();
    setup.arm = model.findNodeSet("Arm")->nodes;
    collision::CollisionWorldBuilder builder(std::make_shared<const collision::PqpBackend>());
    builder.setRobot(setup.robot->modelPtr());
    for (const VirtualRobot::ObstaclePtr& obstacle : setup.scene->getObstacles())
        builder.addObstacle(obstacle->getName(), obstacle->getCollisionModel()->getTriMeshModel(),
                            math::fromMatrix4f(obstacle->getGlobalPose()));
    setup.world = builder.build();
    // The robot against the shelf; no self-collision (the bench's rule).
    collision::PairSet pairs =
        setup.world->pairsBetween(setup.world->robotBodies(), setup.world->environmentBodies());
    model::RobotData reference = setup.robot->data();
    reference.enforceJointLimits = false;
    setup.checker = std::make_shared<planning::RobotStateValidityChecker>(setup.world, setup.arm,
                                                                          reference, pairs);
    setup.space = planning::jointStateSpace(model, setup.arm);
    if (!(resolution > 0.0))
    {
        // OMPL's setStateValidityCheckingResolution(0.005): that fraction of the space's
        // maximum extent (the diagonal of the joint box), exactly as the baseline's.
        resolution = 0.005 * (setup.space->upper() - setup.space->lower()).norm();
    }
    setup.resolution = resolution;
    if (certified)
        setup.si = std::make_shared<planning::SpaceInformation>(
            setup.space, setup.checker,
            std::make_shared<planning::ClearanceMotionValidator>(
                setup.space, setup.checker,
                std::make_shared<planning::RobotClearance>(setup.checker), resolution,
                minClearance));
    else
        setup.si =
            std::make_shared<planning::SpaceInformation>(setup.space, setup.checker, resolution);
    return setup;
}

struct Options
{
    std::filesystem::path problem = std::filesystem::path(SIMOX_SHARED_DIR) / "bench/planning";
    std::vector<std::string> planners;
    /// The --param settings of each planner (as given, KEY=VALUE).
    std::vector<std::vector<std::string>> plannerParams;
    int runs = 1;
    bool json = false;
    /// 0: 0.005 x the space's maximum extent (0.0652 rad), the baseline's rule.
    double resolution = 0.0;
    double denseStep = 0.002;
    double timeLimit = 10.0;
    std::size_t queries = 0;
    int shortcutAttempts = 100;
    bool baseline = true;
    bool certified = false;
    double minClearance = 1.0;
    /// One line per query on stderr: id, status, time, checks (--per-query).
    bool perQuery = false;
};

std::uint64_t seedOf(const Query& query, int run)
{
    return 1 + static_cast<std::uint64_t>(query.id) + 1000u * static_cast<std::uint64_t>(run);
}

std::vector<Outcome> runPlanner(const std::string& spec, const std::vector<std::string>& settings,
                                plugin::PluginRegistry& registry, const Setup& setup,
                                const std::vector<Query>& queries, const Options& options)
{
    const std::size_t colon = spec.find(':');
    const std::string name = spec.substr(0, colon);
    std::shared_ptr<planning::Planner> planner = registry.create<planning::Planner>(name);
    planning::Planner::ParamMap params;
    if (colon != std::string::npos)
        params["algorithm"] = spec.substr(colon + 1);
    if (planner->hasParam("log_level"))
        params["log_level"] = std::string("error");
    for (const std::string& setting : settings)
    {
        const std::size_t eq = setting.find('=');
        const std::string value = setting.substr(eq + 1);
        char* end = nullptr;
        const double number = std::strtod(value.c_str(), &end);
        if (!value.empty() && end && *end == '\0')
            params[setting.substr(0, eq)] = number;
        else
            params[setting.substr(0, eq)] = value;
    }
    planner->setup(setup.si, params);
    std::vector<Outcome> outcomes;
    for (int run = 0; run < options.runs; ++run)
        for (const Query& query : queries)
        {
            std::cerr << "\r" << spec << ": run " << run + 1 << "/" << options.runs << ", query "
                      << query.id << "   " << std::flush;
            const std::uint64_t seed = seedOf(query, run);
            planner->setParam("seed", static_cast<std::int64_t>(seed));
            const Clock::time_point began = Clock::now();
            const planning::PlannerResult result = planner->solve(
                planning::ProblemDefinition::between(*setup.space, query.start, query.goal),
                planning::TerminationCondition::afterSeconds(options.timeLimit));
            Outcome o;
            o.ms = nsSince(began) / 1e6;
            o.solved = result.status.code == planning::PlannerStatus::Code::ExactSolution;
            if (!o.solved)
            {
                if (result.status.code != planning::PlannerStatus::Code::Timeout)
                    std::cerr << "\n" << spec << " query " << query.id << ": "
                              << result.status.toString() << "\n";
                outcomes.push_back(o);
                continue;
            }
            o.checks = static_cast<double>(result.stats.statesChecked);
            if (options.perQuery)
            {
                // The states of the final re-check of the returned path (the rest: the search).
                planning::CheckCounter recheck;
                planning::firstInvalidSegment(*setup.si, result.path, setup.si->recheckResolution(),
                                              &recheck);
                std::cerr << "\n" << spec << " query " << query.id << ": " << o.ms << " ms, "
                          << result.stats.statesChecked << " checks (" << recheck.states
                          << " in the path's re-check), " << result.stats.iterations
                          << " iterations, " << result.status.toString() << "\n";
            }
            o.lengthRaw = planning::pathLength(*setup.space, result.path, false);
            planning::ShortcutOptions shortcut;
            shortcut.attempts = options.shortcutAttempts;
            shortcut.seed = seed;
            const Clock::time_point shortcutBegan = Clock::now();
            const Path shorter = planning::shortcutPath(*setup.si, result.path, shortcut);
            o.shortcutMs = nsSince(shortcutBegan) / 1e6;
            o.lengthShortcut = planning::pathLength(*setup.space, shorter, false);
            o.rawFailed =
                !denselyValid(*setup.space, *setup.checker, result.path, options.denseStep);
            o.recheckFailed =
                o.rawFailed ||
                !denselyValid(*setup.space, *setup.checker, shorter, options.denseStep);
            outcomes.push_back(o);
        }
    std::cerr << "\r" << std::string(60, ' ') << "\r";
    return outcomes;
}

#ifdef SIMOX_BENCH_OMPL_FCL
namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Raw FCL on the bench's boxes, poses from the engine's forward kinematics.
class FclShelfChecker final : public ob::StateValidityChecker
{
  public:
    FclShelfChecker(const ob::SpaceInformationPtr& si, const Setup& setup)
        : ob::StateValidityChecker(si), model_(setup.robot->model()), arm_(setup.arm),
          data_(setup.robot->data())
    {
        data_.enforceJointLimits = false;
        for (model::NodeIndex node = 0; node < static_cast<model::NodeIndex>(model_.numberOfNodes());
             ++node)
            for (const geometry::PlacedPrimitive& primitive : model_.node(node).collision.primitives)
                if (const auto* box = std::get_if<geometry::Box>(&primitive.shape))
                    links_.push_back({node, primitive.pose,
                                      std::make_unique<fcl::CollisionObjectd>(
                                          std::make_shared<fcl::Boxd>(box->width, box->height,
                                                                      box->depth))});
        for (const VirtualRobot::ObstaclePtr& obstacle : setup.scene->getObstacles())
        {
            const simox::Pose pose = math::fromMatrix4f(obstacle->getGlobalPose());
            for (const geometry::PlacedPrimitive& primitive : obstacle->getPrimitives())
                if (const auto* box = std::get_if<geometry::Box>(&primitive.shape))
                {
                    auto object = std::make_unique<fcl::CollisionObjectd>(
                        std::make_shared<fcl::Boxd>(box->width, box->height, box->depth));
                    object->setTransform(pose * primitive.pose);
                    object->computeAABB();
                    shelf_.push_back(std::move(object));
                }
        }
        if (links_.size() != 9 || shelf_.size() != 5)
            throw Exception("bench_planning: expected 9 Panda boxes and 5 shelf boxes, got " +
                            std::to_string(links_.size()) + " and " + std::to_string(shelf_.size()));
    }

    bool isValid(const ob::State* state) const override
    {
        ++checks;
        if (!si_->satisfiesBounds(state))
            return false;
        const double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
        Eigen::VectorXd q(static_cast<Eigen::Index>(arm_.size()));
        for (Eigen::Index j = 0; j < q.size(); ++j)
            q[j] = values[j];
        model::setJointValues(model_, data_, arm_, q);
        for (const Link& link : links_)
        {
            link.object->setTransform(data_.globalPose(link.node) * link.local);
            link.object->computeAABB();
            for (const auto& board : shelf_)
            {
                if (!link.object->getAABB().overlap(board->getAABB()))
                    continue;
                fcl::CollisionRequestd request;
                fcl::CollisionResultd result;
                if (fcl::collide(link.object.get(), board.get(), request, result) > 0)
                    return false;
            }
        }
        return true;
    }

    mutable std::size_t checks = 0;

  private:
    struct Link
    {
        model::NodeIndex node;
        simox::Pose local;
        std::unique_ptr<fcl::CollisionObjectd> object;
    };
    const model::RobotModel& model_;
    std::vector<model::NodeIndex> arm_;
    mutable model::RobotData data_;
    std::vector<Link> links_;
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> shelf_;
};

std::vector<Outcome> runBaseline(const Setup& setup, const std::vector<Query>& queries,
                                 const Options& options, std::size_t& validityDisagreements)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::vector<Outcome> outcomes;
    const int dof = static_cast<int>(setup.arm.size());
    for (int run = 0; run < options.runs; ++run)
        for (const Query& query : queries)
        {
            std::cerr << "\rOMPL RRTConnect + FCL: run " << run + 1 << "/" << options.runs
                      << ", query " << query.id << "   " << std::flush;
            // Every generator of this query is made after the reseed (OMPL warns that earlier
            // ones keep their sequences).
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seedOf(query, run)));
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dof));
            ob::RealVectorBounds bounds(static_cast<unsigned>(dof));
            for (int j = 0; j < dof; ++j)
            {
                bounds.setLow(static_cast<unsigned>(j), setup.space->lower()[j]);
                bounds.setHigh(static_cast<unsigned>(j), setup.space->upper()[j]);
            }
            space->setBounds(bounds);
            // OMPL's objects made as SimpleSetup makes them, in the order the ompl plugin makes
            // its own (space information, problem, planner; the simplifier after the solve), so
            // that both draw the same random numbers: with the same seed they grow the same
            // trees wherever their checks agree, and the two rows compare the layers, not two
            // searches. (SimpleSetup makes its PathSimplifier, which takes a seed, first.)
            auto si = std::make_shared<ob::SpaceInformation>(space);
            auto checker = std::make_shared<FclShelfChecker>(si, setup);
            si->setStateValidityChecker(checker);
            si->setStateValidityCheckingResolution(0.005);
            si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> start(space), goal(space);
            for (int j = 0; j < dof; ++j)
            {
                start[static_cast<unsigned>(j)] = query.start[j];
                goal[static_cast<unsigned>(j)] = query.goal[j];
            }
            pdef->setStartAndGoalStates(start, goal);
            auto planner = std::make_shared<og::RRTConnect>(si);
            planner->setProblemDefinition(pdef);
            planner->setup();
            // The two checkers must agree on the ends (both valid).
            validityDisagreements += (checker->isValid(start.get()) != setup.checker->isValid(query.start)) ? 1 : 0;
            validityDisagreements += (checker->isValid(goal.get()) != setup.checker->isValid(query.goal)) ? 1 : 0;
            checker->checks = 0;
            Outcome o;
            const Clock::time_point began = Clock::now();
            const ob::PlannerStatus status =
                planner->solve(ob::timedPlannerTerminationCondition(options.timeLimit));
            o.ms = nsSince(began) / 1e6;
            o.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
            if (!o.solved)
            {
                outcomes.push_back(o);
                continue;
            }
            o.checks = static_cast<double>(checker->checks);
            if (options.perQuery)
                std::cerr << "\nOMPL RRTConnect + FCL query " << query.id << ": " << o.ms
                          << " ms, " << checker->checks << " checks\n";
            auto toPath = [&](const og::PathGeometric& path)
            {
                Path states;
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                {
                    State s(dof);
                    const double* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
                    for (int j = 0; j < dof; ++j)
                        s[j] = v[j];
                    states.push_back(s);
                }
                return states;
            };
            auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
            const Path raw = toPath(solution);
            o.lengthRaw = planning::pathLength(*setup.space, raw, false);
            // SimpleSetup::simplifySolution() with no time limit: simplifyMax.
            const Clock::time_point simplifyBegan = Clock::now();
            og::PathSimplifier(si, pdef->getGoal()).simplifyMax(solution);
            o.shortcutMs = nsSince(simplifyBegan) / 1e6;
            const Path simplified = toPath(solution);
            o.lengthShortcut = planning::pathLength(*setup.space, simplified, false);
            o.rawFailed = !denselyValid(*setup.space, *setup.checker, raw, options.denseStep);
            o.recheckFailed =
                o.rawFailed ||
                !denselyValid(*setup.space, *setup.checker, simplified, options.denseStep);
            outcomes.push_back(o);
        }
    std::cerr << "\r" << std::string(60, ' ') << "\r";
    return outcomes;
}
#endif

void printJson(const Summary& s, const char* indent)
{
    std::printf("%s\"queries\": %zu, \"solved\": %zu, \"median_ms\": %.3f, \"mean_ms\": %.3f, "
                "\"p95_ms\": %.3f, \"checks_median\": %.0f, \"length_raw_median\": %.3f, "
                "\"length_shortcut_median\": %.3f, \"shortcut_ms_median\": %.3f, "
                "\"recheck_failures\": %zu, \"recheck_failures_raw\": %zu",
                indent, s.queries, s.solved, s.medianMs, s.meanMs, s.p95Ms, s.checksMedian,
                s.lengthRawMedian, s.lengthShortcutMedian, s.shortcutMsMedian, s.recheckFailures,
                s.rawFailures);
}

void printRow(const Summary& s, double baselineMedian)
{
    std::printf("%-26s %4zu/%-4zu %9.2f %9.2f %9.2f %9.0f %8.2f %8.2f %8.2f %3zu/%-3zu %8s\n",
                s.name.c_str(), s.solved, s.queries, s.medianMs, s.meanMs, s.p95Ms, s.checksMedian,
                s.lengthRawMedian, s.lengthShortcutMedian, s.shortcutMsMedian, s.rawFailures,
                s.recheckFailures, baselineMedian > 0 ? (std::to_string(s.medianMs / baselineMedian).substr(0, 5) + "x").c_str()
                                   : "-");
}

} // namespace

int main(int argc, char** argv)
{
    Options options;
    auto usage = []
    {
        std::cerr << "usage: bench_planning [--problem DIR] [--planner NAME[:ALGORITHM] "
                     "[--param KEY=VALUE]...]... "
                     "[--runs K] [--json] [--resolution R] [--dense-step S] [--time-limit S] "
                     "[--queries N] [--shortcut-attempts N] [--no-baseline] "
                     "[--validator discrete|clearance] [--min-clearance MM] [--per-query]\n";
        return 2;
    };
    try
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const bool hasValue = i + 1 < argc;
            if (arg == "--json")
                options.json = true;
            else if (arg == "--no-baseline")
                options.baseline = false;
            else if (arg == "--per-query")
                options.perQuery = true;
            else if (arg == "--problem" && hasValue)
                options.problem = argv[++i];
            else if (arg == "--planner" && hasValue)
            {
                options.planners.push_back(argv[++i]);
                options.plannerParams.emplace_back();
            }
            else if (arg == "--param" && hasValue && !options.planners.empty() &&
                     std::string(argv[i + 1]).find('=') != std::string::npos &&
                     std::string(argv[i + 1]).find('=') > 0)
                options.plannerParams.back().push_back(argv[++i]);
            else if (arg == "--runs" && hasValue)
                options.runs = std::stoi(argv[++i]);
            else if (arg == "--resolution" && hasValue)
                options.resolution = std::stod(argv[++i]);
            else if (arg == "--dense-step" && hasValue)
                options.denseStep = std::stod(argv[++i]);
            else if (arg == "--time-limit" && hasValue)
                options.timeLimit = std::stod(argv[++i]);
            else if (arg == "--queries" && hasValue)
                options.queries = std::stoul(argv[++i]);
            else if (arg == "--validator" && hasValue)
            {
                const std::string kind = argv[++i];
                if (kind != "discrete" && kind != "clearance")
                    return usage();
                options.certified = kind == "clearance";
            }
            else if (arg == "--min-clearance" && hasValue)
                options.minClearance = std::stod(argv[++i]);
            else if (arg == "--shortcut-attempts" && hasValue)
                options.shortcutAttempts = std::stoi(argv[++i]);
            else
                return usage();
        }
    }
    catch (const std::exception&)
    {
        return usage();
    }
    if (options.runs < 1 || !(options.resolution >= 0) || !(options.denseStep > 0) ||
        !(options.timeLimit > 0) || !(options.minClearance > 0))
        return usage();
    if (options.planners.empty())
    {
        options.planners = {"birrt", "ompl:RRTConnect"};
        options.plannerParams.assign(2, {});
    }
    try
    {
        if (!std::filesystem::exists(options.problem / "queries.csv"))
        {
            std::cerr << "bench_planning: " << options.problem / "queries.csv"
                      << " is missing; nothing to measure\n";
            return 1;
        }
        const Setup setup = makeSetup(options.problem, options.resolution, options.certified,
                                      options.minClearance);
        options.resolution = setup.resolution;
        std::vector<Query> queries =
            readQueries(options.problem / "queries.csv", static_cast<int>(setup.arm.size()));
        if (options.queries > 0 && queries.size() > options.queries)
            queries.resize(options.queries);
        for (const Query& q : queries)
            if (!setup.checker->isValid(q.start) || !setup.checker->isValid(q.goal))
                throw Exception("bench_planning: query " + std::to_string(q.id) +
                                " has an invalid start or goal in the engine's world");
        plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config{});

        std::vector<Summary> summaries;
        for (std::size_t i = 0; i < options.planners.size(); ++i)
        {
            std::string row = options.planners[i] + (options.certified ? " [clearance]" : "");
            for (const std::string& setting : options.plannerParams[i])
                row += " " + setting;
            summaries.push_back(summarize(row, runPlanner(options.planners[i],
                                                          options.plannerParams[i], registry,
                                                          setup, queries, options)));
        }
        Summary baseline;
        bool haveBaseline = false;
        std::size_t disagreements = 0;
#ifdef SIMOX_BENCH_OMPL_FCL
        if (options.baseline)
        {
            baseline = summarize("OMPL RRTConnect + FCL", runBaseline(setup, queries, options, disagreements));
            haveBaseline = true;
        }
#else
        if (options.baseline)
            std::cerr << "bench_planning: built without OMPL and FCL; the baseline (OMPL's "
                         "RRTConnect on raw FCL) is skipped\n";
#endif
        if (options.json)
        {
            std::printf("{\n  \"problem\": \"%s\", \"resolution\": %.9g, \"dense_step\": %.6g, "
                        "\"time_limit_s\": %.6g, \"runs\": %d, \"shortcut_attempts\": %d,\n",
                        options.problem.string().c_str(), options.resolution, options.denseStep,
                        options.timeLimit, options.runs, options.shortcutAttempts);
            std::printf("  \"planners\": {\n");
            for (std::size_t i = 0; i < summaries.size(); ++i)
            {
                std::printf("    \"%s\": {", summaries[i].name.c_str());
                printJson(summaries[i], "");
                std::printf("}%s\n", i + 1 < summaries.size() ? "," : "");
            }
            std::printf("  },\n  \"baseline\": ");
            if (haveBaseline)
            {
                std::printf("{\"name\": \"ompl RRTConnect + fcl\", ");
                printJson(baseline, "");
                std::printf(", \"validity_disagreements\": %zu}\n", disagreements);
            }
            else
                std::printf("null\n");
            std::printf("}\n");
        }
        else
        {
            std::printf("Panda shelf, %zu queries x %d run(s), %.0f s limit, resolution %.4g rad, "
                        "dense re-check every %.4g rad; times over every run, the rest over the "
                        "solved ones\n",
                        queries.size(), options.runs, options.timeLimit, options.resolution,
                        options.denseStep);
            std::printf("%-26s %9s %9s %9s %9s %9s %8s %8s %8s %6s %8s\n", "planner", "solved",
                        "med ms", "mean ms", "p95 ms", "checks", "len raw", "len sc", "sc ms",
                        "raw/all", "x base");
            const double reference = haveBaseline ? baseline.medianMs : 0.0;
            for (const Summary& s : summaries)
                printRow(s, reference);
            if (haveBaseline)
            {
                printRow(baseline, reference);
                std::printf("(baseline: 'len sc' and 'sc ms' are OMPL's simplifySolution; start/goal "
                            "validity disagreements between raw FCL and the world: %zu)\n",
                            disagreements);
            }
        }
        std::size_t failures = 0;
        for (const Summary& s : summaries)
            failures += s.recheckFailures;
        return failures == 0 ? 0 : 3;
    }
    catch (const std::exception& e)
    {
        std::cerr << "bench_planning: " << e.what() << "\n";
        return 1;
    }
}
