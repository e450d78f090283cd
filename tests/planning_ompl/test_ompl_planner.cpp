// The `ompl` planner plugin through the registry: every algorithm on the 2-D maze with its narrow
// passage (the built-ins' problem), the checks counted in the statistics, wrapping dimensions,
// goal regions, termination by iterations and by callback, planner data, determinism by seed, a
// bad algorithm name, and selection and tuning by a TOML config.
#include "planning_test_support.hpp"

#include <simox/planning/path.hpp>
#include <simox/planning/planner.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <gtest/gtest.h>
#include <skip_policy.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

using simox::planning::Planner;
using simox::planning::PlannerStatus;
using simox::planning::ProblemDefinition;
using simox::planning::State;
using simox::planning::TerminationCondition;

namespace
{

const State kLeft = Eigen::Vector2d(1, 1);
const State kRight = Eigen::Vector2d(9, 9);

simox::plugin::PluginRegistry& registry()
{
    static simox::plugin::PluginRegistry instance =
        simox::plugin::discoverPlugins(simox::plugin::Config{});
    return instance;
}

std::shared_ptr<Planner> ompl(const std::string& algorithm)
{
    auto planner = registry().create<Planner>("ompl");
    planner->setParam("algorithm", algorithm);
    planner->setParam("log_level", std::string("error"));
    return planner;
}

#define SKIP_WITHOUT_OMPL()                                                                        \
    do                                                                                             \
    {                                                                                              \
        if (!SIMOX_HAVE_OMPL_PLUGIN)                                                               \
            SIMOX_SKIP_OR_FAIL("the ompl plugin is not built (OMPL not found)");                  \
    } while (false)

std::string errorOf(const std::function<void()>& call)
{
    try
    {
        call();
    }
    catch (const simox::Exception& e)
    {
        return e.what();
    }
    return "(no error)";
}

/// Every vertex's parent is an earlier-found vertex of the same tree, and following parents
/// ends at a root (no cycles).
void expectForest(const simox::planning::PlannerData& data)
{
    for (std::size_t v = 0; v < data.size(); ++v)
    {
        long at = static_cast<long>(v);
        std::size_t steps = 0;
        while (data.vertices[static_cast<std::size_t>(at)].parent >= 0 && steps <= data.size())
        {
            const long parent = data.vertices[static_cast<std::size_t>(at)].parent;
            ASSERT_LT(parent, static_cast<long>(data.size()));
            EXPECT_EQ(data.vertices[static_cast<std::size_t>(parent)].tree,
                      data.vertices[static_cast<std::size_t>(at)].tree);
            at = parent;
            ++steps;
        }
        ASSERT_LE(steps, data.size()) << "a cycle through vertex " << v;
    }
}

struct AlgorithmCase
{
    std::string algorithm;
    /// Wall-clock budget per solve; the anytime planners stop at their first solution.
    double seconds;
};

std::ostream& operator<<(std::ostream& out, const AlgorithmCase& c) { return out << c.algorithm; }

} // namespace

class EveryOmplAlgorithm : public testing::TestWithParam<AlgorithmCase>
{
};

