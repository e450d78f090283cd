// The manual's chapter 4 (Saba) as tests: 4.1 BiRrt on ArmarIII's left arm around an obstacle,
// 4.2 IK-RRT to a grasp of the water bottle with the right arm and torso, 4.2.6 shortcutting,
// 4.3 GraspRrt to a grasp of the cereal box with the left arm and torso.
// Every solution is re-checked here through the CSpace at the planners' re-check step.
#include "manual_test_support.hpp"

#include <GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h>
#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>
#include <MotionPlanning/Planner/BiRrt.h>
#include <MotionPlanning/Planner/GraspIkRrt.h>
#include <MotionPlanning/Planner/GraspRrt.h>
#include <MotionPlanning/PostProcessing/ShortcutProcessor.h>
#include <MotionPlanning/Saba.h>
#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/IK/GenericIKSolver.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/planning/path.hpp>

#include <gtest/gtest.h>

#include <algorithm>

using namespace VirtualRobot;

namespace
{

constexpr const char* kArmar = "data/simox/robots/ArmarIII/ArmarIII.xml";

/// Every state of the planners' own re-check (the path densified to a quarter of the DCD step) is
/// valid: in bounds and free of the CDManager's pairs, asked here through the CSpace's world (the
/// path's double states, as planned; the float API rounds them). Checking is discrete: between
/// these states nothing is claimed (docs/planning.md).
void expectValidDensely(const Saba::CSpaceSampledPtr& cspace, const Saba::CSpacePathPtr& path)
{
    ASSERT_TRUE(path);
    ASSERT_GE(path->getNrOfPoints(), 2u);
    const auto& space = cspace->spaceInformation()->space();
    const auto checker = cspace->validityChecker();
    const simox::planning::Path dense = simox::planning::densifyPath(
        space, path->toEnginePath(), cspace->getSamplingSizeDCD() / 4.0);
    for (std::size_t i = 0; i < dense.size(); ++i)
    {
        ASSERT_TRUE(space.satisfiesBounds(dense[i])) << "state " << i << " of " << dense.size();
        ASSERT_TRUE(checker->isValid(dense[i])) << "state " << i << " of " << dense.size();
    }
}

} // namespace

