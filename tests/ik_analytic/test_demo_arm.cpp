// The project's own demo arm (7 joints, spherical shoulder and wrist) is a Panda-type chain: the
// analytic solver must solve it without ../shared, from random seeds, verified by the engine FK.
#include "analytic_test_support.hpp"

#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>

#include <random>

namespace
{
using simox::test::BenchArm;

TEST(AnalyticIkSolver, SolvesTheDemoArmFromRandomSeeds)
{
    const BenchArm arm(std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml");
    const simox::ik::AnalyticIkSolver solver;
    std::string why;
    const simox::ik::ClosedFormFamily* family = solver.familyFor(arm.screwChain(), &why);
    ASSERT_NE(family, nullptr) << why;
    EXPECT_EQ(family->name(), "panda-type");

    std::mt19937_64 random(23);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto randomQ = [&] {
        Eigen::VectorXd q(arm.group.size());
        for (Eigen::Index j = 0; j < q.size(); ++j)
            q[j] = arm.group.lo[j] + (arm.group.hi[j] - arm.group.lo[j]) * unit(random);
        return q;
    };
    int solved = 0;
    const int queries = 500;
    for (int i = 0; i < queries; ++i)
    {
        const Eigen::VectorXd reference = randomQ();
        const simox::Pose target = arm.forward(reference);
        const simox::ik::IkResult r = solver.solve(arm.problem(target, randomQ()));
        if (!r.success)
            continue;
        ++solved;
        // Independent check: the engine's FK of the reported joints, and the limits.
        const simox::Pose reached = arm.forward(r.q);
        EXPECT_LT((reached.translation() - target.translation()).norm(), 0.1);
        EXPECT_LT(simox::kinematics::rotationAngle(reached.linear(), target.linear()), 1e-3);
        EXPECT_TRUE(arm.group.withinLimits(r.q));
    }
    std::printf("demo arm: %d / %d solved\n", solved, queries);
    EXPECT_GE(solved, queries * 999 / 1000);
}
} // namespace
