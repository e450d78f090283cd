// Edge checking by bisection (Simox's CSpaceSampled::isPathValid) against a brute-force dense
// check, its order, and walking a motion up to its first invalid state; the clearance-certified
// validator against the same dense check.
#include "planning_test_support.hpp"

#include <simox/planning/clearance_motion_validator.hpp>
#include <simox/planning/motion_validator.hpp>
#include <simox/planning/path.hpp>
#include <simox/planning/planners/birrt.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using simox::planning::CheckCounter;
using simox::planning::State;

namespace
{

/// The longest stretch of `from` -> `to` in the wall, found with states 0.0005 apart.
double longestInvalidStretch(const State& from, const State& to)
{
    const double length = (to - from).norm();
    const int n = static_cast<int>(std::ceil(length / 0.0005));
    double longest = 0.0, run = 0.0;
    for (int k = 0; k <= n; ++k)
    {
        const bool free = simox::test::mazeFree(from + (to - from) * (static_cast<double>(k) / n));
        run = free ? 0.0 : run + length / n;
        longest = std::max(longest, run);
    }
    return longest;
}

} // namespace

TEST(DiscreteMotionValidator, AgreesWithADenseCheckUpToTheResolution)
{
    // Bisection checks the states of a uniform grid no coarser than the resolution, so it never
    // refuses a free motion, and it accepts a blocked one only where the motion clips the wall
    // (at a corner of the passage) for less than the resolution.
    const double resolution = 0.05;
    const auto si = simox::test::mazeSpace(resolution);
    simox::planning::Rng rng(3);
    int valid = 0, invalid = 0, clipped = 0;
    for (int i = 0; i < 5000; ++i)
    {
        const State from = si->space().sampleUniform(rng);
        if (!simox::test::mazeFree(from))
            continue;
        const State to = si->space().sampleUniform(rng);
        const bool dense = simox::test::pathIsFree({from, to}, 0.0005);
        const bool bisection = si->checkMotion(from, to);
        if (dense)
        {
            ASSERT_TRUE(bisection) << "from " << from.transpose() << " to " << to.transpose();
        }
        if (bisection && !dense)
        {
            ++clipped;
            EXPECT_LT(longestInvalidStretch(from, to), resolution)
                << "from " << from.transpose() << " to " << to.transpose();
        }
        (dense ? valid : invalid)++;
    }
    EXPECT_GT(valid, 500);
    EXPECT_GT(invalid, 500);
    EXPECT_LT(clipped, invalid / 20);
}

TEST(DiscreteMotionValidator, AShortMotionChecksOnlyItsEndAndALongOneStartsInTheMiddle)
{
    std::vector<State> checked;
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto recorder = std::make_shared<simox::planning::FunctionValidityChecker>(
        [&](const State& s)
        {
            checked.push_back(s);
            return true;
        });
    const simox::planning::DiscreteMotionValidator validator(space, recorder, 0.1);
    CheckCounter counter;
    // 0.1 <= 1.001 x 0.1: only the end.
    EXPECT_TRUE(validator.checkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(1.1, 1), &counter));
    ASSERT_EQ(checked.size(), 1u);
    EXPECT_EQ(counter.states, 1u);
    checked.clear();
    // Length 0.8 = 8 steps: the end, the middle, the quarters, the eighths: 1 + 7 checks.
    EXPECT_TRUE(validator.checkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(1.8, 1), nullptr));
    ASSERT_EQ(checked.size(), 8u);
    EXPECT_NEAR(checked[0][0], 1.8, 1e-12);
    EXPECT_NEAR(checked[1][0], 1.4, 1e-12);
    EXPECT_NEAR(checked[2][0], 1.2, 1e-12);
    EXPECT_NEAR(checked[3][0], 1.6, 1e-12);
}

