// The one damped IK loop (kinematics::solveDifferentialIk) and the search around it
// (searchDifferentialIk), which DifferentialIK, GenericIKSolver and the "jacobian" plugin run.
#include "kinematics_test_support.hpp"

#include <VirtualRobot/IK/GenericIKSolver.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>

#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/kinematics/differential_ik.hpp>

namespace simox::test
{
namespace
{
namespace kin = kinematics;

kin::DifferentialIkOptions makeOptions(double positionTolerance, double orientationTolerance,
                                       int maxSteps)
{
    kin::DifferentialIkOptions o;
    o.positionTolerance = positionTolerance;
    o.orientationTolerance = orientationTolerance;
    o.maxSteps = maxSteps;
    return o;
}

Eigen::VectorXd reference()
{
    Eigen::VectorXd q(7);
    q << 0.3, 0.5, -0.2, 1.1, 0.4, 0.3, -0.5;
    return q;
}

TEST(DifferentialIkLoop, TheModelOverloadIsTheChainLoop)
{
    const DemoArm arm;
    const std::vector<kin::PoseGoal> goals{{arm.set->tcp, arm.forward(reference()), kin::All}};
    const kin::DifferentialIkOptions options = makeOptions(0.01, 1e-4, 200);
    model::RobotData a = arm.data, b = arm.data;
    kin::DifferentialIkWorkspace wa, wb;
    const kin::DifferentialIkResult ra =
        kin::solveDifferentialIk(*arm.model, a, arm.group, goals, options, wa);
    kin::ModelIkChain chain(*arm.model, b, arm.group);
    const kin::DifferentialIkResult rb = kin::solveDifferentialIk(chain, goals, options, wb);
    EXPECT_TRUE(ra.success);
    EXPECT_EQ(ra.steps, rb.steps);
    EXPECT_EQ(a.q, b.q);
    EXPECT_LE(ra.positionError, 0.01);
    EXPECT_LE(ra.orientationError, 1e-4);
}

TEST(DifferentialIkLoop, BacktrackingNeverIncreasesTheError)
{
    const DemoArm arm;
    // Far target: the loop must not end worse than it started.
    Eigen::VectorXd far = reference();
    far[1] = -1.5;
    far[3] = -1.8;
    const std::vector<kin::PoseGoal> goals{{arm.set->tcp, arm.forward(far), kin::All}};
    kin::DifferentialIkOptions options;
    options.maxSteps = 5;
    model::RobotData data = arm.data;
    double p0 = 0.0, r0 = 0.0, p1 = 0.0, r1 = 0.0;
    kin::goalErrors(data, goals, p0, r0);
    kin::DifferentialIkWorkspace ws;
    const kin::DifferentialIkResult r =
        kin::solveDifferentialIk(*arm.model, data, arm.group, goals, options, ws);
    kin::goalErrors(data, goals, p1, r1);
    EXPECT_LE(p1 + 100.0 * r1, p0 + 100.0 * r0);
    EXPECT_LE(r.steps, 5);
    EXPECT_EQ(r.positionError, p1);
}

TEST(DifferentialIkSearch, RefusedSolutionsRestartAndTheBudgetHolds)
{
    const DemoArm arm;
    const std::vector<kin::PoseGoal> goals{{arm.set->tcp, arm.forward(reference()), kin::All}};
    const kin::DifferentialIkOptions options = makeOptions(0.1, 1e-3, 300);
    std::mt19937_64 random(5);
    int restarts = 0, accepts = 0;
    kin::DifferentialIkSearch search;
    search.maxAttempts = 4;
    search.restart = [&](Eigen::VectorXd& q)
    {
        ++restarts;
        q = randomConfiguration(arm.group, random);
    };
    search.accept = [&](const Eigen::VectorXd&)
    { return ++accepts >= 2; }; // refuse the first solution
    model::RobotData data = arm.data;
    kin::ModelIkChain chain(*arm.model, data, arm.group);
    kin::DifferentialIkWorkspace ws;
    const kin::DifferentialIkSearchResult r =
        kin::searchDifferentialIk(chain, goals, options, search, ws);
    ASSERT_TRUE(r.success);
    EXPECT_EQ(accepts, 2);
    EXPECT_EQ(r.attempts, restarts + 1);
    EXPECT_GE(r.attempts, 2);
    Eigen::VectorXd q;
    arm.group.getValues(data, q);
    EXPECT_EQ(q, r.q);

    // A total budget of 10 steps (a restart costs one), refused every time: never more.
    kin::DifferentialIkSearch tight = search;
    tight.maxAttempts = 100;
    tight.maxTotalSteps = 10;
    tight.accept = [](const Eigen::VectorXd&) { return false; };
    data = arm.data;
    const kin::DifferentialIkSearchResult t =
        kin::searchDifferentialIk(chain, goals, options, tight, ws);
    EXPECT_FALSE(t.success);
    EXPECT_LE(t.steps, 10);
    EXPECT_GE(t.attempts, 1);

    // stop() ends the search before the first restart.
    kin::DifferentialIkSearch stopped = tight;
    stopped.maxTotalSteps = -1;
    stopped.stop = [] { return true; };
    data = arm.data;
    EXPECT_EQ(kin::searchDifferentialIk(chain, goals, options, stopped, ws).attempts, 1);
}

TEST(DifferentialIkSearch, FailureLeavesTheBestConfiguration)
{
    const DemoArm arm;
    Pose unreachable = Pose::Identity();
    unreachable.translation() = Eigen::Vector3d(5000, 0, 0);
    const std::vector<kin::PoseGoal> goals{{arm.set->tcp, unreachable, kin::Position}};
    kin::DifferentialIkOptions options;
    options.maxSteps = 30;
    std::mt19937_64 random(9);
    model::RobotData data = arm.data;
    double p = 0.0, o = 0.0;
    kin::goalErrors(data, goals, p, o);
    const double initial = p;
    std::vector<double> attemptErrors; // at the end of each attempt but the last
    kin::DifferentialIkSearch search;
    search.maxAttempts = 5;
    search.restart = [&](Eigen::VectorXd& q)
    {
        kin::goalErrors(data, goals, p, o);
        attemptErrors.push_back(p);
        q = randomConfiguration(arm.group, random);
    };
    kin::ModelIkChain chain(*arm.model, data, arm.group);
    kin::DifferentialIkWorkspace ws;
    const kin::DifferentialIkSearchResult r =
        kin::searchDifferentialIk(chain, goals, options, search, ws);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.attempts, 5);
    ASSERT_EQ(attemptErrors.size(), 4u);
    kin::goalErrors(data, goals, p, o);
    EXPECT_LT(p, initial); // the arm stretched towards the target
    EXPECT_LT(attemptErrors.front(), initial);
    for (double e : attemptErrors)
        EXPECT_LE(p, e);
    Eigen::VectorXd q;
    arm.group.getValues(data, q);
    EXPECT_EQ(q, r.q);
}

TEST(DifferentialIkSearch, GenericIKSolverCountsItsSteps)
{
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(
        projectDataPath("robots/demo_arm/demo_arm.xml"), VirtualRobot::RobotIO::eStructure);
    VirtualRobot::RobotNodeSetPtr kc = robot->getRobotNodeSet("Arm");
    kc->setJointValues(std::vector<float>{0.2f, 0.5f, -0.3f, 1.0f, 0.4f, 0.6f, -0.2f});
    VirtualRobot::GenericIKSolver solver(kc, VirtualRobot::JacobiProvider::eSVDDamped);
    Eigen::Matrix4f pose = kc->getTCP()->getGlobalPose();
    pose(0, 3) += 30.0f;
    ASSERT_TRUE(solver.solve(pose, VirtualRobot::IKSolver::All, 3));
    EXPECT_GT(solver.getLastStepCount(), 0);
    EXPECT_LE(solver.getLastStepCount(), 50);
}

TEST(DifferentialIkSearch, JacobianPluginCountsRestartsInItsBudget)
{
    const DemoArm arm;
    ik::IkProblem problem =
        ik::makeIkProblem(*arm.model, arm.data, *arm.set, arm.forward(reference()));
    problem.positionTolerance = 0.1;
    problem.orientationTolerance = 1e-3;
    problem.maxIterations = 40;
    problem.maxRestarts = 1000;
    problem.isValid = [](const Eigen::VectorXd&) { return false; }; // nothing is accepted
    const ik::IkResult r = ik::JacobianIkSolver().solve(problem);
    EXPECT_FALSE(r.success);
    EXPECT_LE(r.iterations, 40);
    EXPECT_GE(r.attempts, 2);
    EXPECT_EQ(r.q.size(), 7);
}

} // namespace
} // namespace simox::test
