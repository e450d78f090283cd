// The one joint-limit rule (model::limitJointValue) and everything that applies it: setting
// values (applyJointLimits), joint groups and the IK chain.
#include "kinematics_test_support.hpp"

#include <simox/ik/ik_chain.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/model/joint.hpp>

#include <cmath>
#include <limits>

namespace simox::test
{
namespace
{

constexpr double kTurn = 2.0 * M_PI;

model::Joint revolute(double lo, double hi, bool limitless = false)
{
    model::Joint j;
    j.type = model::JointType::Revolute;
    j.limits = {lo, hi, limitless};
    return j;
}

TEST(JointLimits, ClampsAtAndBeyondTheBoundaries)
{
    EXPECT_EQ(model::limitJointValue(-1.0, -1.0, 2.0, false), -1.0);
    EXPECT_EQ(model::limitJointValue(2.0, -1.0, 2.0, false), 2.0);
    EXPECT_EQ(model::limitJointValue(0.5, -1.0, 2.0, false), 0.5);
    EXPECT_EQ(model::limitJointValue(-1.0 - 1e-12, -1.0, 2.0, false), -1.0);
    EXPECT_EQ(model::limitJointValue(2.0 + 1e-12, -1.0, 2.0, false), 2.0);
    EXPECT_EQ(model::limitJointValue(100.0, -1.0, 2.0, false), 2.0);
    EXPECT_EQ(model::limitJointValue(std::numeric_limits<double>::infinity(), -1.0, 2.0, true),
              2.0);
    EXPECT_EQ(model::limitJointValue(-std::numeric_limits<double>::infinity(), -1.0, 2.0, true),
              -1.0);
}

TEST(JointLimits, WrappingMovesByWholeTurnsThenClamps)
{
    // A full-turn range: every angle has its equivalent inside.
    EXPECT_NEAR(model::limitJointValue(M_PI + 0.5, -M_PI, M_PI, true), -M_PI + 0.5, 1e-12);
    EXPECT_NEAR(model::limitJointValue(-M_PI - 0.5, -M_PI, M_PI, true), M_PI - 0.5, 1e-12);
    EXPECT_NEAR(model::limitJointValue(10.0, -M_PI, M_PI, true), 10.0 - 2.0 * kTurn, 1e-12);
    EXPECT_NEAR(model::limitJointValue(-10.0, -M_PI, M_PI, true), -10.0 + 2.0 * kTurn, 1e-12);
    EXPECT_EQ(model::limitJointValue(M_PI, -M_PI, M_PI, true), M_PI);
    EXPECT_EQ(model::limitJointValue(-M_PI, -M_PI, M_PI, true), -M_PI);
    // Wider than a turn: the nearest equivalent below hi.
    EXPECT_NEAR(model::limitJointValue(7.0, -kTurn, kTurn, true), 7.0 - kTurn, 1e-12);
    // Narrower than a turn: the wrapped value may still lie outside, and is then clamped.
    EXPECT_EQ(model::limitJointValue(4.0, 0.0, 1.0, true), 0.0); // 4 - 2 pi < 0
    EXPECT_NEAR(model::limitJointValue(6.5, 0.0, 1.0, true), 6.5 - kTurn, 1e-12);
    // wrapTowardsLimits alone does not clamp.
    EXPECT_NEAR(model::wrapTowardsLimits(4.0, 0.0, 1.0), 4.0 - kTurn, 1e-12);
    EXPECT_EQ(model::wrapTowardsLimits(0.5, 0.0, 1.0), 0.5);
}

TEST(JointLimits, NaNStaysNaNInTheRuleAndBecomesTheMiddleWhenSet)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(std::isnan(model::limitJointValue(nan, -1.0, 2.0, false)));
    EXPECT_TRUE(std::isnan(model::limitJointValue(nan, -1.0, 2.0, true)));
    EXPECT_EQ(model::applyJointLimits(revolute(-1.0, 2.0), nan), 0.5);
}

TEST(JointLimits, ApplyJointLimitsWrapsOnlyLimitlessJoints)
{
    // Simox's rule when a value is set: a limited joint is clamped even when its range is a full
    // turn.
    EXPECT_EQ(model::applyJointLimits(revolute(-M_PI, M_PI), M_PI + 0.5), M_PI);
    EXPECT_NEAR(model::applyJointLimits(revolute(-M_PI, M_PI, true), M_PI + 0.5), -M_PI + 0.5,
                1e-12);
    EXPECT_NEAR(model::applyJointLimits(revolute(-M_PI, M_PI, true), 10.0), 10.0 - 2.0 * kTurn,
                1e-12);
    model::Joint prismatic;
    prismatic.type = model::JointType::Prismatic;
    prismatic.limits = {-10.0, 10.0, true}; // limitless means nothing for a prismatic joint
    EXPECT_EQ(model::applyJointLimits(prismatic, 25.0), 10.0);
    EXPECT_EQ(model::applyJointLimits(model::Joint{}, 3.0), 0.0); // fixed
}

TEST(JointLimits, SearchesWrapJointsThatCoverAFullTurn)
{
    EXPECT_TRUE(model::coversFullTurn(revolute(-M_PI, M_PI)));
    EXPECT_TRUE(model::coversFullTurn(revolute(-1.0, 1.0, true)));
    EXPECT_TRUE(model::coversFullTurn(revolute(-kTurn, kTurn)));
    EXPECT_FALSE(model::coversFullTurn(revolute(-3.0, 3.0)));
    model::Joint prismatic;
    prismatic.type = model::JointType::Prismatic;
    prismatic.limits = {-10.0, 10.0, true};
    EXPECT_FALSE(model::coversFullTurn(prismatic));
}

TEST(JointLimits, JointGroupAndIkChainApplyTheSameRule)
{
    const DemoArm arm;
    const model::RobotModel& m = *arm.model;
    const model::NodeSetSpec* set = arm.set;
    const kinematics::JointGroup& group = arm.group;
    const ik::IkProblem problem = ik::makeIkProblem(m, arm.data, *set, Pose::Identity());
    const ik::IkChain chain(problem);
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> wide(-12.0, 12.0);
    for (int k = 0; k < 200; ++k)
    {
        Eigen::VectorXd q(group.size());
        for (Eigen::Index i = 0; i < q.size(); ++i)
            q[i] = wide(random);
        Eigen::VectorXd a = q, b = q;
        group.clampToLimits(a);
        chain.clampToLimits(b);
        for (Eigen::Index i = 0; i < q.size(); ++i)
        {
            const model::Joint& joint = m.node(set->nodes[static_cast<std::size_t>(i)]).joint;
            const double expected = model::limitJointValue(q[i], joint.limits.lo, joint.limits.hi,
                                                           model::coversFullTurn(joint));
            EXPECT_EQ(a[i], expected);
            EXPECT_EQ(b[i], expected);
            EXPECT_EQ(chain.wraps(i), model::coversFullTurn(joint));
        }
        EXPECT_TRUE(group.withinLimits(a, 0.0));
    }
}

TEST(JointLimits, WithinLimitsToleratesWholeTurnsOnlyForWrappingJoints)
{
    const DemoArm arm;
    const kinematics::JointGroup& group = arm.group;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(group.size());
    EXPECT_TRUE(group.withinLimits(q));
    q[0] = group.hi[0] + 1e-10; // within the default tolerance of 1e-9
    EXPECT_TRUE(group.withinLimits(q));
    EXPECT_FALSE(group.withinLimits(q, 0.0));
    q[0] = group.lo[0] + kTurn; // the demo arm's joints span less than a turn: no wrap
    EXPECT_FALSE(group.withinLimits(q));
    q[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(group.withinLimits(q));
}

} // namespace
} // namespace simox::test

