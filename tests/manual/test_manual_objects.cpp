// The manual's API, section "VirtualRobot: models and I/O" (manual 3.2.1.4, 3.2.3, 3.3):
// RuntimeEnvironment, obstacles, manipulation objects, grasps and grasp sets, object files,
// scenes and SceneObject::VisualizationType. Expected values are computed by hand
// (tests/data/demo_expected.json) or read from the data files' text.

#include "manual_test_support.hpp"

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <algorithm>
#include <iostream>

namespace
{
using namespace manual_test;
using VirtualRobot::VirtualRobotException;

const char* kDemoScene = "data/scenes/demo_scene.xml";

Eigen::Matrix3f rotZ(float degrees)
{
    return Eigen::AngleAxisf(deg(degrees), Eigen::Vector3f::UnitZ()).toRotationMatrix();
}

std::vector<std::string> namesOf(const std::vector<VirtualRobot::SceneObjectPtr>& objects)
{
    std::vector<std::string> names;
    for (const auto& o : objects)
    {
        names.push_back(o->getName());
    }
    return names;
}

// ---------------------------------------------------------------- RuntimeEnvironment (3.2.1.4)
TEST(ManualRuntimeEnvironment, DataPathsCommandLineAndKeys)
{
    VirtualRobot::RuntimeEnvironment::cleanup();
    const std::string testData = simox::test::testDataDir().string();
    EXPECT_TRUE(VirtualRobot::RuntimeEnvironment::addDataPath(testData));
    std::vector<std::string> allDataPaths = VirtualRobot::RuntimeEnvironment::getDataPaths();
    EXPECT_NE(std::find(allDataPaths.begin(), allDataPaths.end(), testData), allDataPaths.end());
    // A folder that does not exist is not added.
    EXPECT_FALSE(VirtualRobot::RuntimeEnvironment::addDataPath("/no/such/folder/simox", true));

    // ./yourBinary --data-path <project data> --robot robots/demo_arm/demo_arm.xml --other x
    const std::string dataDir = simox::test::projectDataDir().string();
    std::vector<std::string> args = {
        "yourBinary", "--data-path", dataDir, "--robot", "robots/demo_arm/demo_arm.xml", "--other",
        "x"};
    std::vector<char*> argv;
    for (std::string& a : args)
    {
        argv.push_back(a.data());
    }
    VirtualRobot::RuntimeEnvironment::considerKey("robot");
    VirtualRobot::RuntimeEnvironment::processCommandLine(static_cast<int>(argv.size()),
                                                         argv.data());

    allDataPaths = VirtualRobot::RuntimeEnvironment::getDataPaths();
    EXPECT_NE(std::find(allDataPaths.begin(), allDataPaths.end(), dataDir), allDataPaths.end());
    ASSERT_TRUE(VirtualRobot::RuntimeEnvironment::hasValue("robot"));
    EXPECT_FALSE(VirtualRobot::RuntimeEnvironment::hasValue("other")); // not considered
    std::string robFile = VirtualRobot::RuntimeEnvironment::getValue("robot");
    EXPECT_EQ(robFile, "robots/demo_arm/demo_arm.xml");
    // check if the path is absolute or can be made so from the data paths
    ASSERT_TRUE(VirtualRobot::RuntimeEnvironment::getDataFileAbsolute(robFile));
    EXPECT_TRUE(fs::equivalent(robFile, demoArmFile())) << robFile;
    std::string missing = "robots/no_such_robot.xml";
    EXPECT_FALSE(VirtualRobot::RuntimeEnvironment::getDataFileAbsolute(missing));
    EXPECT_EQ(missing, "robots/no_such_robot.xml");
    // The file found through the data path loads.
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(robFile);
    EXPECT_EQ(robot->getName(), "DemoArm");

    // --key=value form.
    std::vector<std::string> args2 = {"yourBinary", "--robot=other.xml"};
    std::vector<char*> argv2 = {args2[0].data(), args2[1].data()};
    VirtualRobot::RuntimeEnvironment::processCommandLine(2, argv2.data());
    EXPECT_EQ(VirtualRobot::RuntimeEnvironment::getValue("robot"), "other.xml");

    ::testing::internal::CaptureStdout();
    VirtualRobot::RuntimeEnvironment::print();
    const std::string printed = ::testing::internal::GetCapturedStdout();
    EXPECT_NE(printed.find(dataDir), std::string::npos) << printed;
    EXPECT_NE(printed.find("robot"), std::string::npos) << printed;
    EXPECT_NE(printed.find("other.xml"), std::string::npos) << printed;
    VirtualRobot::RuntimeEnvironment::cleanup();
}

// ---------------------------------------------------------------- Obstacle (3.2.3)
TEST(ManualObstacle, CreateBoxPoseCollisionModelAndVisualization)
{
    VirtualRobot::ObstaclePtr box = VirtualRobot::Obstacle::createBox(30.0f, 30.0f, 30.0f); // in mm
    ASSERT_TRUE(box);
    ASSERT_TRUE(box->getCollisionModel());
    ASSERT_TRUE(box->getVisualization());
    const Extents e = extentsOf(*box->getCollisionModel()->getTriMeshModel());
    EXPECT_TRUE(vectorNear(e.min, Eigen::Vector3f(-15, -15, -15), 1e-4f));
    EXPECT_TRUE(vectorNear(e.max, Eigen::Vector3f(15, 15, 15), 1e-4f));
    EXPECT_EQ(box->getCollisionModel()->getTriMeshModel()->numberOfTriangles(), 12u);
    EXPECT_EQ(box->getVisualization()->getNumFaces(), 12);

    // width along x, height along y, depth along z
    VirtualRobot::ObstaclePtr slab = VirtualRobot::Obstacle::createBox(100.0f, 40.0f, 10.0f);
    const Extents s = extentsOf(*slab->getCollisionModel()->getTriMeshModel());
    EXPECT_TRUE(vectorNear(s.max, Eigen::Vector3f(50, 20, 5), 1e-4f));

    Eigen::Matrix4f matrix4x4 = pose(rotZ(30), Eigen::Vector3f(100, -20, 800));
    box->setGlobalPose(matrix4x4);
    EXPECT_TRUE(poseNear(box->getGlobalPose(), matrix4x4));
    EXPECT_TRUE(poseNear(box->getCollisionModel()->getGlobalPose(), matrix4x4));
    EXPECT_TRUE(poseNear(box->getVisualization()->getGlobalPose(), matrix4x4));
}

// ---------------------------------------------------------------- ObjectIO (3.2.3)
TEST(ManualObjectIO, LoadManipulationObjectObstacleAndSave)
{
    VirtualRobot::ManipulationObjectPtr object =
        VirtualRobot::ObjectIO::loadManipulationObject(projectData("objects/cup.xml"));
    ASSERT_TRUE(object);
    EXPECT_EQ(object->getName(), "Cup");
    EXPECT_NEAR(object->getMass(), 0.25f, 1e-6f);
    // Cylinder r 33, h 120 along the object z, centred.
    const Extents c = extentsOf(*object->getCollisionModel()->getTriMeshModel());
    EXPECT_NEAR(c.min.z(), -60.0f, 1e-3f);
    EXPECT_NEAR(c.max.z(), 60.0f, 1e-3f);
    EXPECT_NEAR(c.max.x(), 33.0f, 0.5f);

    VirtualRobot::ObstaclePtr table =
        VirtualRobot::ObjectIO::loadObstacle(projectData("objects/table.xml"));
    ASSERT_TRUE(table);
    EXPECT_EQ(table->getName(), "Table");
    EXPECT_NEAR(table->getMass(), 25.0f, 1e-6f);
    // Top 1200 x 800 x 40 at z 730, legs 50 x 50 x 710 at z 355: x +-600, y +-400, z 0..750.
    const Extents t = extentsOf(*table->getCollisionModel()->getTriMeshModel());
    EXPECT_TRUE(vectorNear(t.min, Eigen::Vector3f(-600, -400, 0), 1e-3f));
    EXPECT_TRUE(vectorNear(t.max, Eigen::Vector3f(600, 400, 750), 1e-3f));
    // An Obstacle file is not a ManipulationObject file, and a missing file throws.
    EXPECT_THROW(VirtualRobot::ObjectIO::loadManipulationObject(projectData("objects/table.xml")),
                 VirtualRobotException);
    EXPECT_THROW(VirtualRobot::ObjectIO::loadObstacle(projectData("objects/no_such_object.xml")),
                 VirtualRobotException);

    // Save and load again: the grasps of the file survive.
    TempDir dir;
    const std::string saved = (dir.path / "cup_saved.xml").string();
    ASSERT_TRUE(VirtualRobot::ObjectIO::saveManipulationObject(object, saved));
    VirtualRobot::ManipulationObjectPtr again =
        VirtualRobot::ObjectIO::loadManipulationObject(saved);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->getName(), "Cup");
    EXPECT_NEAR(again->getMass(), 0.25f, 1e-6f);
    VirtualRobot::GraspSetPtr gs = again->getGraspSet("DemoArm", "Hand");
    ASSERT_TRUE(gs);
    EXPECT_EQ(gs->getName(), "DemoHandGrasps");
    EXPECT_EQ(gs->getSize(), 3u);
    // SideGrasp: Translation (0, 0, 10) then pitch -90 degree.
    const json& side = demoExpected().at("grasps_in_scene").at(2);
    ASSERT_EQ(side.at("grasp"), "SideGrasp");
    EXPECT_TRUE(poseNear(
        gs->getGrasp("SideGrasp")->getTransformation(),
        pose(mat3(side.at("object_in_tcp").at("R")), vec3(side.at("object_in_tcp").at("p"))), 1e-3f,
        1e-5f));
    EXPECT_NEAR(gs->getGrasp("TopGrasp")->getQuality(), 0.5f, 1e-6f);
    const Extents c2 = extentsOf(*again->getCollisionModel()->getTriMeshModel());
    EXPECT_NEAR(c2.max.z(), 60.0f, 1e-3f);
}

