// The state space: wrapping dimensions (limitless joints), the metric, interpolation along the
// shorter arc, bounds, and the joint space of a robot.
#include <simox/core/exception.hpp>
#include <simox/planning/joint_state_space.hpp>
#include <simox/planning/state_space.hpp>

#include <gtest/gtest.h>

#include <cmath>

using simox::planning::State;
using simox::planning::StateDimension;
using simox::planning::StateSpace;

namespace
{

/// x in [0, 10] (weight 2) and an angle wrapping over [-pi, pi).
StateSpace boxAndAngle()
{
    return StateSpace({StateDimension{"x", 0.0, 10.0, 2.0, false},
                       StateDimension{"angle", -M_PI, M_PI, 1.0, true}});
}

State s(double x, double angle) { return Eigen::Vector2d(x, angle); }

} // namespace

TEST(StateSpace, AWrappingDimensionTakesTheShorterWayAround)
{
    const StateSpace space = boxAndAngle();
    // From 170 to -170 degrees is +20 degrees, not -340.
    const double from = 170.0 * M_PI / 180.0, to = -170.0 * M_PI / 180.0;
    EXPECT_NEAR(space.difference(s(0, from), s(0, to))[1], 20.0 * M_PI / 180.0, 1e-12);
    EXPECT_NEAR(space.distance(s(0, from), s(0, to)), 20.0 * M_PI / 180.0, 1e-12);
    // Halfway is 180 degrees, wrapped into [-pi, pi].
    const State half = space.interpolate(s(0, from), s(0, to), 0.5);
    EXPECT_NEAR(std::abs(half[1]), M_PI, 1e-12);
    // A quarter of the way: 175 degrees; three quarters: -175 degrees.
    EXPECT_NEAR(space.interpolate(s(0, from), s(0, to), 0.25)[1], 175.0 * M_PI / 180.0, 1e-12);
    EXPECT_NEAR(space.interpolate(s(0, from), s(0, to), 0.75)[1], -175.0 * M_PI / 180.0, 1e-12);
}

TEST(StateSpace, TheMetricIsWeightedAndTheUnweightedOneIsNot)
{
    const StateSpace space = boxAndAngle();
    // dx = 3 with weight 2, d angle = 0.5: sqrt(36 + 0.25).
    EXPECT_NEAR(space.distance(s(1, 0.0), s(4, 0.5)), std::sqrt(36.25), 1e-12);
    EXPECT_NEAR(space.unweightedDistance(s(1, 0.0), s(4, 0.5)), std::sqrt(9.25), 1e-12);
}

TEST(StateSpace, BoundsHoldForBoxDimensionsAndAnyFiniteAngle)
{
    const StateSpace space = boxAndAngle();
    EXPECT_TRUE(space.satisfiesBounds(s(5, 7.0))); // 7 rad is a valid angle of the joint
    EXPECT_FALSE(space.satisfiesBounds(s(10.5, 0.0)));
    EXPECT_FALSE(space.satisfiesBounds(s(5, NAN)));
    EXPECT_FALSE(space.satisfiesBounds(Eigen::Vector3d(1, 1, 1)));
    const State enforced = space.enforceBounds(s(12, 7.0));
    EXPECT_DOUBLE_EQ(enforced[0], 10.0);
    EXPECT_NEAR(enforced[1], 7.0 - 2.0 * M_PI, 1e-12);
}

TEST(StateSpace, UniformSamplesStayInsideAndRepeatForASeed)
{
    const StateSpace space = boxAndAngle();
    simox::planning::Rng a(7), b(7);
    for (int i = 0; i < 1000; ++i)
    {
        const State x = space.sampleUniform(a);
        EXPECT_TRUE(space.satisfiesBounds(x));
        EXPECT_GE(x[1], -M_PI);
        EXPECT_LT(x[1], M_PI);
        EXPECT_EQ(x, space.sampleUniform(b));
    }
}

TEST(StateSpace, RefusesBadDimensionsWithReasons)
{
    auto message = [](std::vector<StateDimension> dimensions)
    {
        try
        {
            StateSpace space(std::move(dimensions));
        }
        catch (const simox::Exception& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message({{"a", 1.0, 0.0, 1.0, false}}).find("lower bound exceeds"), std::string::npos);
    EXPECT_NE(message({{"a", 0.0, INFINITY, 1.0, false}}).find("finite bounds"), std::string::npos);
    EXPECT_NE(message({{"a", 0.0, 1.0, 0.0, false}}).find("positive weight"), std::string::npos);
    EXPECT_NE(message({{"a", 0.0, 1.0, 1.0, true}}).find("one turn"), std::string::npos);
}

TEST(StateSpace, SimoxLimitlessJointValues)
{
    // spec/simox-xml-format.md 4: a limitless joint over [-180, 180] degrees.
    const StateSpace space({StateDimension{"joint", -M_PI, M_PI, 1.0, true}});
    const State a = Eigen::VectorXd::Constant(1, -0.75 * M_PI);
    const State b = Eigen::VectorXd::Constant(1, 0.75 * M_PI);
    EXPECT_NEAR(space.distance(a, b), 0.5 * M_PI, 1e-12);
    EXPECT_NEAR(space.interpolate(a, b, 0.6)[0], 0.95 * M_PI, 1e-12);
}
