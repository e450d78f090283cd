// Edge checking by bisection (Simox's CSpaceSampled::isPathValid) against a brute-force dense
// check, its order, and walking a motion up to its first invalid state.
#include "planning_test_support.hpp"

#include <simox/planning/motion_validator.hpp>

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
