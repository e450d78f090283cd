// The manual's 3.2.6 (workspace analysis) as tests, written as its snippets read: a reachability
// map of ArmarIII's TorsoRightArm created, filled, saved, loaded and queried (reachable grasps of
// a bottle), a manipulability map with the joint-limit penalty and smoothing, base
// placement from a grasp with WorkspaceGrid, and Simox's own WorkspaceGrid case (spec 1.11).
#include "manual_test_support.hpp"

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Workspace/Manipulability.h>
#include <VirtualRobot/Workspace/PoseQualityExtendedManipulability.h>
#include <VirtualRobot/Workspace/PoseQualityManipulability.h>
#include <VirtualRobot/Workspace/Reachability.h>
#include <VirtualRobot/Workspace/WorkspaceGrid.h>
#include <VirtualRobot/Workspace/WorkspaceRepresentation.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace VirtualRobot;

namespace
{

constexpr const char* kArmar = "data/simox/robots/ArmarIII/ArmarIII.xml";

std::string tempFile(const std::string& name)
{
    const auto dir = std::filesystem::temp_directory_path() / ("simox_manual_ws_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

/// The configuration of TorsoRightArm the manual's planning test reaches the bottle with.
Eigen::VectorXf knownConfiguration()
{
    Eigen::VectorXf q(10);
    q << 0.1f, 0.0f, 0.1f, -0.4f, 0.5f, 0.3f, 1.1f, 0.2f, 0.0f, 0.0f;
    return q;
}

/// The object to grasp: a bottle with three grasps of ArmarIII's right hand (built here, so the
/// test depends on no object file): the object 80 mm along the TCP's z, turned about it, offset.
ManipulationObjectPtr bottle(const std::string& robotType)
{
    ManipulationObjectPtr object(new ManipulationObject("bottle"));
    GraspSetPtr set(new GraspSet("Grasp Planner - Hand R", robotType, "Hand R"));
    for (int i = 0; i < 3; ++i)
    {
        Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
        t.block<3, 3>(0, 0) = Eigen::AngleAxisf(0.5f * float(i), Eigen::Vector3f::UnitZ()).toRotationMatrix();
        t.block<3, 1>(0, 3) = Eigen::Vector3f(20.0f * float(i), 0, 80);
        set->addGrasp(GraspPtr(new Grasp("grasp" + std::to_string(i), robotType, "Hand R", t)));
    }
    object->addGraspSet(set);
    return object;
}

} // namespace

TEST(ManualWorkspace, ReachabilityCreateFillSaveLoadAndQuery)
{
    SIMOX_REQUIRE_SHARED(kArmar);
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"), RobotIO::eStructure);
    RobotNodeSetPtr rns = robot->getRobotNodeSet("TorsoRightArm");
    RobotNodePtr baseNode = robot->getRobotNode("Platform");
    RobotNodePtr tcpNode = rns->getTCP();
    SceneObjectSetPtr staticModel, dynamicModel; // no self-collision checks here
    float discreTr = 100.0f, discreRo = 0.8f;

    // The bounds as the manual's Manipulability snippet determines them.
    ManipulabilityPtr bounds(new Manipulability(robot));
    bounds->setManipulabilityMeasure(PoseQualityManipulabilityPtr(new PoseQualityManipulability(rns)));
    float minB[6], maxB[6], maxManip;
    ASSERT_TRUE(bounds->checkForParameters(rns, 2000, minB, maxB, maxManip, baseNode, tcpNode));

    // -- Creation
    ReachabilityPtr reachSpace(new Reachability(robot));
    reachSpace->initialize(rns, discreTr, discreRo, minB, maxB, staticModel, dynamicModel, baseNode, tcpNode);
    reachSpace->print();
    EXPECT_EQ(reachSpace->getNumVoxels(0), int(std::floor((maxB[0] - minB[0]) / discreTr)) + 1);

    // -- Filling with data and IO (the manual adds 1 mio poses; 100000 keep the test short)
    ManipulationObjectPtr object = bottle(robot->getType());
    GraspSetPtr allGrasps = object->getGraspSet("Grasp Planner - Hand R");
    ASSERT_TRUE(allGrasps);
    rns->setJointValues(knownConfiguration());
    object->setGlobalPose(allGrasps->getGrasp(0u)->getObjectTargetPoseGlobal(tcpNode->getGlobalPose()));
    reachSpace->addCurrentTCPPose(); // the known configuration is surely in the map
    const Eigen::Matrix4f knownTcp = tcpNode->getGlobalPose();
    reachSpace->addRandomTCPPoses(100000);
    reachSpace->print();
    EXPECT_EQ(reachSpace->getBuildUpLoops(), 100001);
    EXPECT_GT(reachSpace->getNumFilledVoxels(), 1000);
    const std::string file = tempFile("myReachFile.bin");
    reachSpace->save(file);
    const int filled = reachSpace->getNumFilledVoxels();
    const simox::workspace::WorkspaceMap before = reachSpace->map();
    reachSpace.reset(new Reachability(robot));
    reachSpace->load(file);
    reachSpace->print();
    EXPECT_EQ(reachSpace->getNumFilledVoxels(), filled);
    EXPECT_TRUE(reachSpace->map().sameEntries(before));
    EXPECT_EQ(reachSpace->getBuildUpLoops(), 100001);
    EXPECT_EQ(reachSpace->getTCP()->getName(), "TCP R");
    EXPECT_EQ(reachSpace->getBaseNode()->getName(), "Platform");

    // -- Queries
    EXPECT_TRUE(reachSpace->isReachable(knownTcp));
    EXPECT_GT(reachSpace->getEntry(knownTcp), 0);
    // The map is relative to the platform: moving the robot moves the reachable poses along.
    Eigen::Matrix4f moved = Eigen::Matrix4f::Identity();
    moved.block<3, 1>(0, 3) = Eigen::Vector3f(2000, -1000, 0);
    robot->setGlobalPose(moved);
    EXPECT_TRUE(reachSpace->isReachable(tcpNode->getGlobalPose()));
    EXPECT_FALSE(reachSpace->isReachable(knownTcp)); // 2.2 m away from the moved robot
    robot->setGlobalPose(Eigen::Matrix4f::Identity());

    // get all grasps that are reachable
    GraspSetPtr reachableGrasps = reachSpace->getReachableGrasps(allGrasps, object);
    EXPECT_TRUE(reachableGrasps->hasGrasp(allGrasps->getGrasp(0u)));
    EXPECT_LE(reachableGrasps->getSize(), allGrasps->getSize());
    Eigen::Matrix4f farAway = object->getGlobalPose();
    farAway(0, 3) += 5000.0f;
    object->setGlobalPose(farAway);
    EXPECT_EQ(reachSpace->getReachableGrasps(allGrasps, object)->getSize(), 0u);

    const Eigen::Matrix4f sampled = reachSpace->sampleReachablePose();
    EXPECT_TRUE(reachSpace->isReachable(sampled));
    // A cut at the known TCP's height and orientation: every cell reads the map's entry there.
    auto cut = reachSpace->createCut(knownTcp, discreTr);
    ASSERT_EQ(cut->entries.rows(), int(std::ceil((cut->maxBounds[0] - cut->minBounds[0]) / discreTr)));
    const Eigen::Matrix4f toGlobal = reachSpace->getToGlobalTransformation();
    Eigen::Matrix4f inBase = toGlobal.inverse() * knownTcp;
    int cutFilled = 0;
    for (int i = 0; i < cut->entries.rows(); ++i)
        for (int j = 0; j < cut->entries.cols(); ++j)
        {
            inBase(0, 3) = cut->minBounds[0] + (i + 0.5f) * discreTr;
            inBase(1, 3) = cut->minBounds[1] + (j + 0.5f) * discreTr;
            ASSERT_EQ(cut->entries(i, j), reachSpace->getEntry(toGlobal * inBase)) << i << "," << j;
            cutFilled += cut->entries(i, j) > 0;
        }
    EXPECT_GT(cutFilled, 0);
    long filled3d = 0, border3d = 0;
    double volFilled = 0, volBorder = 0;
    reachSpace->computeVolumeInformation(filled3d, border3d, volFilled, volBorder);
    EXPECT_GT(filled3d, 10);
    EXPECT_LE(border3d, filled3d);
    EXPECT_NEAR(volFilled, filled3d * 1e-3, 1e-3 * filled3d * 0.3); // cells of (0.09-0.1 m)^3
    const int before3 = reachSpace->getNumFilledVoxels();
    reachSpace->fillHoles(4);
    EXPECT_GE(reachSpace->getNumFilledVoxels(), before3);
    reachSpace->binarize();
    EXPECT_EQ(reachSpace->getMaxEntry(), 1);

    // A map of another robot type is refused by name.
    RobotPtr other = RobotIO::loadRobot(manual_test::demoArmFile(), RobotIO::eStructure);
    ReachabilityPtr wrong(new Reachability(other));
    try
    {
        wrong->load(file);
        FAIL() << "a map of ArmarIII loaded into " << other->getType();
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_NE(std::string(e.what()).find("robot type"), std::string::npos) << e.what();
    }
    std::filesystem::remove_all(std::filesystem::path(file).parent_path());
}

TEST(ManualWorkspace, ManipulabilityWithJointLimitPenaltyAndSmoothing)
{
    SIMOX_REQUIRE_SHARED(kArmar);
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"), RobotIO::eStructure);
    RobotNodeSetPtr rns = robot->getRobotNodeSet("TorsoRightArm");
    RobotNodePtr baseNode = robot->getRobotNode("Platform");
    RobotNodePtr tcpNode = rns->getTCP();
    SceneObjectSetPtr staticModel, dynamicModel;
    float discreTr = 100.0f, discreRo = 0.8f;
    int steps = 20000;

    ManipulabilityPtr manipulability(new Manipulability(robot));
    PoseQualityManipulabilityPtr measure(new PoseQualityManipulability(rns)); // basic manipulability measure
    measure->penalizeJointLimits(true, 50000); // penalize poses near joint limits
    manipulability->setManipulabilityMeasure(measure);
    float minB[6];
    float maxB[6];
    float maxManip;
    // automatically determine parameters
    manipulability->checkForParameters(rns, 2000, minB, maxB, maxManip, baseNode, tcpNode);
    manipulability->initialize(rns, discreTr, discreRo, minB, maxB, staticModel, dynamicModel, baseNode, tcpNode);
    manipulability->setMaxManipulability(maxManip);
    manipulability->print();
    EXPECT_GT(maxManip, 0.0f);
    EXPECT_LE(maxManip, 1.0f); // sigma_min / sigma_max, penalised

    manipulability->addRandomTCPPoses(steps);
    const int filledBefore = manipulability->getNumFilledVoxels();
    manipulability->smooth(2);
    manipulability->print();
    EXPECT_GT(filledBefore, 100);
    EXPECT_GE(manipulability->getNumFilledVoxels(), filledBefore);
    EXPECT_GT(manipulability->getMaxEntry(), 1);

    // The entry of the current configuration is the measure scaled by maxManip.
    rns->setJointValues(knownConfiguration());
    const float q = measure->getPoseQuality();
    EXPECT_EQ(manipulability->getCurrentEntry(),
              std::max(1, static_cast<int>(std::lround(255.0 * std::min(1.0f, q / maxManip)))));
    // addCurrentTCPPose (the base's, through Manipulability::addPose) counts the pose and keeps the cell's maximum.
    const int loopsBefore = manipulability->getBuildUpLoops();
    const Eigen::Matrix4f tcpPose = manipulability->getTCP()->getGlobalPose();
    const int entryBefore = manipulability->getEntry(tcpPose);
    manipulability->addCurrentTCPPose();
    EXPECT_EQ(manipulability->getBuildUpLoops(), loopsBefore + 1);
    EXPECT_EQ(manipulability->getEntry(tcpPose), std::max(entryBefore, manipulability->getCurrentEntry()));
    // The extended measure never exceeds the plain one without penalty.
    PoseQualityManipulabilityPtr plain(new PoseQualityManipulability(rns));
    PoseQualityExtendedManipulabilityPtr extended(new PoseQualityExtendedManipulability(rns));
    EXPECT_LE(extended->getPoseQuality(), plain->getPoseQuality() + 1e-6f);
    EXPECT_EQ(extended->getName(), "PoseQualityExtendedManipulability_JLWeightsQuadrants");
    EXPECT_EQ(plain->getSingularValues().size(), 6);

    // Save and load keep the measure's name and the maximum.
    const std::string file = tempFile("manip.bin");
    manipulability->save(file);
    ManipulabilityPtr loaded(new Manipulability(robot));
    loaded->load(file);
    EXPECT_TRUE(loaded->map().sameEntries(manipulability->map()));
    EXPECT_FLOAT_EQ(loaded->getMaxManipulability(), maxManip);
    EXPECT_EQ(loaded->map().info().measureName, "PoseQualityManipulability");
    EXPECT_TRUE(loaded->map().info().considerJointLimits);
    // A manipulability file is not a reachability map.
    ReachabilityPtr reach(new Reachability(robot));
    EXPECT_THROW(reach->load(file), VirtualRobotException);
    std::filesystem::remove_all(std::filesystem::path(file).parent_path());
}

TEST(ManualWorkspace, BasePlacementFromAGraspWithWorkspaceGrid)
{
    SIMOX_REQUIRE_SHARED(kArmar);
    RobotPtr robot = RobotIO::loadRobot(manual_test::sharedSimox("robots/ArmarIII/ArmarIII.xml"), RobotIO::eStructure);
    RobotNodeSetPtr rns = robot->getRobotNodeSet("TorsoRightArm");
    RobotNodePtr tcpNode = rns->getTCP();
    // A map in the root's frame, so that the base placement proposes root positions. x/y span
    // 2999.9 mm: 30 cells of 99.997 mm, so the grid's 100 mm cut cells meet every map cell.
    const float minB[6] = {-1500, -1500, 0, 0, 0, 0};
    const float maxB[6] = {1499.9f, 1499.9f, 2500, float(2 * M_PI), float(2 * M_PI), float(M_PI / 2)};
    ReachabilityPtr reachSpace(new Reachability(robot));
    reachSpace->initialize(rns, 100.0f, 0.8f, minB, maxB, SceneObjectSetPtr(), SceneObjectSetPtr(),
                           robot->getRootNode(), tcpNode);
    reachSpace->addRandomTCPPoses(50000u, 2u);

    ManipulationObjectPtr graspObject = bottle(robot->getType()); // ObjectIO::loadManipulationObject(...) in the manual
    GraspSetPtr grasps = graspObject->getGraspSet("Grasp Planner - Hand R");
    ASSERT_TRUE(grasps);
    rns->setJointValues(knownConfiguration());
    GraspPtr g = grasps->getGrasp(0u);
    graspObject->setGlobalPose(g->getObjectTargetPoseGlobal(tcpNode->getGlobalPose()));
    reachSpace->addCurrentTCPPose();
    // Move the robot away: the grid should still propose the robot's former place.
    Eigen::Matrix4f away = Eigen::Matrix4f::Identity();
    away(0, 3) = 3000;
    robot->setGlobalPose(away);

    // get bounding box extends of manipulator's reachability
    Eigen::Vector3f minBB, maxBB;
    reachSpace->getWorkspaceExtends(minBB, maxBB);
    // build reachability grid in x/y plane with identical discretization
    WorkspaceGridPtr reachGrid(new WorkspaceGrid(minBB(0), maxBB(0), minBB(1), maxBB(1),
                                                 reachSpace->getDiscretizeParameterTranslation()));
    // position the reachability grid
    Eigen::Matrix4f gp = graspObject->getGlobalPose();
    reachGrid->setGridPosition(gp(0, 3), gp(1, 3));
    // fill the grid according to one specific grasp
    EXPECT_TRUE(reachGrid->fillGridData(reachSpace, graspObject, g, robot->getRootNode()));
    EXPECT_FLOAT_EQ(robot->getGlobalPose()(0, 3), 3000.0f); // restored after the fill
    // The place the robot stood at when it reached the grasp is a candidate.
    EXPECT_GT(reachGrid->getEntry(0.0f, 0.0f), 0);
    // or: fill the grid with all grasps
    for (int i = 0; i < (int)grasps->getSize(); i++)
    {
        g = grasps->getGrasp(i);
        reachGrid->fillGridData(reachSpace, graspObject, g, robot->getRootNode());
    }
    // sample a base pose with minimum quality of 1; the result is stored in x, y together with
    // the corresponding grasp g
    float x, y;
    bool ok = reachGrid->getRandomPos(1, x, y, g, 100000);
    ASSERT_TRUE(ok);
    ASSERT_TRUE(g);
    // Standing at (x, y), the grasp's TCP pose is within reach of the map's cells near it.
    Eigen::Matrix4f base = Eigen::Matrix4f::Identity();
    base(0, 3) = x;
    base(1, 3) = y;
    robot->setGlobalPose(base);
    const Eigen::Matrix4f tcpWanted = g->getTcpPoseGlobal(graspObject->getGlobalPose());
    int near = 0;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
        {
            Eigen::Matrix4f b = base;
            b(0, 3) += dx * 100.0f;
            b(1, 3) += dy * 100.0f;
            robot->setGlobalPose(b);
            near += reachSpace->isReachable(tcpWanted);
        }
    EXPECT_GT(near, 0);
    // Merging grids keeps every candidate.
    WorkspaceGridPtr second(new WorkspaceGrid(minBB(0), maxBB(0), minBB(1), maxBB(1), 100.0f));
    second->setGridPosition(gp(0, 3), gp(1, 3));
    WorkspaceGridPtr merged = WorkspaceGrid::MergeWorkspaceGrids({reachGrid, second});
    EXPECT_EQ(merged->getMaxEntry(), reachGrid->getMaxEntry());
    EXPECT_GT(merged->getEntry(0.0f, 0.0f), 0);
}

TEST(ManualWorkspace, SimoxWorkspaceGridCase)
{
    // Simox's VirtualRobotWorkSpaceGridTest: a 1-DoF arm, 20 mm / 0.5 rad, one pose at
    // (40, -80, 120); the grid centred at the grasp position.
    const std::string robotString = R"(<Robot Type="MyDemoRobotType" StandardName="ExampleRobo" RootNode="root">
  <RobotNode name="root"><Child name="joint1"/></RobotNode>
  <RobotNode name="joint1">
    <Joint type="revolute"><Limits unit="degree" lo="0" hi="90"/><axis x="0" y="0" z="1"/></Joint>
    <Child name="tcp"/>
  </RobotNode>
  <RobotNode name="tcp"><Transform><Translation x="100" y="0" z="0"/></Transform></RobotNode>
</Robot>)";
    RobotPtr rob = RobotIO::createRobotFromString(robotString);
    ASSERT_TRUE(rob);
    RobotNodeSetPtr rns = RobotNodeSet::createRobotNodeSet(rob, "rns", {"joint1"}, "", "tcp", true);
    ASSERT_TRUE(rns);
    RobotNodePtr tcp = rob->getRobotNode("tcp");
    RobotNodePtr rootNode = rob->getRobotNode("root");
    const float discrTr = 20.0f, discrRot = 0.5f;
    const float discrTr3 = discrTr * std::sqrt(3.0f), discrRot3 = discrRot * std::sqrt(3.0f);
    float minBounds[6] = {-200.0f, -200.0f, -200.0f, 0, 0, 0};
    float maxBounds[6] = {200.0f, 200.0f, 200.0f, float(2 * M_PI), float(2 * M_PI), float(2 * M_PI)};
    ReachabilityPtr reach(new Reachability(rob));
    reach->setOrientationType(WorkspaceRepresentation::Hopf);
    reach->initialize(rns, discrTr, discrRot, minBounds, maxBounds, SceneObjectSetPtr(), SceneObjectSetPtr(), rootNode,
                      tcp);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m(0, 3) = 40.0f;
    m(1, 3) = -80.0f;
    m(2, 3) = 120.0f;
    reach->addPose(m);
    unsigned int v[6];
    ASSERT_TRUE(reach->getVoxelFromPose(m, v));
    Eigen::Matrix4f m2 = reach->getPoseFromVoxel(v);
    float diffPos = (m.block<3, 1>(0, 3) - m2.block<3, 1>(0, 3)).norm();
    float diffRot = float(simox::math::rotationAngleBetween(m.block<3, 3>(0, 0).cast<double>(),
                                                            m2.block<3, 3>(0, 0).cast<double>()));
    EXPECT_LE(diffPos, discrTr3);
    EXPECT_LE(diffRot, discrRot3);
    EXPECT_TRUE(reach->isCovered(m));

    m2 = Eigen::Matrix4f::Identity();
    m2(2, 3) = m(2, 3);
    auto cutXY = reach->createCut(m2, discrTr, false);
    ASSERT_TRUE(cutXY);
    auto transformations = reach->createCutTransformations(cutXY, rootNode);
    ASSERT_EQ(transformations.size(), 1u);
    EXPECT_EQ(transformations[0]->value, 1);
    EXPECT_LE((transformations[0]->transformation.block<3, 1>(0, 3) - m.block<3, 1>(0, 3)).norm(), discrTr3);

    Eigen::Vector3f minBB, maxBB;
    reach->getWorkspaceExtends(minBB, maxBB);
    WorkspaceGridPtr reachGrid(
        new WorkspaceGrid(minBB(0), maxBB(0), minBB(1), maxBB(1), reach->getDiscretizeParameterTranslation()));
    reachGrid->setGridPosition(m(0, 3), m(1, 3));
    GraspPtr g;
    EXPECT_TRUE(reachGrid->fillGridData(reach, m, g, rootNode));
    // grid is moved to pos (40/-80) and position (0/0) is added
    EXPECT_GT(reachGrid->getEntry(0.0f, 0.0f), 0);
    // cell should be 8/14
    EXPECT_GT(reachGrid->getCellEntry(8, 14), 0);

    // The grasp rotated 90 degrees about z: the map holds the single identity orientation, so
    // with the base kept upright nothing reaches it (Simox left these checks commented out;
    // see docs/workspace.md).
    m2 = Eigen::Matrix4f::Identity();
    m2.block<3, 3>(0, 0) = Eigen::AngleAxisf(float(M_PI / 2.0), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    m2.block<3, 1>(0, 3) = m.block<3, 1>(0, 3);
    reachGrid.reset(new WorkspaceGrid(minBB(0), maxBB(0), minBB(1), maxBB(1), reach->getDiscretizeParameterTranslation()));
    reachGrid->setGridPosition(m2(0, 3), m2(1, 3));
    EXPECT_FALSE(reachGrid->fillGridData(reach, m2, g, rootNode));
    EXPECT_EQ(reachGrid->getMaxEntry(), 0);
    // Adding the rotated pose makes it a candidate at the same place.
    reach->addPose(m2);
    EXPECT_TRUE(reachGrid->fillGridData(reach, m2, g, rootNode));
    EXPECT_GT(reachGrid->getEntry(0.0f, 0.0f), 0);
    EXPECT_GT(reachGrid->getCellEntry(8, 14), 0);

    // Bad input: a node set that is not a chain, the base inside the set, zero steps, inverted bounds.
    ReachabilityPtr bad(new Reachability(rob));
    EXPECT_THROW(bad->initialize(rns, 0.0f, discrRot, minBounds, maxBounds, nullptr, nullptr, rootNode, tcp),
                 VirtualRobotException);
    EXPECT_THROW(bad->initialize(rns, discrTr, -1.0f, minBounds, maxBounds, nullptr, nullptr, rootNode, tcp),
                 VirtualRobotException);
    EXPECT_THROW(bad->initialize(rns, discrTr, discrRot, maxBounds, minBounds, nullptr, nullptr, rootNode, tcp),
                 VirtualRobotException);
    EXPECT_THROW(
        bad->initialize(rns, discrTr, discrRot, minBounds, maxBounds, nullptr, nullptr, rob->getRobotNode("joint1"), tcp),
        VirtualRobotException);
    RobotNodeSetPtr notChain = RobotNodeSet::createRobotNodeSet(rob, "backwards", {"tcp", "joint1"}, "", "tcp", true);
    EXPECT_THROW(bad->initialize(notChain, discrTr, discrRot, minBounds, maxBounds, nullptr, nullptr, rootNode, tcp),
                 VirtualRobotException);
}