TEST(ManualSaba, BiRrtPlansTheLeftArmAroundAnObstacle) // 4.1
{
    SIMOX_REQUIRE_SHARED(kArmar);
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"));
    RobotNodeSetPtr dof = robot->getRobotNodeSet("LeftArm");
    ASSERT_TRUE(dof);
    const Eigen::VectorXf start = Eigen::VectorXf::Zero(dof->getSize());
    ObstaclePtr obstacle = Obstacle::createBox(100.0f, 100.0f, 100.0f);
    obstacle->setGlobalPose(Eigen::Affine3f(Eigen::Translation3f(0, 0, -1e5f)).matrix());

    CDManagerPtr cdm(new CDManager());
    // ArmarIII's file has LeftArmHandColModel commented out: the arm and the hand as two sets.
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftArmColModel"));
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftHandColModel"));
    cdm->addCollisionModel(robot->getRobotNodeSet("TorsoHeadColModel"));
    cdm->addCollisionModel(obstacle);

    Saba::CSpaceSampledPtr cspace(new Saba::CSpaceSampled(robot, cdm, dof, 50000, 1));
    cspace->setSamplingSize(0.1f);
    cspace->setSamplingSizeDCD(0.05f);
    ASSERT_TRUE(cspace->isConfigValid(start));

    // A random valid goal, and the obstacle where the hand passes halfway along the straight
    // joint-space motion; until start and goal stay free and the straight line is blocked.
    Eigen::VectorXf goal;
    bool blocked = false;
    for (int attempt = 0; attempt < 50 && !blocked; ++attempt)
    {
        obstacle->setGlobalPose(Eigen::Affine3f(Eigen::Translation3f(0, 0, -1e5f)).matrix());
        cspace->updateCollisionWorld();
        cspace->getRandomConfig(goal, true);
        dof->setJointValues(0.5f * (start + goal));
        const Eigen::Vector3f halfway = dof->getTCP()->getGlobalPose().block<3, 1>(0, 3);
        dof->setJointValues(start);
        obstacle->setGlobalPose(Eigen::Affine3f(Eigen::Translation3f(halfway)).matrix());
        cspace->updateCollisionWorld();
        blocked = cspace->isConfigValid(start) && cspace->isConfigValid(goal) &&
                  !cspace->isPathValid(start, goal);
    }
    ASSERT_TRUE(blocked) << "no goal whose straight line the obstacle blocks";

    Saba::BiRrtPtr rrt(new Saba::BiRrt(cspace));
    ASSERT_TRUE(rrt->setStart(start));
    ASSERT_TRUE(rrt->setGoal(goal));
    const std::vector<float> before = robot->getRobotNodeSet("Robot")->getJointValues();
    ASSERT_TRUE(rrt->plan(true)) << rrt->getStatus().toString();
    // Planning works on its own data: the robot's joints are where they were.
    EXPECT_EQ(robot->getRobotNodeSet("Robot")->getJointValues(), before);

    Saba::CSpacePathPtr solution = rrt->getSolution();
    Saba::CSpaceTreePtr tree = rrt->getTree();
    Saba::CSpaceTreePtr tree2 = rrt->getTree2();
    EXPECT_TRUE(solution->getPoint(0).isApprox(start));
    EXPECT_TRUE(solution->getPoint(solution->getNrOfPoints() - 1).isApprox(goal));
    EXPECT_GT(tree->getNrOfNodes(), 0u);
    EXPECT_GT(tree2->getNrOfNodes(), 0u);
    EXPECT_TRUE(tree->getNode(0).configuration.isApprox(start));
    expectValidDensely(cspace, solution);

    // 4.2.6: shortcutting keeps the ends and validity, and never lengthens.
    Saba::ShortcutProcessorPtr postProcessing(new Saba::ShortcutProcessor(solution, cspace));
    Saba::CSpacePathPtr smoothed = postProcessing->optimize(100);
    EXPECT_LE(smoothed->getLength(), solution->getLength() + 1e-4f);
    EXPECT_TRUE(smoothed->getPoint(0).isApprox(start));
    EXPECT_TRUE(smoothed->getPoint(smoothed->getNrOfPoints() - 1).isApprox(goal));
    expectValidDensely(cspace, smoothed);

    // The same seed, the same solution.
    Saba::BiRrtPtr again(new Saba::BiRrt(cspace));
    again->setStart(start);
    again->setGoal(goal);
    ASSERT_TRUE(again->plan(true));
    EXPECT_EQ(again->getSolution()->getPoints(), solution->getPoints());
}

TEST(ManualSaba, StartOrGoalInCollisionAreRefused)
{
    SIMOX_REQUIRE_SHARED(kArmar);
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"));
    RobotNodeSetPtr dof = robot->getRobotNodeSet("LeftArm");
    // A box around the left hand at the start.
    const Eigen::Vector3f hand = dof->getTCP()->getGlobalPose().block<3, 1>(0, 3);
    ObstaclePtr obstacle = Obstacle::createBox(200.0f, 200.0f, 200.0f);
    obstacle->setGlobalPose(Eigen::Affine3f(Eigen::Translation3f(hand)).matrix());
    CDManagerPtr cdm(new CDManager());
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftArmColModel"));
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftHandColModel"));
    cdm->addCollisionModel(obstacle);
    Saba::CSpaceSampledPtr cspace(new Saba::CSpaceSampled(robot, cdm, dof));
    Saba::BiRrt rrt(cspace);
    EXPECT_FALSE(rrt.setStart(Eigen::VectorXf::Zero(dof->getSize())));
    EXPECT_FALSE(rrt.setGoal(Eigen::VectorXf::Constant(dof->getSize(), 100.0f))); // out of limits
    EXPECT_FALSE(rrt.plan(true));
    EXPECT_EQ(rrt.getStatus().code, simox::planning::PlannerStatus::Code::InvalidRequest);
}