namespace simox::test
{
namespace
{

TEST(JointLimits, WithinJointLimitsAllowsAValueAsItIs)
{
    const model::Joint bounded = revolute(-1.0, 2.0);
    EXPECT_TRUE(model::withinJointLimits(bounded, -1.0));
    EXPECT_TRUE(model::withinJointLimits(bounded, 2.0));
    EXPECT_TRUE(model::withinJointLimits(bounded, 0.5));
    EXPECT_FALSE(model::withinJointLimits(bounded, 2.0 + 1e-12));
    EXPECT_FALSE(model::withinJointLimits(bounded, -1.0 - 1e-12));
    EXPECT_FALSE(model::withinJointLimits(bounded, std::nan("")));
    EXPECT_FALSE(model::withinJointLimits(bounded, std::numeric_limits<double>::infinity()));
    // A limitless revolute joint takes any finite angle, a whole turn out or many.
    const model::Joint limitless = revolute(-M_PI, M_PI, true);
    EXPECT_TRUE(model::withinJointLimits(limitless, 7.0 * M_PI));
    EXPECT_TRUE(model::withinJointLimits(limitless, -100.0));
    EXPECT_FALSE(model::withinJointLimits(limitless, std::nan("")));
    EXPECT_FALSE(model::withinJointLimits(limitless, -std::numeric_limits<double>::infinity()));
}

} // namespace
} // namespace simox::test