TEST_P(EveryOmplAlgorithm, CrossesTheMazeThroughItsNarrowPassage)
{
    SKIP_WITHOUT_OMPL();
    auto planner = ompl(GetParam().algorithm);
    const auto si = simox::test::mazeSpace();
    planner->setup(si);
    for (std::int64_t seed = 1; seed <= 3; ++seed)
    {
        planner->setParam("seed", seed);
        const auto began = std::chrono::steady_clock::now();
        const auto result = planner->solve(kLeft, kRight, GetParam().seconds);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        ASSERT_TRUE(result.status.solved()) << GetParam().algorithm << " seed " << seed << ": "
                                            << result.status.toString();
        EXPECT_EQ(result.status.code, PlannerStatus::Code::ExactSolution);
        EXPECT_LE(seconds, GetParam().seconds + 0.5);
        EXPECT_EQ(result.path.front(), kLeft);
        EXPECT_EQ(result.path.back(), kRight);
        EXPECT_TRUE(simox::test::pathIsFree(result.path));
        bool passes = false;
        for (const State& s : simox::planning::densifyPath(si->space(), result.path, 0.01))
            passes = passes || (s[0] >= 4.5 && s[0] <= 5.5);
        EXPECT_TRUE(passes);
        EXPECT_GT(result.stats.statesChecked, 0u);
        EXPECT_GT(result.stats.iterations, 0u);
        const auto data = planner->plannerData();
        EXPECT_GT(data.size(), 1u);
        EXPECT_EQ(result.stats.vertices, 0u); // planner data on request only
        expectForest(data);
        // The start is a root of tree 0.
        bool startIsRoot = false;
        for (const auto& vertex : data.vertices)
            startIsRoot = startIsRoot || (vertex.state == kLeft && vertex.parent < 0 &&
                                          vertex.tree == 0);
        EXPECT_TRUE(startIsRoot);
    }
}

// RRTConnect, PRM and KPIECE1 within a few seconds; the others within 10 s (RRT* and BIT* are
// anytime planners, stopped at their first solution).
INSTANTIATE_TEST_SUITE_P(
    Ompl, EveryOmplAlgorithm,
    testing::Values(AlgorithmCase{"RRTConnect", 3.0}, AlgorithmCase{"PRM", 3.0},
                    AlgorithmCase{"KPIECE1", 3.0}, AlgorithmCase{"RRT", 10.0},
                    AlgorithmCase{"RRTstar", 10.0}, AlgorithmCase{"BITstar", 10.0},
                    AlgorithmCase{"InformedRRTstar", 10.0}, AlgorithmCase{"LazyRRT", 10.0},
                    AlgorithmCase{"PRMstar", 10.0}, AlgorithmCase{"LazyPRM", 10.0},
                    AlgorithmCase{"BKPIECE1", 10.0}, AlgorithmCase{"LBKPIECE1", 10.0},
                    AlgorithmCase{"EST", 10.0}, AlgorithmCase{"SBL", 10.0}),
    [](const testing::TestParamInfo<AlgorithmCase>& param) { return param.param.algorithm; });

TEST(OmplPlanner, CountsEveryCheckItMakesInTheStatistics)
{
    SKIP_WITHOUT_OMPL();
    // Every call of the checker during solve() is the planner's, counted: its own re-check of the
    // returned path through the base class's firstFailingSegment included, which the base class's
    // final re-check then does not repeat. The re-check's states are the path's at a quarter of
    // the resolution, as simox::planning::firstInvalidSegment checks them.
    auto calls = std::make_shared<std::atomic<std::size_t>>(0);
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(
        [calls](const State& s)
        {
            ++*calls;
            return simox::test::mazeFree(s);
        });
    const auto si = std::make_shared<simox::planning::SpaceInformation>(space, checker, 0.05);
    for (const std::string algorithm : {"RRTConnect", "KPIECE1", "PRM"})
    {
        auto planner = ompl(algorithm);
        planner->setup(si, {{"seed", std::int64_t{5}}});
        *calls = 0;
        const auto result = planner->solve(kLeft, kRight, 5.0);
        ASSERT_TRUE(result.status.solved()) << algorithm << ": " << result.status.toString();
        const std::size_t during = *calls;
        simox::planning::CheckCounter recheck;
        ASSERT_FALSE(simox::planning::firstInvalidSegment(*si, result.path,
                                                          si->resolution() / 4.0, &recheck));
        EXPECT_EQ(during, result.stats.statesChecked) << algorithm;
        EXPECT_GT(result.stats.statesChecked, recheck.states) << algorithm;
    }
}