TEST(ManualObjectIO, SharedObjectWithArmarIIIGrasps)
{
    SIMOX_REQUIRE_SHARED("data/simox/objects/ArmarIII/WaterBottle_RightHand_200.xml");
    VirtualRobot::RuntimeEnvironment::addDataPath(sharedSimox(""));
    VirtualRobot::ManipulationObjectPtr object = VirtualRobot::ObjectIO::loadManipulationObject(
        "objects/ArmarIII/WaterBottle_RightHand_200.xml");
    ASSERT_TRUE(object);
    EXPECT_EQ(object->getName(), "WaterBottle");
    // <GraspSet name='Grasp Planner - Hand R' RobotType='Armar3' EndEffector='Hand R'>, 200 grasps.
    VirtualRobot::GraspSetPtr grasps = object->getGraspSet("Armar3", "Hand R");
    ASSERT_TRUE(grasps);
    EXPECT_EQ(grasps->getName(), "Grasp Planner - Hand R");
    EXPECT_EQ(grasps->getSize(), 200u);
    VirtualRobot::GraspPtr g = grasps->getGrasp(0);
    VirtualRobot::GraspPtr g2 = grasps->getGrasp("Grasp 1");
    ASSERT_TRUE(g);
    EXPECT_EQ(g, g2);
    EXPECT_NEAR(g->getQuality(), 0.538147f, 1e-6f);
    Eigen::Matrix4f m;
    m << 0.0741848f, -0.992815f, -0.0938908f, -65.5749f, //
        -0.982426f, -0.0565875f, -0.177868f, 14.812f,    //
        0.171277f, 0.105436f, -0.979565f, -55.2742f,     //
        0, 0, 0, 1;
    EXPECT_TRUE(poseNear(g->getTransformation(), m, 1e-3f, 1e-5f));
    EXPECT_FALSE(object->getGraspSet("Armar3", "Hand L"));
}