TEST(DiscreteMotionValidator, SplitsAMotionIntoCeilLengthOverResolutionPartsCheckedCoarseToFine)
{
    // Length 0.55 at 0.1: ceil(5.5) = 6 equal parts (Simox's bisection would make 8). The end,
    // then the index range 1..5 bisected breadth first: 3, then 1 and 4, then 2 and 5 (OMPL's
    // DiscreteMotionValidator's states and order).
    std::vector<State> checked;
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto recorder = std::make_shared<simox::planning::FunctionValidityChecker>(
        [&](const State& s)
        {
            checked.push_back(s);
            return true;
        });
    const simox::planning::DiscreteMotionValidator validator(space, recorder, 0.1);
    EXPECT_EQ(validator.segments(0.55), 6);
    EXPECT_EQ(validator.segments(0.10005), 1); // within 1.001 x the resolution: only the end
    EXPECT_EQ(validator.segments(0.1002), 2);
    EXPECT_EQ(validator.segments(0.8), 8);
    CheckCounter counter;
    EXPECT_TRUE(validator.checkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(1.55, 1), &counter));
    EXPECT_EQ(counter.states, 6u);
    ASSERT_EQ(checked.size(), 6u);
    const double expected[] = {6, 3, 1, 4, 2, 5};
    for (std::size_t i = 0; i < 6; ++i)
    {
        EXPECT_NEAR(checked[i][0], 1.0 + 0.55 * expected[i] / 6.0, 1e-12) << "check " << i;
        EXPECT_DOUBLE_EQ(checked[i][1], 1.0);
    }
    // Sorted, the checked states and the start are never more than the resolution apart.
    std::vector<double> xs{1.0};
    for (const State& s : checked)
        xs.push_back(s[0]);
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
        EXPECT_LE(xs[i + 1] - xs[i], 0.1);

    // The first invalid state ends the check: a wall at x in [1.27, 1.29] holds only the state
    // 3 / 6 (x = 1.275), the second one checked.
    auto wall = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State& s) { return s[0] < 1.27 || s[0] > 1.29; });
    const simox::planning::DiscreteMotionValidator walled(space, wall, 0.1);
    CheckCounter stopped;
    EXPECT_FALSE(walled.checkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(1.55, 1), &stopped));
    EXPECT_EQ(stopped.states, 2u);
}

TEST(FinalRecheck, ChecksEachSegmentsEndsThenCoarseToFineAndNamesTheFirstFailingSegment)
{
    const auto si = simox::test::mazeSpace(0.1);
    // (1, 1) -> (9, 1) at a step of 0.1: 80 parts; the start, the end (both free), then the
    // middle, x = 5, in the wall: 3 states, where a walk from the start would check 36.
    CheckCounter counter;
    const auto failing = simox::planning::firstInvalidSegment(
        *si, {Eigen::Vector2d(1, 1), Eigen::Vector2d(9, 1)}, 0.1, &counter);
    ASSERT_TRUE(failing.has_value());
    EXPECT_EQ(*failing, 0u);
    EXPECT_EQ(counter.states, 3u);
    // A free first segment is checked whole (its 11 states, the start included), then the
    // second, through the wall, fails at its middle: its end and middle are 2 more.
    CheckCounter two;
    const auto second = simox::planning::firstInvalidSegment(
        *si, {Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 1), Eigen::Vector2d(8, 1)}, 0.1, &two);
    ASSERT_TRUE(second.has_value());
    EXPECT_EQ(*second, 1u);
    EXPECT_EQ(two.states, 13u);
    // A valid path: every state of densifyPath(path, step), each once.
    const simox::planning::Path free = {Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 3),
                                        Eigen::Vector2d(2, 3)};
    CheckCounter all;
    EXPECT_FALSE(simox::planning::firstInvalidSegment(*si, free, 0.1, &all));
    EXPECT_EQ(all.states, simox::planning::densifyPath(si->space(), free, 0.1).size());
}