TEST(OmplPlanner, GivesTheSamePathForTheSameSeed)
{
    SKIP_WITHOUT_OMPL();
    const auto si = simox::test::mazeSpace();
    for (const std::string algorithm : {"RRTConnect", "RRT", "KPIECE1", "BITstar"})
    {
        auto a = ompl(algorithm);
        auto b = ompl(algorithm);
        a->setup(si, {{"seed", std::int64_t{42}}});
        b->setup(si, {{"seed", std::int64_t{42}}});
        const auto first = a->solve(kLeft, kRight, 10.0);
        const auto second = b->solve(kLeft, kRight, 10.0);
        const auto again = a->solve(kLeft, kRight, 10.0);
        ASSERT_TRUE(first.status.solved()) << algorithm;
        ASSERT_EQ(first.path.size(), second.path.size()) << algorithm;
        ASSERT_EQ(first.path.size(), again.path.size()) << algorithm;
        for (std::size_t i = 0; i < first.path.size(); ++i)
        {
            EXPECT_EQ(first.path[i], second.path[i]) << algorithm << " state " << i;
            EXPECT_EQ(first.path[i], again.path[i]) << algorithm << " state " << i;
        }
        EXPECT_EQ(first.stats.statesChecked, second.stats.statesChecked) << algorithm;
        // Another seed searches differently.
        a->setParam("seed", std::int64_t{43});
        const auto other = a->solve(kLeft, kRight, 10.0);
        ASSERT_TRUE(other.status.solved());
        EXPECT_FALSE(other.path.size() == first.path.size() &&
                     std::equal(other.path.begin(), other.path.end(), first.path.begin()))
            << algorithm;
    }
}

TEST(OmplPlanner, TakesTheShorterWayAroundAWrappingDimension)
{
    SKIP_WITHOUT_OMPL();
    // x wraps over [-pi, pi); a wall at |x| <= 0.5 blocks the direct way from x = -2.5 to 2.5,
    // which OMPL must find across the seam (1.28 rad) instead of through the wall (5 rad).
    std::vector<simox::planning::StateDimension> dims(2);
    dims[0] = {"x", -M_PI, M_PI, 1.0, true};
    dims[1] = {"y", 0.0, 1.0, 1.0, false};
    auto space = std::make_shared<simox::planning::StateSpace>(dims);
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State& s) { return std::abs(s[0]) > 0.5; });
    const auto si = std::make_shared<simox::planning::SpaceInformation>(space, checker, 0.02);
    const State start = Eigen::Vector2d(-2.5, 0.5);
    const State goal = Eigen::Vector2d(2.5, 0.5);
    for (const std::string algorithm : {"RRTConnect", "KPIECE1", "PRM"})
    {
        auto planner = ompl(algorithm);
        planner->setup(si, {{"seed", std::int64_t{3}}});
        const auto result = planner->solve(start, goal, 5.0);
        ASSERT_TRUE(result.status.solved()) << algorithm << ": " << result.status.toString();
        for (const State& s : simox::planning::densifyPath(*space, result.path, 0.005))
            EXPECT_GT(std::abs(s[0]), 0.5) << algorithm;
        EXPECT_LT(simox::planning::pathLength(*space, result.path), 4.0) << algorithm;
    }
}

TEST(OmplPlanner, ReachesAGoalRegionWithTheAlgorithmsThatTakeOne)
{
    SKIP_WITHOUT_OMPL();
    const auto si = simox::test::mazeSpace();
    auto region = std::make_shared<simox::planning::GoalRegion>(
        [](const State& s) { return (s - Eigen::Vector2d(9, 9)).norm(); }, 0.3);
    for (const std::string algorithm : {"RRT", "KPIECE1", "EST"})
    {
        auto planner = ompl(algorithm);
        planner->setup(si, {{"seed", std::int64_t{2}}});
        const auto result = planner->solve(ProblemDefinition(kLeft, region),
                                           TerminationCondition::afterSeconds(10.0));
        ASSERT_TRUE(result.status.solved()) << algorithm << ": " << result.status.toString();
        EXPECT_LE((result.path.back() - Eigen::Vector2d(9, 9)).norm(), 0.3);
        EXPECT_TRUE(simox::test::pathIsFree(result.path));
    }
    // RRTConnect grows a tree from goal samples: a region is refused with the reason.
    auto connect = ompl("RRTConnect");
    connect->setup(si);
    const auto refused = connect->solve(ProblemDefinition(kLeft, region),
                                        TerminationCondition::afterSeconds(1.0));
    EXPECT_EQ(refused.status.code, PlannerStatus::Code::InvalidRequest);
    EXPECT_NE(refused.status.message.find("takes a goal state"), std::string::npos)
        << refused.status.message;
}