// ---------------------------------------------------------------- ManipulationObject, GraspSet
TEST(ManualManipulationObject, ConstructorGraspSetsAndGeometryClones)
{
    VirtualRobot::ObstaclePtr box = VirtualRobot::Obstacle::createBox(60.0f, 190.0f, 290.0f);
    box->setGlobalPose(translation(10, 20, 30));
    VirtualRobot::ManipulationObjectPtr object = std::make_shared<VirtualRobot::ManipulationObject>(
        "MyBox", box->getVisualization()->clone(), box->getCollisionModel()->clone());
    EXPECT_EQ(object->getName(), "MyBox");
    ASSERT_TRUE(object->getCollisionModel());
    ASSERT_TRUE(object->getVisualization());
    EXPECT_NE(object->getCollisionModel(), box->getCollisionModel());
    EXPECT_NE(object->getVisualization(), box->getVisualization());
    const Extents e = extentsOf(*object->getCollisionModel()->getTriMeshModel());
    EXPECT_TRUE(vectorNear(e.max, Eigen::Vector3f(30, 95, 145), 1e-4f));
    // The clones follow the new object, the box keeps its own.
    object->setGlobalPose(translation(500, 0, 0));
    EXPECT_TRUE(
        positionNear(object->getCollisionModel()->getGlobalPose(), Eigen::Vector3f(500, 0, 0)));
    EXPECT_TRUE(
        positionNear(object->getVisualization()->getGlobalPose(), Eigen::Vector3f(500, 0, 0)));
    EXPECT_TRUE(
        positionNear(box->getCollisionModel()->getGlobalPose(), Eigen::Vector3f(10, 20, 30)));

    // A GraspSet made in code with the cereal box's TopGrasp (object_in_tcp of demo_expected.json).
    const json& top = demoExpected().at("grasps_in_scene").at(0);
    const Eigen::Matrix4f T =
        pose(mat3(top.at("object_in_tcp").at("R")), vec3(top.at("object_in_tcp").at("p")));
    VirtualRobot::GraspSetPtr gs =
        std::make_shared<VirtualRobot::GraspSet>("MyGrasps", "DemoArm", "Hand");
    EXPECT_EQ(gs->getSize(), 0u);
    auto g = std::make_shared<VirtualRobot::Grasp>("Top", "DemoArm", "Hand", T, "hand-made", 0.8f);
    gs->addGrasp(g);
    gs->addGrasp(std::make_shared<VirtualRobot::Grasp>("Identity", "DemoArm", "Hand",
                                                       Eigen::Matrix4f::Identity()));
    EXPECT_EQ(gs->getSize(), 2u);
    EXPECT_EQ(gs->getGrasp(0), g);
    EXPECT_EQ(gs->getGrasp("Identity")->getName(), "Identity");
    EXPECT_FALSE(gs->getGrasp("NoSuchGrasp"));
    EXPECT_THROW(gs->getGrasp(2), VirtualRobotException);
    // Grasps of another robot type or end effector, and duplicate names, are refused.
    EXPECT_THROW(gs->addGrasp(std::make_shared<VirtualRobot::Grasp>("X", "Armar3", "Hand", T)),
                 VirtualRobotException);
    EXPECT_THROW(gs->addGrasp(std::make_shared<VirtualRobot::Grasp>("Top", "DemoArm", "Hand", T)),
                 VirtualRobotException);

    object->addGraspSet(gs);
    EXPECT_EQ(object->getGraspSet("DemoArm", "Hand"), gs);
    EXPECT_FALSE(object->getGraspSet("DemoArm", "OtherHand"));
    EXPECT_EQ(object->getGrasp("Top"), g);
    EXPECT_FALSE(object->getGrasp("NoSuchGrasp"));

    // getGraspSet(eef): the demo arm's end effector "Hand" of robot type "DemoArm".
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(demoArmFile());
    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector("Hand");
    EXPECT_EQ(object->getGraspSet(eef), gs);

    // The grasps of a file: cup.xml's set in file order.
    VirtualRobot::ManipulationObjectPtr cup =
        VirtualRobot::ObjectIO::loadManipulationObject(projectData("objects/cup.xml"));
    VirtualRobot::GraspSetPtr cupGrasps = cup->getGraspSet(eef);
    ASSERT_TRUE(cupGrasps);
    EXPECT_EQ(cupGrasps->getSize(), 3u);
    EXPECT_EQ(cupGrasps->getGrasp(0)->getName(), "SideGrasp");
    EXPECT_EQ(cupGrasps->getGrasp(1)->getName(), "SideGrasp45");
    EXPECT_EQ(cupGrasps->getGrasp(2)->getName(), "TopGrasp");
    EXPECT_EQ(cup->getGrasp("SideGrasp45"), cupGrasps->getGrasp(1));
}