TEST(DiscreteMotionValidator, WalksUpToTheFirstInvalidState)
{
    const auto si = simox::test::mazeSpace(0.1);
    CheckCounter counter;
    // From x = 1 to x = 9 at y = 1: the wall begins at 4.5, so the walk stops at 4.4.
    const auto progress = si->walkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(9, 1), &counter);
    EXPECT_FALSE(progress.reachedEnd);
    EXPECT_NEAR(progress.lastValid[0], 4.4, 1e-9);
    EXPECT_NEAR(progress.fraction, 3.4 / 8.0, 1e-9);
    EXPECT_EQ(counter.states, 35u); // 34 valid steps and the invalid one
    // Through the passage at y = 5 it reaches the end exactly.
    const auto through = si->walkMotion(Eigen::Vector2d(1, 5), Eigen::Vector2d(9, 5), nullptr);
    EXPECT_TRUE(through.reachedEnd);
    EXPECT_EQ(through.lastValid, Eigen::Vector2d(9, 5));
}

TEST(DiscreteMotionValidator, RefusesAResolutionThatIsNotPositive)
{
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(1, 1));
    auto free = std::make_shared<simox::planning::FunctionValidityChecker>(
        [](const State&) { return true; });
    EXPECT_THROW(simox::planning::DiscreteMotionValidator(space, free, 0.0), simox::Exception);
    EXPECT_THROW(simox::planning::DiscreteMotionValidator(space, free, NAN), simox::Exception);
}

namespace
{

/// The maze's clearance for a point robot: its distance to the wall's two blocks (x in [4.5, 5.5],
/// y below 4.8 or above 5.2); a point moves exactly as far as its state, so L = (1, 1) bounds it.
class MazeClearance final : public simox::planning::ClearanceFunction
{
  public:
    double clearance(const State& s, double /*enough*/) const override
    {
        ++queries;
        auto toBox = [&](double x0, double x1, double y0, double y1)
        {
            const double dx = std::max({x0 - s[0], 0.0, s[0] - x1});
            const double dy = std::max({y0 - s[1], 0.0, s[1] - y1});
            return std::hypot(dx, dy);
        };
        return std::min(toBox(4.5, 5.5, 0.0, 4.8), toBox(4.5, 5.5, 5.2, 10.0));
    }
    const Eigen::VectorXd& displacementBounds() const override { return bounds_; }
    mutable std::size_t queries = 0;

  private:
    Eigen::VectorXd bounds_ = Eigen::Vector2d(1.0, 1.0);
};

std::shared_ptr<const simox::planning::SpaceInformation>
clearanceMaze(std::shared_ptr<const MazeClearance> clearance, double minClearance)
{
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(simox::test::mazeFree);
    auto validator = std::make_shared<simox::planning::ClearanceMotionValidator>(
        space, checker, std::move(clearance), 0.05, minClearance);
    return std::make_shared<simox::planning::SpaceInformation>(space, checker, validator);
}

} // namespace

TEST(ClearanceMotionValidator, CoversAFreeMotionWithFewBalls)
{
    auto clearance = std::make_shared<MazeClearance>();
    const auto si = clearanceMaze(clearance, 0.01);
    CheckCounter counter;
    // x = 1, 3.5 from the wall, y from 1 to 9 (speed 8): balls of 3.5 at y = 1, 4.5 and 8, the
    // last one holding the end, which the checker checks: 4 states (3 clearance queries).
    EXPECT_TRUE(si->checkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 9), &counter));
    EXPECT_EQ(counter.states, 4u);
    EXPECT_EQ(clearance->queries, 3u);
    // The discrete validator at the same resolution checks 160 states (8 / 0.05 = 160 equal
    // parts: the end and 159 between).
    CheckCounter discrete;
    EXPECT_TRUE(simox::test::mazeSpace(0.05)->checkMotion(Eigen::Vector2d(1, 1),
                                                          Eigen::Vector2d(1, 9), &discrete));
    EXPECT_EQ(discrete.states, 160u);
}