TEST(OmplPlanner, StopsAtTheIterationLimitAndOnRequest)
{
    SKIP_WITHOUT_OMPL();
    // A closed wall: no solution exists.
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State& s) { return s[0] < 4.5 || s[0] > 5.5; });
    const auto si = std::make_shared<simox::planning::SpaceInformation>(space, checker, 0.05);
    for (const std::string algorithm : {"RRTConnect", "RRT", "KPIECE1", "PRM"})
    {
        auto planner = ompl(algorithm);
        planner->setup(si);
        const auto limited = planner->solve(ProblemDefinition::between(*space, kLeft, kRight),
                                            TerminationCondition::afterIterations(200));
        EXPECT_EQ(limited.status.code, PlannerStatus::Code::Timeout) << algorithm;
        EXPECT_NE(limited.status.message.find("iteration limit"), std::string::npos)
            << algorithm << ": " << limited.status.message;
        EXPECT_TRUE(limited.path.empty());
        EXPECT_LE(limited.stats.iterations, 201u) << algorithm;

        int polls = 0;
        TerminationCondition byCallback;
        byCallback.stopRequested = [&polls] { return ++polls > 50; };
        const auto stopped =
            planner->solve(ProblemDefinition::between(*space, kLeft, kRight), byCallback);
        EXPECT_EQ(stopped.status.code, PlannerStatus::Code::Timeout) << algorithm;
        EXPECT_NE(stopped.status.message.find("stopped on request"), std::string::npos)
            << algorithm << ": " << stopped.status.message;

        const auto began = std::chrono::steady_clock::now();
        const auto timed = planner->solve(kLeft, kRight, 0.3);
        EXPECT_EQ(timed.status.code, PlannerStatus::Code::Timeout) << algorithm;
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count(),
                  1.5)
            << algorithm;
    }
}

TEST(OmplPlanner, RefusesAnUnknownAlgorithmNamingTheAcceptedOnes)
{
    SKIP_WITHOUT_OMPL();
    auto planner = ompl("RRTConect");
    const std::string message = errorOf([&] { planner->setup(simox::test::mazeSpace()); });
    EXPECT_NE(message.find("unknown algorithm 'RRTConect'"), std::string::npos) << message;
    for (const char* name : {"RRTConnect", "RRT", "RRTstar", "PRM", "KPIECE1", "BITstar"})
        EXPECT_NE(message.find(name), std::string::npos) << name << " in: " << message;

    // Changed after setup: solve() says the same as a status.
    auto later = ompl("RRTConnect");
    later->setup(simox::test::mazeSpace());
    later->setParam("algorithm", std::string("Dijkstra"));
    const auto result = later->solve(kLeft, kRight, 1.0);
    EXPECT_EQ(result.status.code, PlannerStatus::Code::InvalidRequest);
    EXPECT_NE(result.status.message.find("unknown algorithm 'Dijkstra'; expected one of: "
                                         "RRTConnect, RRT, RRTstar"),
              std::string::npos)
        << result.status.message;
    // A parameter of the wrong type is refused by the declared-parameter rules.
    EXPECT_NE(errorOf([&] { later->setParam("range", std::string("far")); }).find("expected"),
              std::string::npos);
}