// ---------------------------------------------------------------- Grasp
TEST(ManualGrasp, TcpPoseGlobalAndTargetPoseGlobal)
{
    VirtualRobot::ScenePtr scene =
        VirtualRobot::SceneIO::loadScene(projectData("scenes/demo_scene.xml"));
    ASSERT_TRUE(scene);
    // Every grasp of demo_expected.json: mTCP = g->getTcpPoseGlobal(mObject).
    for (const json& e : demoExpected().at("grasps_in_scene"))
    {
        VirtualRobot::ManipulationObjectPtr object = scene->getManipulationObject(e.at("object"));
        ASSERT_TRUE(object) << e.at("object");
        VirtualRobot::GraspSetPtr grasps = object->getGraspSet("DemoArm", "Hand");
        ASSERT_TRUE(grasps);
        EXPECT_EQ(grasps->getName(), e.at("grasp_set").get<std::string>());
        VirtualRobot::GraspPtr g = grasps->getGrasp(e.at("grasp").get<std::string>());
        ASSERT_TRUE(g) << e.at("grasp");
        Eigen::Matrix4f mObject = object->getGlobalPose();
        Eigen::Matrix4f mTCP = g->getTcpPoseGlobal(mObject);
        EXPECT_TRUE(
            poseNear(mTCP, pose(mat3(e.at("tcp_global").at("R")), vec3(e.at("tcp_global").at("p"))),
                     1e-2f, 1e-5f))
            << e.at("object") << " " << e.at("grasp");
    }

    // getTargetPoseGlobal(robot) at the scene's "ready" configuration: TCP at (96.4102, -146.4102,
    // 854) with R_tcp (demo_expected.json); the cup's TopGrasp is T(0, 0, 35) * Ry(180), so the
    // object goes to p_tcp + R_tcp * (0, 0, 35) = (96.4102, -146.4102, 819) with
    // R = R_tcp * diag(-1, 1, -1).
    VirtualRobot::RobotPtr robot = scene->getRobot("DemoArm");
    ASSERT_TRUE(robot);
    robot->setConfig(scene->getRobotConfig("DemoArm", "ready"));
    VirtualRobot::GraspPtr g = scene->getManipulationObject("Cup")->getGrasp("TopGrasp");
    ASSERT_TRUE(g);
    Eigen::Matrix4f mObject = g->getTargetPoseGlobal(robot);
    Eigen::Matrix3f r;
    r << 0.965926f, 0.258819f, 0, -0.258819f, 0.965926f, 0, 0, 0, 1;
    EXPECT_TRUE(
        poseNear(mObject, pose(r, Eigen::Vector3f(96.4102f, -146.4102f, 819.0f)), 1e-2f, 1e-5f));
    // A robot of another type is refused.
    VirtualRobot::RobotPtr hand =
        VirtualRobot::RobotIO::loadRobot(projectData("robots/demo_arm/demo_hand.xml"));
    EXPECT_THROW(g->getTargetPoseGlobal(hand), VirtualRobotException);
}

