// Every built-in planner on the 2-D maze with its narrow passage (OMPL's habit: each planner
// held to the same small problems), determinism by seed, goals of each kind, and bad requests.
#include "planning_test_support.hpp"

#include <simox/planning/path.hpp>
#include <simox/planning/planners/birrt.hpp>
#include <simox/planning/planners/rrt.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <gtest/gtest.h>

#include <memory>
#include <string>

using simox::planning::PlannerStatus;
using simox::planning::ProblemDefinition;
using simox::planning::State;
using simox::planning::TerminationCondition;

namespace
{

const State kLeft = Eigen::Vector2d(1, 1);
const State kRight = Eigen::Vector2d(9, 9);

std::shared_ptr<simox::planning::Planner> builtin(const std::string& name)
{
    simox::plugin::PluginRegistry registry;
    simox::plugin::registerBuiltinPlugins(registry);
    return registry.create<simox::planning::Planner>(name);
}

} // namespace

class EveryPlanner : public testing::TestWithParam<std::string>
{
};

TEST_P(EveryPlanner, CrossesTheMazeThroughItsNarrowPassage)
{
    auto planner = builtin(GetParam());
    ASSERT_EQ(planner->name(), GetParam());
    planner->setup(simox::test::mazeSpace(), {{"seed", std::int64_t{11}}});
    int solved = 0;
    for (std::int64_t seed = 1; seed <= 5; ++seed)
    {
        planner->setParam("seed", seed);
        const auto result = planner->solve(kLeft, kRight, 10.0);
        ASSERT_TRUE(result.status.solved()) << result.status.toString();
        ++solved;
        EXPECT_EQ(result.path.front(), kLeft);
        EXPECT_EQ(result.path.back(), kRight);
        EXPECT_TRUE(simox::test::pathIsFree(result.path));
        // Through the passage: some state of the path lies in it.
        bool passes = false;
        const auto dense = simox::planning::densifyPath(*simox::test::mazeSpace()->spacePtr(),
                                                        result.path, 0.01);
        for (const State& s : dense)
            passes = passes || (s[0] >= 4.5 && s[0] <= 5.5);
        EXPECT_TRUE(passes);
        EXPECT_GT(result.stats.statesChecked, 0u);
        EXPECT_GT(result.stats.vertices, 1u);
        EXPECT_GT(planner->plannerData().size(), 1u);
    }
    EXPECT_EQ(solved, 5);
}

TEST_P(EveryPlanner, GivesTheSamePathForTheSameSeed)
{
    auto a = builtin(GetParam());
    auto b = builtin(GetParam());
    const auto si = simox::test::mazeSpace();
    a->setup(si, {{"seed", std::int64_t{42}}});
    b->setup(si, {{"seed", std::int64_t{42}}});
    const auto first = a->solve(kLeft, kRight, 10.0);
    const auto second = b->solve(kLeft, kRight, 10.0);
    const auto again = a->solve(kLeft, kRight, 10.0);
    ASSERT_TRUE(first.status.solved());
    ASSERT_EQ(first.path.size(), second.path.size());
    ASSERT_EQ(first.path.size(), again.path.size());
    for (std::size_t i = 0; i < first.path.size(); ++i)
    {
        EXPECT_EQ(first.path[i], second.path[i]); // bit for bit
        EXPECT_EQ(first.path[i], again.path[i]);
    }
    b->setParam("seed", std::int64_t{43});
    const auto other = b->solve(kLeft, kRight, 10.0);
    ASSERT_TRUE(other.status.solved());
    EXPECT_NE(other.path.size() == first.path.size() && other.path[1] == first.path[1], true);
}

TEST_P(EveryPlanner, ReportsBadRequestsAsStatuses)
{
    auto planner = builtin(GetParam());
    EXPECT_EQ(planner->solve(kLeft, kRight, 1.0).status.code, PlannerStatus::Code::NotSetUp);
    planner->setup(simox::test::mazeSpace());
    EXPECT_EQ(planner->solve(Eigen::Vector2d(5, 1), kRight, 1.0).status.code,
              PlannerStatus::Code::InvalidStart); // inside the wall
    EXPECT_EQ(planner->solve(kLeft, Eigen::Vector2d(11, 1), 1.0).status.code,
              PlannerStatus::Code::InvalidGoal); // out of bounds
    EXPECT_EQ(planner->solve(kLeft, Eigen::Vector3d(1, 1, 1), 1.0).status.code,
              PlannerStatus::Code::InvalidRequest);
    const auto zero = planner->solve(kLeft, kRight, 0.0);
    EXPECT_EQ(zero.status.code, PlannerStatus::Code::InvalidRequest);
    EXPECT_NE(zero.status.message.find("time limit"), std::string::npos);
    const auto forever = planner->solve(ProblemDefinition::between(*simox::test::mazeSpace()->spacePtr(),
                                                                   kLeft, kRight),
                                        TerminationCondition{});
    EXPECT_EQ(forever.status.code, PlannerStatus::Code::InvalidRequest);
    EXPECT_THROW(planner->setParam("step_size", -1.0), simox::Exception);
    EXPECT_THROW(planner->setParam("step_size", std::string("far")), simox::Exception);
}