TEST(OmplPlanner, IsSelectedAndTunedByAConfigFile)
{
    SKIP_WITHOUT_OMPL();
    const auto dir = std::filesystem::temp_directory_path() /
                     ("simox-ompl-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto file = dir / "simox.toml";
    std::ofstream(file) << "[planner]\nbackend = \"ompl\"\n\n[planner.ompl]\n"
                           "algorithm = \"RRT\"\nrange = 0.75\ngoal_bias = 0.2\nseed = 9\n"
                           "log_level = \"error\"\n";
    simox::plugin::Config config;
    config.mergeFile(file);
    ASSERT_EQ(config.backend("planner"), "ompl");
    auto planner = simox::plugin::createSelected<Planner>(registry(), config);
    EXPECT_EQ(planner->name(), "ompl");
    EXPECT_EQ(std::get<std::string>(planner->param("algorithm")), "RRT");
    EXPECT_DOUBLE_EQ(std::get<double>(planner->param("range")), 0.75);
    EXPECT_DOUBLE_EQ(std::get<double>(planner->param("goal_bias")), 0.2);
    EXPECT_EQ(std::get<std::int64_t>(planner->param("seed")), 9);
    planner->setup(simox::test::mazeSpace());
    const auto result = planner->solve(kLeft, kRight, 5.0);
    ASSERT_TRUE(result.status.solved()) << result.status.toString();
    EXPECT_NE(result.status.message.find("RRT"), std::string::npos) << result.status.message;
    // The range reaches OMPL: no edge of RRT's tree is longer.
    const auto data = planner->plannerData();
    for (const auto& vertex : data.vertices)
    {
        if (vertex.parent >= 0)
        {
            EXPECT_LE(
                (vertex.state - data.vertices[static_cast<std::size_t>(vertex.parent)].state).norm(),
                0.75 + 1e-9);
        }
    }

    // An unknown key is refused with the file and line.
    const auto bad = dir / "bad.toml";
    std::ofstream(bad) << "[planner]\nbackend = \"ompl\"\n[planner.ompl]\nalgorithm = \"PRM\"\n"
                          "ranges = 1.0\n";
    simox::plugin::Config badConfig;
    badConfig.mergeFile(bad);
    const std::string message =
        errorOf([&] { simox::plugin::createSelected<Planner>(registry(), badConfig); });
    EXPECT_NE(message.find("bad.toml:5"), std::string::npos) << message;
    EXPECT_NE(message.find("has no parameter 'ranges'"), std::string::npos) << message;
    std::filesystem::remove_all(dir);
}

TEST(OmplPlanner, SimplifiesOnlyWhenAsked)
{
    SKIP_WITHOUT_OMPL();
    const auto si = simox::test::mazeSpace();
    auto raw = ompl("RRT");
    auto simplified = ompl("RRT");
    raw->setup(si, {{"seed", std::int64_t{4}}, {"range", 0.3}});
    simplified->setup(si, {{"seed", std::int64_t{4}}, {"range", 0.3}, {"simplify", true}});
    const auto a = raw->solve(kLeft, kRight, 10.0);
    const auto b = simplified->solve(kLeft, kRight, 10.0);
    ASSERT_TRUE(a.status.solved());
    ASSERT_TRUE(b.status.solved());
    // Simplified shortcuts are checked as every motion is (the validator, then the final
    // re-check at a quarter of its resolution), so they may graze the passage's corners by less
    // than that; a planner's path is held to the re-check, not to an exact one.
    EXPECT_FALSE(simox::planning::firstInvalidSegment(*si, b.path, si->resolution() / 4.0));
    EXPECT_LT(simox::planning::pathLength(si->space(), b.path),
              simox::planning::pathLength(si->space(), a.path));
    // RRT with a 0.3 range: every raw edge is at most 0.3 long.
    for (std::size_t i = 0; i + 1 < a.path.size(); ++i)
        EXPECT_LE((a.path[i + 1] - a.path[i]).norm(), 0.3 + 1e-9);
}