// ---------------------------------------------------------------- SceneIO, Scene
TEST(ManualScene, LoadAndAccessTheDemoScene)
{
    VirtualRobot::ScenePtr scene =
        VirtualRobot::SceneIO::loadScene(projectData("scenes/demo_scene.xml"));
    ASSERT_TRUE(scene);
    const json& s = demoExpected().at("structure").at(kDemoScene);
    EXPECT_EQ(scene->getName(), s.at("name").get<std::string>());

    // access robots
    std::vector<VirtualRobot::RobotPtr> robots = scene->getRobots();
    ASSERT_EQ(robots.size(), 1u);
    VirtualRobot::RobotPtr robot = scene->getRobot("DemoArm");
    ASSERT_TRUE(robot);
    EXPECT_EQ(robot, robots[0]);
    EXPECT_FALSE(scene->getRobot("NoSuchRobot"));
    // initConfig "home", base at (-450, 0, 750).
    const json& home = expectedPose(kDemoScene, "home");
    for (const auto& [node, p] : home.at("nodes").items())
    {
        EXPECT_TRUE(positionNear(robot->getRobotNode(node)->getGlobalPose(), vec3(p))) << node;
    }

    // get all configurations for a specific robot
    std::vector<VirtualRobot::RobotConfigPtr> configs = scene->getRobotConfigs(robot);
    std::vector<std::string> configNames;
    for (const auto& c : configs)
    {
        configNames.push_back(c->getName());
    }
    EXPECT_EQ(configNames, s.at("configurations").get<std::vector<std::string>>());
    const json& ready = expectedPose(kDemoScene, "ready");
    robot->setConfig(configs.at(1));
    for (const auto& [node, p] : ready.at("nodes").items())
    {
        EXPECT_TRUE(positionNear(robot->getRobotNode(node)->getGlobalPose(), vec3(p))) << node;
    }
    EXPECT_TRUE(
        rotationNear(robot->getRobotNode("TCP")->getGlobalPose(), mat3(ready.at("R").at("TCP"))));

    // get all Obstacles/ManipulationObjects
    std::vector<VirtualRobot::ManipulationObjectPtr> manipObjects = scene->getManipulationObjects();
    std::vector<VirtualRobot::ObstaclePtr> obstacles = scene->getObstacles();
    std::vector<std::string> names;
    for (const auto& o : manipObjects)
    {
        names.push_back(o->getName());
    }
    EXPECT_EQ(names, s.at("manipulation_objects").get<std::vector<std::string>>());
    ASSERT_EQ(obstacles.size(), 1u);
    EXPECT_EQ(obstacles[0]->getName(), "Table");
    VirtualRobot::ManipulationObjectPtr cereal = scene->getManipulationObject("CerealBox");
    ASSERT_TRUE(cereal);
    EXPECT_TRUE(poseNear(cereal->getGlobalPose(), pose(rotZ(20), Eigen::Vector3f(150, 250, 895))));
    EXPECT_TRUE(positionNear(scene->getManipulationObject("Cup")->getGlobalPose(),
                             Eigen::Vector3f(100, -150, 810)));
    EXPECT_FALSE(scene->getManipulationObject("Table"));

    // get sets of SceneObjects (== obstacles or manipulationobjects)
    std::vector<VirtualRobot::SceneObjectSetPtr> objectSets = scene->getSceneObjectSets();
    ASSERT_EQ(objectSets.size(), s.at("scene_object_sets").size());
    for (const auto& [setName, members] : s.at("scene_object_sets").items())
    {
        VirtualRobot::SceneObjectSetPtr set = scene->getSceneObjectSet(setName);
        ASSERT_TRUE(set) << setName;
        EXPECT_EQ(namesOf(set->getSceneObjects()), members.get<std::vector<std::string>>());
    }
    EXPECT_EQ(scene->getSceneObjectSet("Objects")->getSceneObject("Cup"),
              scene->getManipulationObject("Cup"));
    EXPECT_FALSE(scene->getSceneObjectSet("NoSuchSet"));
}