TEST_P(EveryPlanner, StopsAtTheIterationLimitOrOnRequest)
{
    // A closed wall: no solution exists, so only the termination condition ends the search.
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto closed = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State& s) { return s[0] < 4.5 || s[0] > 5.5; });
    auto planner = builtin(GetParam());
    planner->setup(std::make_shared<simox::planning::SpaceInformation>(space, closed, 0.05));
    const auto limited = planner->solve(ProblemDefinition::between(*space, kLeft, kRight),
                                        TerminationCondition::afterIterations(200));
    EXPECT_EQ(limited.status.code, PlannerStatus::Code::Timeout);
    EXPECT_EQ(limited.stats.iterations, 200u);
    int polls = 0;
    TerminationCondition onRequest;
    onRequest.stopRequested = [&] { return ++polls > 50; };
    const auto stopped = planner->solve(ProblemDefinition::between(*space, kLeft, kRight), onRequest);
    EXPECT_EQ(stopped.status.code, PlannerStatus::Code::Timeout);
    EXPECT_NE(stopped.status.message.find("on request"), std::string::npos);
    const auto timed = planner->solve(kLeft, kRight, 0.05);
    EXPECT_EQ(timed.status.code, PlannerStatus::Code::Timeout);
    EXPECT_LT(timed.stats.timeMs, 1000.0);
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, EveryPlanner, testing::Values("rrt", "birrt"));

TEST(Rrt, ReachesAGoalRegion)
{
    simox::planning::Rrt planner;
    planner.setup(simox::test::mazeSpace(), {{"seed", std::int64_t{5}}});
    // Anywhere within 0.5 of (9, 2).
    auto region = std::make_shared<simox::planning::GoalRegion>(
        [](const State& s) { return (s - Eigen::Vector2d(9, 2)).norm(); }, 0.5);
    const auto result = planner.solve(ProblemDefinition(kLeft, region),
                                      TerminationCondition::afterSeconds(10.0));
    ASSERT_TRUE(result.status.solved()) << result.status.toString();
    EXPECT_LE((result.path.back() - Eigen::Vector2d(9, 2)).norm(), 0.5);
    EXPECT_TRUE(simox::test::pathIsFree(result.path));
}

TEST(Rrt, EveryGrowModeSolves)
{
    for (const char* mode : {"extend", "connect", "connect-complete"})
    {
        simox::planning::Rrt planner;
        planner.setup(simox::test::mazeSpace(),
                      {{"mode", std::string(mode)}, {"seed", std::int64_t{2}},
                       {"goal_bias", 0.2}, {"step_size", 0.3}});
        const auto result = planner.solve(kLeft, kRight, 10.0);
        EXPECT_TRUE(result.status.solved()) << mode << ": " << result.status.toString();
    }
    simox::planning::Rrt planner;
    planner.setup(simox::test::mazeSpace(), {{"mode", std::string("teleport")}});
    const auto result = planner.solve(kLeft, kRight, 1.0);
    EXPECT_EQ(result.status.code, PlannerStatus::Code::Error);
    EXPECT_NE(result.status.message.find("expected extend, connect or connect-complete"),
              std::string::npos);
}