TEST(ManualSaba, GraspIkRrtPlansToAGraspOfTheWaterBottle) // 4.2
{
    SIMOX_REQUIRE_SHARED(kArmar);
    SIMOX_REQUIRE_SHARED("data/simox/objects/ArmarIII/WaterBottle_RightHand_200.xml");
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"));
    ManipulationObjectPtr object = ObjectIO::loadManipulationObject(
        manual_test::sharedSimox("objects/ArmarIII/WaterBottle_RightHand_200.xml"));
    GraspSetPtr graspSet = object->getGraspSet("Grasp Planner - Hand R");
    ASSERT_TRUE(graspSet);
    ASSERT_GT(graspSet->getSize(), 0u);
    RobotNodeSetPtr dof = robot->getRobotNodeSet("TorsoRightArm");

    // Put the bottle where grasp 0 is reached at a known configuration in front of the robot.
    Eigen::VectorXf reachable = Eigen::VectorXf::Zero(dof->getSize());
    reachable << 0.1f, 0.0f, 0.1f, -0.4f, 0.5f, 0.3f, 1.1f, 0.2f, 0.0f, 0.0f;
    dof->setJointValues(reachable);
    object->setGlobalPose(graspSet->getGrasp(0u)->getObjectTargetPoseGlobal(
        dof->getTCP()->getGlobalPose()));
    const Eigen::VectorXf start = Eigen::VectorXf::Zero(dof->getSize());
    dof->setJointValues(start);

    CDManagerPtr cdm(new CDManager());
    cdm->addCollisionModel(robot->getRobotNodeSet("RightArmHandColModel"));
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftArmColModel"));
    Saba::CSpaceSampledPtr cspace(new Saba::CSpaceSampled(robot, cdm, dof));
    cspace->setSamplingSize(0.1f);
    cspace->setSamplingSizeDCD(0.05f);

    GenericIKSolverPtr ikSolver(new GenericIKSolver(dof));
    ikSolver->setMaximumError(10.0f, 0.1f);
    Saba::GraspIkRrtPtr ikRrt(new Saba::GraspIkRrt(cspace, object, ikSolver, graspSet));
    ASSERT_TRUE(ikRrt->setStart(start));
    ikRrt->setMaxCycles(20000);
    ASSERT_TRUE(ikRrt->plan(true)) << ikRrt->getStatus().toString();
    Saba::CSpacePathPtr solution = ikRrt->getSolution();
    expectValidDensely(cspace, solution);
    ASSERT_TRUE(ikRrt->getSolutionGrasp());

    // The path ends with the TCP at the chosen grasp (within the solver's errors).
    dof->setJointValues(solution->getPoint(solution->getNrOfPoints() - 1));
    const Eigen::Matrix4f reached = dof->getTCP()->getGlobalPose();
    const Eigen::Matrix4f wanted =
        ikRrt->getSolutionGrasp()->getTcpPoseGlobal(object->getGlobalPose());
    EXPECT_LT((reached.block<3, 1>(0, 3) - wanted.block<3, 1>(0, 3)).norm(), 20.0f);
    dof->setJointValues(start);

    Saba::ShortcutProcessorPtr postProcessing(new Saba::ShortcutProcessor(solution, cspace));
    Saba::CSpacePathPtr smoothed = postProcessing->optimize(100);
    EXPECT_LE(smoothed->getLength(), solution->getLength() + 1e-4f);
    expectValidDensely(cspace, smoothed);
}