TEST(ManualScene, LoadASharedScene)
{
    SIMOX_REQUIRE_SHARED("data/simox/scenes/examples/GraspRrt/planning.xml");
    VirtualRobot::RuntimeEnvironment::addDataPath(sharedSimox(""));
    // environment/KIT_kitchen.wrl is not in the shared folder: a warning, the scene still loads.
    VirtualRobot::ScenePtr scene =
        VirtualRobot::SceneIO::loadScene("scenes/examples/GraspRrt/planning.xml");
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->getName(), "GraspRrtScene");
    ASSERT_EQ(scene->getRobots().size(), 1u);
    VirtualRobot::RobotPtr robot = scene->getRobot("Armar-III");
    ASSERT_TRUE(robot);
    EXPECT_EQ(robot->getType(), "Armar3");
    // <GlobalPose> Translation (-6115, 3580, 0); initConfig "init": Shoulder 1 L 0.85, Elbow L
    // 0.55, Elbow R 0.55 (the commented-out 0.26 / 0.2 lines of the file do not count).
    EXPECT_TRUE(poseNear(robot->getGlobalPose(), translation(-6115, 3580, 0)));
    EXPECT_NEAR(robot->getRobotNode("Shoulder 1 L")->getJointValue(), 0.85f, 1e-6f);
    EXPECT_NEAR(robot->getRobotNode("Elbow L")->getJointValue(), 0.55f, 1e-6f);
    std::vector<VirtualRobot::RobotConfigPtr> configs = scene->getRobotConfigs(robot);
    ASSERT_EQ(configs.size(), 1u);
    EXPECT_EQ(configs[0]->getName(), "init");
    EXPECT_NEAR(configs[0]->getConfig("Elbow R"), 0.55f, 1e-6f);

    EXPECT_TRUE(scene->getManipulationObjects().empty());
    std::vector<std::string> obstacleNames;
    for (const auto& o : scene->getObstacles())
    {
        obstacleNames.push_back(o->getName());
    }
    EXPECT_EQ(obstacleNames, (std::vector<std::string>{"Can", "Vitalis", "Environment"}));
    // Vitalis: Translation (-6025, 4150, 1025), roll 90, yaw 90: Rz(90) * Rx(90).
    Eigen::Matrix3f r;
    r << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    VirtualRobot::ObstaclePtr vitalis = scene->getObstacle("Vitalis");
    ASSERT_TRUE(vitalis);
    EXPECT_TRUE(poseNear(vitalis->getGlobalPose(), pose(r, Eigen::Vector3f(-6025, 4150, 1025))));
    ASSERT_EQ(scene->getSceneObjectSets().size(), 1u);
    EXPECT_EQ(namesOf(scene->getSceneObjectSet("ColModel Obstacles")->getSceneObjects()),
              (std::vector<std::string>{"Environment", "Vitalis"}));
}

