// IK solvers: the manual's snippets of 3.2.7, round trips (targets from FK of random
// configurations, solutions checked by an independent FK), limits, hooks, the plugin kind.
#include "kinematics_test_support.hpp"

#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/IK/DifferentialIK.h>
#include <VirtualRobot/IK/GenericIKSolver.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/XML/ObjectIO.h>

#include <simox/ik/ik_chain.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#ifdef SIMOX_HAVE_IK_LM
#include <simox/plugins/ik_lm/lm_ik_solver.hpp>
#endif

namespace simox::test
{
namespace
{
using namespace VirtualRobot;

RobotPtr demoArm() { return RobotIO::loadRobot(projectDataPath("robots/demo_arm/demo_arm.xml"), RobotIO::eStructure); }

// Pose difference by a fresh full FK pass on a copy of the robot's data.
std::pair<double, double> errorByFk(const Robot& robot, model::NodeIndex tcp, const Eigen::Matrix4f& target)
{
    model::RobotData data = robot.data();
    model::forwardKinematics(robot.model(), data);
    const Pose goal = math::fromMatrix4f(target);
    return {(data.globalPose(tcp).translation() - goal.translation()).norm(),
            kinematics::rotationAngle(data.globalPose(tcp).linear(), goal.linear())};
}

TEST(ManualSnippets, GenericIKSolverSection327)
{
    RobotPtr robot = demoArm();
    RobotNodeSetPtr kc = robot->getRobotNodeSet("Arm");
    ASSERT_TRUE(kc);
    kc->setJointValues(std::vector<float>{0.2f, 0.5f, -0.3f, 1.0f, 0.4f, 0.6f, -0.2f});
    GenericIKSolverPtr ikSolver(new GenericIKSolver(kc, JacobiProvider::eSVDDamped));

    Eigen::Matrix4f pose = kc->getTCP()->getGlobalPose();
    pose(0, 3) += 10.0f; // move 10 mm
    bool ok = ikSolver->solve(pose, IKSolver::Position);
    ASSERT_TRUE(ok);
    EXPECT_LT(errorByFk(*robot, kc->getTCP()->getIndex(), pose).first, 1.0);

    ikSolver->setupJacobian(0.3f, 30);
    ok = ikSolver->solve(pose, IKSolver::All);
    ASSERT_TRUE(ok);
    const auto [p, r] = errorByFk(*robot, kc->getTCP()->getIndex(), pose);
    EXPECT_LT(p, 1.0);
    EXPECT_LT(r, 0.02);

    // A target far away: from the current configuration alone it may fail; 50 random seeds find it.
    kc->setJointValues(std::vector<float>{-1.0f, -0.5f, 1.0f, 0.3f, -1.0f, -0.8f, 1.0f});
    Eigen::Matrix4f far = kc->getTCP()->getGlobalPose();
    kc->setJointValues(std::vector<float>{1.0f, 0.5f, -1.0f, 1.5f, 1.0f, 0.8f, -1.0f});
    ikSolver->setRandomSeed(1);
    ok = ikSolver->solve(far, IKSolver::Position, 50);
    ASSERT_TRUE(ok);
    EXPECT_LT(errorByFk(*robot, kc->getTCP()->getIndex(), far).first, 1.0);
    Eigen::VectorXf lo, hi;
    kc->getJointLimits(lo, hi);
    EXPECT_TRUE(kc->checkJointLimits(kc->getJointValuesEigen()));
}

TEST(ManualSnippets, GraspsOfAManipulationObject)
{
    RobotPtr robot = demoArm();
    RobotNodeSetPtr kc = robot->getRobotNodeSet("Arm");
    ManipulationObjectPtr object = ObjectIO::loadManipulationObject(projectDataPath("objects/ball.xml"));
    GraspSetPtr grasps = object->getGraspSet(robot->getEndEffector("Hand"));
    ASSERT_TRUE(grasps);
    GraspPtr g = grasps->getGrasp("TopGrasp");
    ASSERT_TRUE(g);
    // Put the ball where the hand is at a reachable configuration, then start elsewhere.
    kc->setJointValues(std::vector<float>{0.3f, 0.6f, 0.1f, 1.2f, 0.2f, 0.5f, 0.1f});
    object->setGlobalPose(g->getObjectTargetPoseGlobal(kc->getTCP()->getGlobalPose()));
    kc->setJointValues(std::vector<float>{0.0f, 0.3f, 0.0f, 0.9f, 0.0f, 0.3f, 0.0f});

    GenericIKSolverPtr ikSolver(new GenericIKSolver(kc, JacobiProvider::eSVDDamped));
    ikSolver->setupJacobian(0.3f, 100);
    ASSERT_TRUE(ikSolver->solve(object, g, IKSolver::All, 20));
    const auto [p, r] = errorByFk(*robot, kc->getTCP()->getIndex(), g->getTcpPoseGlobal(object->getGlobalPose()));
    EXPECT_LT(p, 1.0);
    EXPECT_LT(r, 0.02);

    kc->setJointValues(std::vector<float>{0.0f, 0.3f, 0.0f, 0.9f, 0.0f, 0.3f, 0.0f});
    ASSERT_TRUE(ikSolver->solve(object, IKSolver::All, 20));
    ASSERT_TRUE(ikSolver->getLastGrasp());
    const auto [p2, r2] = errorByFk(*robot, kc->getTCP()->getIndex(),
                                    ikSolver->getLastGrasp()->getTcpPoseGlobal(object->getGlobalPose()));
    EXPECT_LT(p2, 1.0);
    EXPECT_LT(r2, 0.02);
}

TEST(ManualSnippets, DifferentialIKJacobianSection327)
{
    RobotPtr robot = demoArm();
    RobotNodeSetPtr rns = robot->getRobotNodeSet("Arm");
    rns->setJointValues(std::vector<float>{0.1f, 0.4f, 0.2f, 0.8f, -0.3f, 0.5f, 0.2f});
    DifferentialIKPtr j(new DifferentialIK(rns));
    RobotNodePtr tcp = rns->getTcp();
    Eigen::Matrix4f targetPose = tcp->getGlobalPose();
    targetPose(2, 3) += 50.0f;
    j->setGoal(targetPose, tcp, IKSolver::Position);
    Eigen::MatrixXf jac = j->getJacobianMatrix();
    ASSERT_EQ(jac.rows(), 3);
    ASSERT_EQ(jac.cols(), 7);
    Eigen::MatrixXf jacI = j->getPseudoInverseJacobianMatrix(tcp, IKSolver::All);
    ASSERT_EQ(jacI.rows(), 7);
    ASSERT_EQ(jacI.cols(), 6);
    EXPECT_LT((j->getJacobianMatrix(tcp, IKSolver::All) * jacI - Eigen::MatrixXf::Identity(6, 6)).norm(), 1e-3);
    // The Jacobi demo: only the Z row.
    EXPECT_TRUE(j->getJacobianMatrix(tcp, IKSolver::Z).row(0).isApprox(jac.row(2)));
    EXPECT_NEAR(j->getErrorPosition(tcp), 50.0f, 1e-3f);
    EXPECT_FALSE(j->checkTolerances());
    EXPECT_TRUE(j->solveIK(0.3f, 0.0f, 50));
    EXPECT_LT(j->getErrorPosition(tcp), 5.0f);
}

TEST(GenericIKSolver, HooksRejectOrShortCut)
{
    RobotPtr robot = demoArm();
    RobotNodeSetPtr kc = robot->getRobotNodeSet("Arm");
    GenericIKSolver solver(kc, JacobiProvider::eSVDDamped);
    Eigen::Matrix4f pose = kc->getTCP()->getGlobalPose();
    pose(1, 3) += 20.0f;
    int reachabilityCalls = 0;
    solver.setReachabilityCheck([&](const Eigen::Matrix4f&) { ++reachabilityCalls; return false; });
    EXPECT_FALSE(solver.solve(pose, IKSolver::Position, 5));
    EXPECT_EQ(reachabilityCalls, 1);
    solver.setReachabilityCheck({});
    int validityCalls = 0;
    solver.collisionDetection([&] { ++validityCalls; return false; }); // everything "in collision"
    EXPECT_FALSE(solver.solve(pose, IKSolver::Position, 3));
    // Called for each attempt that reached the tolerances, and only then.
    EXPECT_GE(validityCalls, 1);
    EXPECT_LE(validityCalls, 3);
    solver.collisionDetection(std::function<bool()>());
    EXPECT_TRUE(solver.solve(pose, IKSolver::Position, 3));
}

// The manual's collisionDetection(cdm): a solution in collision with an obstacle is rejected and
// the solver goes on from random starts until it finds one that is free.
TEST(GenericIKSolver, CollisionDetectionThroughCDManager)
{
    RobotPtr robot = RobotIO::loadRobot(projectDataPath("robots/demo_arm/demo_arm.xml"), RobotIO::eCollisionModel);
    RobotNodeSetPtr kc = robot->getRobotNodeSet("Arm");
    ASSERT_TRUE(kc);
    const std::vector<float> start{0.3f, 0.6f, 0.1f, 1.2f, 0.2f, 0.5f, 0.1f};
    kc->setJointValues(start);
    const Eigen::Matrix4f target = kc->getTCP()->getGlobalPose();
    // A 120 mm box on the elbow: the start configuration (an exact solution) collides.
    ObstaclePtr obstacle = Obstacle::createBox(120.0f, 120.0f, 120.0f);
    obstacle->setGlobalPose(robot->getRobotNode("Joint4")->getGlobalPose());
    CDManagerPtr cdm(new CDManager());
    cdm->addCollisionPair(kc, obstacle);
    ASSERT_TRUE(cdm->isInCollision());

    GenericIKSolver solver(kc, JacobiProvider::eSVDDamped);
    solver.setMaximumError(1.0f, 0.02f);
    solver.setRandomSeed(3);
    // Without the check the solver keeps the colliding start: it already reaches the target.
    ASSERT_TRUE(solver.solve(target, IKSolver::Position, 50));
    EXPECT_TRUE(cdm->isInCollision());

    solver.collisionDetection(cdm);
    kc->setJointValues(start);
    ASSERT_TRUE(solver.solve(target, IKSolver::Position, 50));
    EXPECT_FALSE(cdm->isInCollision());
    EXPECT_LT(errorByFk(*robot, kc->getTCP()->getIndex(), target).first, 1.0);
    EXPECT_TRUE(kc->checkJointLimits(kc->getJointValuesEigen()));
    EXPECT_GT((kc->getJointValuesEigen() - Eigen::Map<const Eigen::VectorXf>(start.data(), 7)).norm(), 0.05f);

    // A box around the target itself: every solution puts the last link into it.
    ObstaclePtr aroundTarget = Obstacle::createBox(400.0f, 400.0f, 400.0f, {}, "around_target");
    aroundTarget->setGlobalPose(target);
    CDManagerPtr blocked(new CDManager());
    blocked->addCollisionPair(kc, aroundTarget);
    ASSERT_TRUE(blocked->isInCollision());
    solver.collisionDetection(blocked);
    kc->setJointValues(start);
    EXPECT_FALSE(solver.solve(target, IKSolver::Position, 5));

    solver.collisionDetection(CDManagerPtr()); // null: no check
    kc->setJointValues(start);
    EXPECT_TRUE(solver.solve(target, IKSolver::Position, 5));
}

// Round trips through the plugin interface: targets = FK of random configurations.
struct RoundTrip
{
    int solved = 0;
    int total = 0;
};

RoundTrip roundTrips(const ik::IkSolverPlugin& solver, const std::string& file, const std::string& setName,
                     int count, int restarts, double posTol, double rotTol)
{
    const auto m = loadStructure(file);
    const model::NodeSetSpec* set = m->findNodeSet(setName);
    EXPECT_NE(set, nullptr);
    const kinematics::JointGroup group(*m, set->nodes);
    const model::RobotData start(*m);
    std::mt19937_64 random(11);
    RoundTrip result;
    for (int i = 0; i < count; ++i)
    {
        model::RobotData data = start;
        group.setValues(*m, data, randomConfiguration(group, random));
        ik::IkProblem problem = ik::makeIkProblem(*m, start, *set, data.globalPose(set->tcp));
        problem.seed = randomConfiguration(group, random);
        problem.positionTolerance = posTol;
        problem.orientationTolerance = rotTol;
        problem.maxIterations = 500 * (restarts + 1);
        problem.maxRestarts = restarts;
        problem.randomSeed = static_cast<std::uint64_t>(i);
        const ik::IkResult r = solver.solve(problem);
        ++result.total;
        if (!r.success)
            continue;
        // Independent check: set the solution on a fresh copy and run a full FK.
        model::RobotData check = start;
        check.enforceJointLimits = false;
        group.setValues(*m, check, r.q);
        model::forwardKinematics(*m, check);
        const double p = (check.globalPose(set->tcp).translation() - problem.target.translation()).norm();
        const double a = kinematics::rotationAngle(check.globalPose(set->tcp).linear(), problem.target.linear());
        EXPECT_LT(p, posTol);
        EXPECT_LT(a, rotTol);
        EXPECT_TRUE(group.withinLimits(r.q));
        EXPECT_NEAR(r.positionError, p, 1e-9);
        if (p < posTol && a < rotTol && group.withinLimits(r.q))
            ++result.solved;
    }
    return result;
}

TEST(JacobianIkSolver, RoundTripsOnTheDemoArmWithRestarts)
{
    const ik::JacobianIkSolver solver;
    const RoundTrip r = roundTrips(solver, projectDataPath("robots/demo_arm/demo_arm.xml"), "Arm", 50, 10, 0.1, 1e-3);
    EXPECT_GE(r.solved, 48) << r.solved << "/" << r.total;
}

TEST(JacobianIkSolver, WorksWithForwardKinematicsOnly)
{
    const auto m = loadStructure(projectDataPath("robots/demo_arm/demo_arm.xml"));
    const model::NodeSetSpec* set = m->findNodeSet("Arm");
    const kinematics::JointGroup group(*m, set->nodes);
    const model::RobotData start(*m);
    ik::IkProblem problem;
    problem.dof = static_cast<std::size_t>(group.size());
    problem.lowerLimits = group.lo;
    problem.upperLimits = group.hi;
    problem.forwardKinematics = [&](const Eigen::VectorXd& q) {
        model::RobotData data = start;
        data.enforceJointLimits = false;
        group.setValues(*m, data, q);
        return data.globalPose(set->tcp);
    };
    Eigen::VectorXd reference(7);
    reference << 0.3, 0.5, -0.2, 1.1, 0.4, 0.3, -0.5;
    problem.target = problem.forwardKinematics(reference);
    problem.seed = reference + Eigen::VectorXd::Constant(7, 0.15);
    problem.positionTolerance = 0.1;
    problem.orientationTolerance = 1e-3;
    const ik::IkResult r = ik::JacobianIkSolver().solve(problem);
    EXPECT_TRUE(r.success) << r.message << " " << r.positionError << " " << r.orientationError;
    EXPECT_LT(r.positionError, 0.1);
}

TEST(IkSolverPlugin, JacobianIsBuiltIn)
{
    plugin::PluginRegistry registry;
    plugin::registerBuiltinPlugins(registry);
    auto solver = registry.create<ik::IkSolverPlugin>("jacobian");
    ASSERT_TRUE(solver);
    EXPECT_EQ(solver->name(), "jacobian");
}

TEST(IkChain, VerifySolutionRejectsOutOfLimitsAndBadPoses)
{
    ik::IkProblem problem;
    problem.dof = 1;
    problem.lowerLimits = Eigen::VectorXd::Constant(1, -1.0);
    problem.upperLimits = Eigen::VectorXd::Constant(1, 1.0);
    problem.forwardKinematics = [](const Eigen::VectorXd& q) { return math::translation(Eigen::Vector3d(100 * q[0], 0, 0)); };
    problem.target = math::translation(Eigen::Vector3d(150, 0, 0));
    problem.positionTolerance = 0.1;
    ik::IkResult r;
    ik::verifySolution(problem, Eigen::VectorXd::Constant(1, 1.5), r); // reaches, but out of limits
    EXPECT_FALSE(r.success);
    EXPECT_NEAR(r.positionError, 0.0, 1e-12);
    problem.target = math::translation(Eigen::Vector3d(50, 0, 0));
    ik::verifySolution(problem, Eigen::VectorXd::Constant(1, 0.5), r);
    EXPECT_TRUE(r.success);
    ik::verifySolution(problem, Eigen::VectorXd::Constant(1, 0.502), r); // 0.2 mm off
    EXPECT_FALSE(r.success);
}

#ifdef SIMOX_HAVE_IK_LM
TEST(LmIkSolver, RoundTripsOnPandaUr5AndArmarOneAttempt)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    const ik::LmIkSolver solver;
    for (const auto& [file, set] : {std::pair<std::string, std::string>{sharedPath("bench/robots/panda.xml").string(), "Arm"},
                                    {sharedPath("bench/robots/ur5.xml").string(), "Arm"},
                                    {projectDataPath("robots/demo_arm/demo_arm.xml"), "Arm"}})
    {
        const RoundTrip r = roundTrips(solver, file, set, 200, 0, 0.1, 1e-3);
        // One attempt from a random seed: a local method cannot solve every query (measured:
        // Panda 91, UR5 over 120, demo arm 106 of 200).
        EXPECT_GE(r.solved, 80) << file << ": " << r.solved << "/" << r.total;
    }
}

TEST(LmIkSolver, RestartsSolveEveryRoundTrip)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    const ik::LmIkSolver solver;
    for (const auto& [file, set] : {std::pair<std::string, std::string>{sharedPath("bench/robots/panda.xml").string(), "Arm"},
                                    {sharedPath("bench/robots/ur5.xml").string(), "Arm"},
                                    {sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string(), "TorsoRightArm"}})
    {
        const RoundTrip r = roundTrips(solver, file, set, 200, 20, 0.1, 1e-3);
        EXPECT_GE(r.solved, 199) << file << ": " << r.solved << "/" << r.total;
    }
}
#endif

} // namespace
} // namespace simox::test