TEST(IkRrt, RootsTheGoalTreeAtSampledGoals)
{
    // Goals sampled on the right side; only those with y > 8 count (the sampler checks itself).
    auto sampler = std::make_shared<simox::planning::FunctionGoalSampler>(
        [](simox::planning::Rng& rng) -> std::optional<State>
        {
            const State goal(Eigen::Vector2d(6 + 3.5 * simox::planning::uniformUnit(rng),
                                             10 * simox::planning::uniformUnit(rng)));
            if (goal[1] <= 8)
                return std::nullopt;
            return goal;
        },
        200);
    auto planner = builtin("ik-rrt");
    planner->setup(simox::test::mazeSpace(), {{"seed", std::int64_t{9}}});
    const auto result = planner->solve(ProblemDefinition(kLeft, sampler),
                                       TerminationCondition::afterSeconds(10.0));
    ASSERT_TRUE(result.status.solved()) << result.status.toString();
    EXPECT_GT(result.path.back()[1], 8.0);
    EXPECT_GT(result.path.back()[0], 5.5);
    EXPECT_FALSE(sampler->sampledGoals().empty());
    EXPECT_TRUE(simox::test::pathIsFree(result.path));
    // A goal state is refused: IK-RRT samples its goals.
    EXPECT_EQ(planner->solve(kLeft, kRight, 1.0).status.code, PlannerStatus::Code::InvalidRequest);
    // A sampler that never gives a goal ends the search with InvalidGoal.
    auto barren = std::make_shared<simox::planning::FunctionGoalSampler>(
        [](simox::planning::Rng&) -> std::optional<State> { return std::nullopt; }, 10);
    EXPECT_EQ(planner->solve(ProblemDefinition(kLeft, barren),
                             TerminationCondition::afterSeconds(5.0))
                  .status.code,
              PlannerStatus::Code::InvalidGoal);
}

namespace
{

/// Returns a path through the wall: the re-check must catch it.
class WallWalker final : public simox::planning::Planner
{
  public:
    std::string name() const override { return "wall-walker"; }

  protected:
    simox::planning::PlannerResult doSolve(const ProblemDefinition& problem,
                                           simox::planning::Termination&) override
    {
        const auto& goal = dynamic_cast<const simox::planning::GoalState&>(*problem.goal);
        return {{PlannerStatus::Code::ExactSolution, ""}, {problem.start, goal.state()}, {}};
    }
};

} // namespace

TEST(Planner, ReChecksEveryPathBeforeCallingItASolution)
{
    WallWalker planner;
    planner.setup(simox::test::mazeSpace());
    const auto result = planner.solve(kLeft, kRight, 1.0);
    EXPECT_EQ(result.status.code, PlannerStatus::Code::Error);
    EXPECT_NE(result.status.message.find("fails the re-check"), std::string::npos)
        << result.status.message;
    EXPECT_TRUE(result.path.empty());
    // The same planner where the straight line is free: a solution.
    EXPECT_TRUE(planner.solve(Eigen::Vector2d(1, 1), Eigen::Vector2d(4, 9), 1.0).status.solved());
}

TEST(BiRrt, TakesTheWayAroundThroughTheWrapOfALimitlessJoint)
{
    // An angle that wraps and a box dimension; a wall at angle in [-0.5, 0.5] for every y
    // blocks the direct way from -1 to 1, so the path must pass through +-pi.
    auto space = std::make_shared<simox::planning::StateSpace>(std::vector<simox::planning::StateDimension>{
        {"angle", -M_PI, M_PI, 1.0, true}, {"y", 0.0, 1.0, 1.0, false}});
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State& s) { return std::abs(s[0]) > 0.5; });
    auto si = std::make_shared<simox::planning::SpaceInformation>(space, checker, 0.02);
    simox::planning::BiRrt planner;
    planner.setup(si, {{"seed", std::int64_t{3}}});
    const auto result = planner.solve(Eigen::Vector2d(-1.0, 0.5), Eigen::Vector2d(1.0, 0.5), 10.0);
    ASSERT_TRUE(result.status.solved()) << result.status.toString();
    bool crossedTheWrap = false;
    for (std::size_t i = 0; i + 1 < result.path.size(); ++i)
    {
        // Each motion takes the shorter arc; one of them crosses from near -pi to near +pi.
        const double a = result.path[i][0], b = result.path[i + 1][0];
        crossedTheWrap = crossedTheWrap || (a * b < 0 && std::abs(a) > 2.0 && std::abs(b) > 2.0) ||
                         std::abs(std::abs(a) - M_PI) < 1e-9;
        const auto dense = simox::planning::densifyPath(*space, {result.path[i], result.path[i + 1]}, 0.001);
        for (const State& s : dense)
            ASSERT_GT(std::abs(s[0]), 0.5) << "through the wall at " << s.transpose();
    }
    EXPECT_TRUE(crossedTheWrap);
}