// ---------------------------------------------------------------- SceneObject::VisualizationType
TEST(ManualSceneObject, VisualizationTypes)
{
    // 3_1_7_collision_models.xml: Finger_UJoint1 is drawn as a 14.8 x 14 x 14 box and collides as a
    // 14.8 x 12 x 12 box, both from x 0 to 14.8.
    VirtualRobot::RobotPtr robot =
        VirtualRobot::RobotIO::loadRobot(manualFixture("3_1_7_collision_models.xml"));
    VirtualRobot::RobotNodePtr rn = robot->getRobotNode("Finger_UJoint1");
    ASSERT_TRUE(rn);
    using VirtualRobot::SceneObject;
    VirtualRobot::VisualizationNodePtr full = rn->getVisualization(SceneObject::Full);
    VirtualRobot::VisualizationNodePtr col = rn->getVisualization(SceneObject::Collision);
    VirtualRobot::VisualizationNodePtr colData = rn->getVisualization(SceneObject::CollisionData);
    ASSERT_TRUE(full);
    ASSERT_TRUE(col);
    ASSERT_TRUE(colData);
    EXPECT_TRUE(
        vectorNear(extentsOf(*full->getTriMeshModel()).max, Eigen::Vector3f(14.8f, 7, 7), 1e-4f));
    EXPECT_TRUE(
        vectorNear(extentsOf(*col->getTriMeshModel()).max, Eigen::Vector3f(14.8f, 6, 6), 1e-4f));
    EXPECT_TRUE(vectorNear(extentsOf(*colData->getTriMeshModel()).max, Eigen::Vector3f(14.8f, 6, 6),
                           1e-4f));
    EXPECT_TRUE(
        vectorNear(extentsOf(*col->getTriMeshModel()).min, Eigen::Vector3f(0, -6, -6), 1e-4f));
    // Full is the default.
    EXPECT_EQ(rn->getVisualization(), full);
    // The robot's visualization of each type holds the matching node meshes.
    auto visuFull = robot->getVisualization<VirtualRobot::Visualization>(SceneObject::Full);
    auto visuCol = robot->getVisualization<VirtualRobot::Visualization>(SceneObject::Collision);
    ASSERT_GE(visuFull->getNumberOfNodes(), 1u);
    EXPECT_EQ(visuFull->getVisualizationNodes()[0], full);
    EXPECT_EQ(visuCol->getVisualizationNodes()[0], col);

    // An object from a file with <UseAsCollisionModel/>: the same box (cereal_box.xml, 60 x 190 x
    // 290).
    VirtualRobot::ManipulationObjectPtr cereal =
        VirtualRobot::ObjectIO::loadManipulationObject(projectData("objects/cereal_box.xml"));
    for (SceneObject::VisualizationType type :
         {SceneObject::Full, SceneObject::Collision, SceneObject::CollisionData})
    {
        ASSERT_TRUE(cereal->getVisualization(type)) << type;
        EXPECT_TRUE(vectorNear(extentsOf(*cereal->getVisualization(type)->getTriMeshModel()).max,
                               Eigen::Vector3f(30, 95, 145), 1e-4f))
            << type;
    }
}

} // namespace