TEST(ManualSaba, GraspRrtPlansAGraspOfTheCerealBox) // 4.3
{
    SIMOX_REQUIRE_SHARED(kArmar);
    SIMOX_REQUIRE_SHARED("data/simox/objects/Vitalis.xml");
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"));
    ManipulationObjectPtr targetObject =
        ObjectIO::loadManipulationObject(manual_test::sharedSimox("objects/Vitalis.xml"));
    ASSERT_TRUE(targetObject && targetObject->getCollisionModel());
    RobotNodeSetPtr rns = robot->getRobotNodeSet("TorsoLeftArm");
    EndEffectorPtr eef = robot->getEndEffector("Hand L");
    ASSERT_TRUE(rns && eef);
    eef->openActors();

    // The box in front of the robot: at a known configuration, 40 mm ahead of the GCP along its
    // z-axis (the hand's approach direction), the box's thin side across the fingers (GCP x),
    // its long side along GCP y.
    Eigen::VectorXf reachable = Eigen::VectorXf::Zero(rns->getSize());
    reachable << 0.07f, 0.09f, -0.02f, -0.2f, -0.19f, 0.34f, -0.25f, -0.015f, 0.21f, -0.05f;
    rns->setJointValues(reachable);
    const Eigen::Matrix4f gcp = eef->getGCP()->getGlobalPose();
    const auto& vertices = targetObject->getCollisionModel()->getTriMeshModel()->vertices;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
    for (const Eigen::Vector3f& v : vertices)
    {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const Eigen::Vector3f extent = hi - lo;
    int order[3] = {0, 1, 2}; // the object's axes: thin, middle, long
    std::sort(order, order + 3, [&](int i, int j) { return extent[i] < extent[j]; });
    Eigen::Matrix3f axes = Eigen::Matrix3f::Zero(); // column k: the object axis on GCP axis k
    axes(order[0], 0) = 1.0f;
    axes(order[2], 1) = 1.0f;
    axes(order[1], 2) = 1.0f;
    if (axes.determinant() < 0)
        axes.col(0) *= -1.0f;
    const float depth = extent[order[1]];
    Eigen::Matrix4f objectPose = Eigen::Matrix4f::Identity();
    objectPose.block<3, 3>(0, 0) = gcp.block<3, 3>(0, 0) * axes.transpose();
    const Eigen::Vector3f centre = 0.5f * (lo + hi);
    const Eigen::Vector3f wanted =
        gcp.block<3, 1>(0, 3) + gcp.block<3, 1>(0, 2) * (0.5f * depth + 40.0f);
    objectPose.block<3, 1>(0, 3) = wanted - objectPose.block<3, 3>(0, 0) * centre;
    targetObject->setGlobalPose(objectPose);
    const Eigen::VectorXf start = Eigen::VectorXf::Zero(rns->getSize());
    rns->setJointValues(start);

    // The environment: a board behind the box, 60 mm beyond its far side; the fingers close
    // against it too (graspCollisionObjects).
    ObstaclePtr board = Obstacle::createBox(300.0f, 300.0f, 20.0f);
    Eigen::Matrix4f boardPose = gcp;
    boardPose.block<3, 1>(0, 3) = wanted + gcp.block<3, 1>(0, 2) * (0.5f * depth + 60.0f + 10.0f);
    board->setGlobalPose(boardPose);
    SceneObjectSetPtr colModelEnv(new SceneObjectSet("Environment"));
    colModelEnv->addSceneObject(board);

    // The manual's 4.3: collision detection, the quality measure, the CSpace and the planner.
    CDManagerPtr cdm(new CDManager());
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftArmColModel"));  // arm and
    cdm->addCollisionModel(robot->getRobotNodeSet("LeftHandColModel")); // hand
    cdm->addCollisionModel(robot->getRobotNodeSet("TorsoHeadColModel"));
    cdm->addCollisionModel(colModelEnv);  // environment
    cdm->addCollisionModel(targetObject); // target object
    GraspStudio::GraspQualityMeasureWrenchSpacePtr graspQuality(
        new GraspStudio::GraspQualityMeasureWrenchSpace(targetObject));
    graspQuality->calculateObjectProperties();
    Saba::CSpaceSampledPtr cspace(new Saba::CSpaceSampled(robot, cdm, rns));
    cspace->setSamplingSize(0.1f);
    cspace->setSamplingSizeDCD(0.05f);
    ASSERT_TRUE(cspace->isConfigValid(start));
    Saba::GraspRrtPtr graspRrt(
        new Saba::GraspRrt(cspace, eef, targetObject, graspQuality, colModelEnv));
    EXPECT_FALSE(graspRrt->setGoal(start));
    ASSERT_TRUE(graspRrt->setStart(start));
    graspRrt->setMaxCycles(20000);

    // Plan the motion (implicitly creates a reachable grasp).
    const std::vector<float> before = robot->getRobotNodeSet("Robot")->getJointValues();
    const bool planOK = graspRrt->plan(true);
    ASSERT_TRUE(planOK) << graspRrt->getStatus().toString();
    EXPECT_EQ(robot->getRobotNodeSet("Robot")->getJointValues(), before);
    Saba::CSpacePathPtr solution = graspRrt->getSolution();
    expectValidDensely(cspace, solution);
    EXPECT_TRUE(solution->getPoint(0).isApprox(start));
    EXPECT_GT(graspRrt->getNrOfGraspHypotheses(), 0u);

    // The planned grasps: at least the solution's, each scored above the minimum or at least
    // > 0, and the solution's one >= 0.01 with its contacts on the box.
    std::vector<Saba::GraspRrt::GraspInfo, Eigen::aligned_allocator<Saba::GraspRrt::GraspInfo>>
        vStoreGraspInfo;
    graspRrt->getGraspInfoResult(vStoreGraspInfo);
    ASSERT_FALSE(vStoreGraspInfo.empty());
    for (const auto& info : vStoreGraspInfo)
    {
        EXPECT_GT(info.graspScore, 0.0f);
        EXPECT_GE(info.contacts.size(), 3u);
        EXPECT_GE(info.rrtNodeId, 0);
    }
    Saba::GraspRrt::GraspInfo chosen;
    ASSERT_TRUE(graspRrt->getSolutionGrasp(chosen));
    EXPECT_GE(chosen.graspScore, 0.01f);
    EXPECT_LT(chosen.distanceToObject, 100.0f);

    // Re-evaluated through the manual's calls: at the final configuration the TCP sees the
    // object where the grasp info says, and closing the hand on the box is force closure.
    rns->setJointValues(solution->getPoint(solution->getNrOfPoints() - 1));
    const Eigen::Matrix4f objectInTcp =
        eef->getTcp()->getGlobalPose().inverse() * targetObject->getGlobalPose();
    EXPECT_TRUE(objectInTcp.isApprox(chosen.handToObjectTransform, 1e-3f));
    // As the planner: the fingers close against the box and the environment; the box's
    // contacts are rated.
    std::vector<EndEffector::ContactInfo> contacts;
    for (const EndEffector::ContactInfo& c :
         eef->closeActors(std::vector<SceneObjectPtr>{targetObject, board}))
        if (c.obstacle == targetObject)
            contacts.push_back(c);
    EXPECT_GE(contacts.size(), 3u);
    graspQuality->setContactPoints(contacts);
    const float quality = graspQuality->getGraspQuality();
    EXPECT_TRUE(graspQuality->isGraspForceClosure()) << graspQuality->getReason();
    EXPECT_GE(quality, 0.01f);
    EXPECT_NEAR(quality, chosen.graspScore, 1e-3f);
    eef->openActors();
    rns->setJointValues(start);

    // Shortcutting keeps the end (the grasp) and validity.
    Saba::ShortcutProcessorPtr postProcessing(new Saba::ShortcutProcessor(solution, cspace));
    Saba::CSpacePathPtr solutionOptimized = postProcessing->optimize(100);
    EXPECT_TRUE(solutionOptimized->getPoint(solutionOptimized->getNrOfPoints() - 1)
                    .isApprox(solution->getPoint(solution->getNrOfPoints() - 1)));
    expectValidDensely(cspace, solutionOptimized);
}