TEST(ClearanceMotionValidator, WalksToTheEdgeOfTheLastBallBeforeTheWall)
{
    const auto si = clearanceMaze(std::make_shared<MazeClearance>(), 0.01);
    // From x = 1 to 9 at y = 1: the first ball (3.5) ends at the wall, whose state has no
    // clearance; the walk stops 0.01 inside the ball.
    const auto progress = si->walkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(9, 1), nullptr);
    EXPECT_FALSE(progress.reachedEnd);
    EXPECT_NEAR(progress.lastValid[0], 4.49, 1e-9);
    EXPECT_NEAR(progress.fraction, 3.49 / 8.0, 1e-12);
    EXPECT_FALSE(si->checkMotion(Eigen::Vector2d(1, 1), Eigen::Vector2d(9, 1), nullptr));
    // Through the passage (clearance 0.2 at its middle) it reaches the end.
    EXPECT_TRUE(si->checkMotion(Eigen::Vector2d(1, 5), Eigen::Vector2d(9, 5), nullptr));
    // Closer to the passage's side than the minimum clearance: refused, though free.
    EXPECT_FALSE(si->checkMotion(Eigen::Vector2d(1, 5.195), Eigen::Vector2d(9, 5.195), nullptr));
}

TEST(ClearanceMotionValidator, AcceptsNoMotionThatADenseCheckFindsGrazing)
{
    // Random motions, many of them clipping the wall's corners between discrete checks: every
    // one the certified validator accepts is free at every state 0.0005 apart (no grazes), and
    // it accepts most of them.
    const auto si = clearanceMaze(std::make_shared<MazeClearance>(), 0.005);
    simox::planning::Rng rng(7);
    int accepted = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const State from = si->space().sampleUniform(rng);
        State to = si->space().sampleUniformNear(from, 1.5, rng);
        if (!simox::test::mazeFree(from) || !simox::test::mazeFree(to))
            continue;
        const bool dense = longestInvalidStretch(from, to) == 0.0;
        if (si->checkMotion(from, to, nullptr))
        {
            ++accepted;
            EXPECT_TRUE(dense) << "from " << from.transpose() << " to " << to.transpose();
        }
    }
    EXPECT_GT(accepted, 1000);
    // A motion across the wall's corner (4.5, 4.8), 0.34 long: a discrete validator at 0.5
    // checks only its free end and lets it through; the certified one refuses it.
    const State from = Eigen::Vector2d(4.45, 4.6), to = Eigen::Vector2d(4.6, 4.9);
    ASSERT_GT(longestInvalidStretch(from, to), 0.0);
    EXPECT_TRUE(simox::test::mazeSpace(0.5)->checkMotion(from, to, nullptr));
    EXPECT_FALSE(si->checkMotion(from, to, nullptr));
}

TEST(ClearanceMotionValidator, PlansThroughThePassageWithoutGrazes)
{
    const auto si = clearanceMaze(std::make_shared<MazeClearance>(), 0.005);
    for (std::int64_t seed : {1, 2, 3})
    {
        simox::planning::BiRrt planner;
        planner.setup(si, {{"seed", seed}});
        const auto result = planner.solve(Eigen::Vector2d(1, 1), Eigen::Vector2d(9, 9), 10.0);
        ASSERT_TRUE(result.status.solved()) << result.status.toString();
        EXPECT_TRUE(simox::test::pathIsFree(result.path, 0.0005));
    }
}

TEST(ClearanceMotionValidator, RefusesBadArguments)
{
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(simox::test::mazeFree);
    auto clearance = std::make_shared<MazeClearance>();
    using simox::planning::ClearanceMotionValidator;
    EXPECT_THROW(ClearanceMotionValidator(space, checker, nullptr, 0.05, 0.01), simox::Exception);
    EXPECT_THROW(ClearanceMotionValidator(space, checker, clearance, 0.05, 0.0), simox::Exception);
    EXPECT_THROW(ClearanceMotionValidator(space, checker, clearance, 0.0, 0.01), simox::Exception);
    auto space3 = std::make_shared<simox::planning::StateSpace>(Eigen::Vector3d(0, 0, 0),
                                                                Eigen::Vector3d(1, 1, 1));
    EXPECT_THROW(ClearanceMotionValidator(space3, checker, clearance, 0.05, 0.01),
                 simox::Exception);
}
