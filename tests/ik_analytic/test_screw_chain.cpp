// The product-of-exponentials view of the bench robots reproduces the engine's kinematics.
#include "analytic_test_support.hpp"

#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>

#include <random>

namespace
{
using simox::test::BenchArm;
using simox::test::benchFile;

void expectForwardMatchesEngine(const std::string& xml)
{
    const BenchArm arm(xml);
    const simox::ik::ScrewChain chain = arm.screwChain();
    ASSERT_EQ(chain.dof(), arm.group.size());
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 100; ++i)
    {
        Eigen::VectorXd q(chain.dof());
        for (Eigen::Index j = 0; j < q.size(); ++j)
            q[j] = arm.group.lo[j] + (arm.group.hi[j] - arm.group.lo[j]) * unit(random);
        const simox::Pose engine = arm.forward(q), screw = chain.forward(q);
        EXPECT_LT((engine.translation() - screw.translation()).norm(), 1e-9);
        EXPECT_LT((engine.linear() - screw.linear()).norm(), 1e-12);
    }
}
} // namespace

TEST(ScrewChain, PandaMatchesEngineForwardKinematics)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    expectForwardMatchesEngine(benchFile("robots/panda.xml"));
}

TEST(ScrewChain, Ur5MatchesEngineForwardKinematics)
{
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    expectForwardMatchesEngine(benchFile("robots/ur5.xml"));
}

TEST(ScrewChain, Ur5HomeIsTheDatasheetPose)
{
    // bench README: UR5 at zero puts tool0 at (-817.25, -191.45, -5.491) mm.
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    const simox::ik::ScrewChain chain = BenchArm(benchFile("robots/ur5.xml")).screwChain();
    EXPECT_LT((chain.home.translation() - Eigen::Vector3d(-817.25, -191.45, -5.491)).norm(), 1e-3);
}

TEST(ScrewChain, FitIntoLimitsShiftsByFullTurnsTowardsTheSeed)
{
    simox::ik::ScrewChain chain;
    chain.axes.assign(2, Eigen::Vector3d::UnitZ());
    chain.points.assign(2, Eigen::Vector3d::Zero());
    chain.lowerLimits = Eigen::Vector2d(-0.0175, -2.0 * M_PI);
    chain.upperLimits = Eigen::Vector2d(3.7525, 2.0 * M_PI);
    Eigen::VectorXd q = Eigen::Vector2d(-2.8, 1.0);
    // Joint 0: -2.8 is outside, -2.8 + 2 pi = 3.483 inside. Joint 1: 1 and 1 - 2 pi both fit;
    // the seed -5 picks 1 - 2 pi.
    ASSERT_TRUE(chain.fitIntoLimits(q, Eigen::Vector2d(0.0, -5.0)));
    EXPECT_NEAR(q[0], -2.8 + 2.0 * M_PI, 1e-12);
    EXPECT_NEAR(q[1], 1.0 - 2.0 * M_PI, 1e-12);
    Eigen::VectorXd outside = Eigen::Vector2d(-1.0, 0.0); // -1 and 5.28 are both outside joint 0
    EXPECT_FALSE(chain.fitIntoLimits(outside, Eigen::Vector2d::Zero()));
}

TEST(ScrewChain, NonSerialOrderIsAClearError)
{
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    const BenchArm arm(benchFile("robots/ur5.xml"));
    simox::ik::IkProblem p = arm.problem(simox::Pose::Identity(), Eigen::VectorXd::Zero(6));
    std::swap(p.jointNodes[1], p.jointNodes[2]);
    try
    {
        simox::ik::extractScrewChain(p);
        FAIL() << "expected an exception";
    }
    catch (const std::exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("not an ancestor"), std::string::npos) << e.what();
    }
}

TEST(AnalyticIkSolver, ChainWithoutAModelFailsWithAReason)
{
    const simox::ik::AnalyticIkSolver solver;
    simox::ik::IkProblem p;
    p.dof = 1;
    p.lowerLimits = p.upperLimits = Eigen::VectorXd::Zero(1);
    p.forwardKinematics = [](const Eigen::VectorXd&) { return simox::Pose::Identity(); };
    const simox::ik::IkResult r = solver.solve(p);
    EXPECT_FALSE(r.success);
    EXPECT_NE(r.message.find("model"), std::string::npos) << r.message;
}
