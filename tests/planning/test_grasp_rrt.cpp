// GraspRrt's planning half, robot-agnostic: a point in the maze approaches a disc beyond the
// narrow passage; a toy evaluator rates only approaches from the east side as force closure.
#include "planning_test_support.hpp"

#include <simox/planning/planners/grasp_rrt.hpp>

#include <gtest/gtest.h>

#include <memory>

using simox::planning::ApproachStep;
using simox::planning::GraspApproach;
using simox::planning::GraspGoal;
using simox::planning::GraspScore;
using simox::planning::PlannerStatus;
using simox::planning::ProblemDefinition;
using simox::planning::State;
using simox::planning::TerminationCondition;

namespace
{

const Eigen::Vector2d kObject(8.0, 5.0);
constexpr double kRadius = 0.5;

bool isFree(const State& s)
{
    return simox::test::mazeFree(s) && (s - kObject).norm() > kRadius;
}

std::shared_ptr<const simox::planning::SpaceInformation> space()
{
    return std::make_shared<simox::planning::SpaceInformation>(
        simox::test::mazeSpace()->spacePtr(),
        std::make_shared<simox::planning::FunctionValidityChecker>(isFree), 0.05);
}

/// Straight steps of 0.1 towards the disc's centre.
class Straight final : public GraspApproach
{
  public:
    ApproachStep step(const State& current, State& next) override
    {
        const Eigen::Vector2d towards = kObject - current;
        next = current + towards.normalized() * std::min(0.1, towards.norm());
        return (next - kObject).norm() < 1e-9 ? ApproachStep::Reached : ApproachStep::Moved;
    }
};

/// Next to the disc: force closure (score 1) from the east, score 0.5 without it elsewhere.
class Toy final : public simox::planning::GraspHypothesisEvaluator
{
  public:
    double distanceToObject(const State& s) const override
    {
        return (s - kObject).norm() - kRadius;
    }
    std::unique_ptr<GraspApproach> beginApproach(const State&) const override
    {
        return std::make_unique<Straight>();
    }
    GraspScore score(const State& s) override
    {
        ++scored;
        if (distanceToObject(s) > 0.15)
            return {};
        const bool east = s[0] > kObject[0] + 0.3;
        return {east ? 1.0 : 0.5, east, scored};
    }
    std::size_t scored = 0;
};

} // namespace

TEST(GraspRrt, ReachesAForceClosureGraspBeyondThePassage)
{
    simox::planning::GraspRrt planner;
    planner.setup(space(), {{"seed", std::int64_t{3}},
                            {"candidate_radius", 2.0},
                            {"step_size", 0.3},
                            {"grasp_probability", 0.3}});
    auto toy = std::make_shared<Toy>();
    auto goal = std::make_shared<GraspGoal>(toy, 0.9);
    TerminationCondition termination;
    termination.maxIterations = 20000;
    const auto result =
        planner.solve(ProblemDefinition(State(Eigen::Vector2d(1, 1)), goal), termination);
    ASSERT_TRUE(result.status.solved()) << result.status.toString();
    EXPECT_EQ(result.path.front(), State(Eigen::Vector2d(1, 1)));
    EXPECT_TRUE(goal->isSatisfied(result.path.back()));
    EXPECT_GT(result.path.back()[0], kObject[0] + 0.3);
    EXPECT_LE(toy->distanceToObject(result.path.back()), 0.15);
    for (std::size_t i = 0; i + 1 < result.path.size(); ++i)
        for (int k = 0; k <= 100; ++k)
            ASSERT_TRUE(
                isFree(result.path[i] + (result.path[i + 1] - result.path[i]) * (k / 100.0)))
                << "segment " << i;
    // Every graspable pose is kept, the ones without force closure too; exactly one accepted.
    ASSERT_FALSE(goal->grasps().empty());
    int accepted = 0;
    for (const auto& grasp : goal->grasps())
    {
        EXPECT_GT(grasp.score, 0.0);
        EXPECT_GE(grasp.node, 0);
        accepted += goal->accepts(grasp) ? 1 : 0;
    }
    EXPECT_EQ(accepted, 1);
    EXPECT_GT(planner.hypotheses(), 0u);

    // The same seed, the same path.
    auto again = std::make_shared<GraspGoal>(std::make_shared<Toy>(), 0.9);
    const auto second =
        planner.solve(ProblemDefinition(State(Eigen::Vector2d(1, 1)), again), termination);
    ASSERT_TRUE(second.status.solved());
    EXPECT_EQ(second.path, result.path);
}

TEST(GraspRrt, TakesOnlyAGraspGoalAndNoEvaluatorIsNoGoal)
{
    simox::planning::GraspRrt planner;
    planner.setup(space());
    const auto result =
        planner.solve(State(Eigen::Vector2d(1, 1)), State(Eigen::Vector2d(9, 9)), 1.0);
    EXPECT_EQ(result.status.code, PlannerStatus::Code::InvalidRequest);
    EXPECT_THROW(GraspGoal(nullptr), simox::Exception);
}

TEST(GraspRrt, TimesOutWhenNoGraspIsGoodEnough)
{
    simox::planning::GraspRrt planner;
    planner.setup(space(),
                  {{"seed", std::int64_t{3}}, {"candidate_radius", 2.0}, {"step_size", 0.3}});
    auto goal = std::make_shared<GraspGoal>(std::make_shared<Toy>(), 2.0);
    TerminationCondition termination;
    termination.maxIterations = 2000;
    const auto result =
        planner.solve(ProblemDefinition(State(Eigen::Vector2d(1, 1)), goal), termination);
    EXPECT_EQ(result.status.code, PlannerStatus::Code::Timeout);
    EXPECT_TRUE(result.path.empty());
    EXPECT_FALSE(goal->grasps().empty()); // graspable poses were found, none good enough
}
