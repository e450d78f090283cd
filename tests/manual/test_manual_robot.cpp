// The manual's API, section "VirtualRobot: models and I/O" (manual 3.1, 3.2.1, 3.2.2): loading
// robots, RobotNodes, RobotConfig, RobotNodeSets, coordinate transformations, end effectors.
// Written the way the manual's snippets read; every expected value is computed by hand (mostly
// tests/data/demo_expected.json) or read from the data file's text, never from the library.

#include "manual_test_support.hpp"

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/Visualization.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <iostream>
#include <set>

namespace
{
using namespace manual_test;
using VirtualRobot::VirtualRobotException;

const char* kDemoArm = "data/robots/demo_arm/demo_arm.xml";
const char* kArmar = "data/simox/robots/ArmarIII/ArmarIII.xml";

/// Manual 3.2.2: load with try/catch.
VirtualRobot::RobotPtr loadRobot(const std::string& filename)
{
    VirtualRobot::RobotPtr robot;
    try
    {
        robot = VirtualRobot::RobotIO::loadRobot(filename);
    }
    catch (VirtualRobot::VirtualRobotException& e)
    {
        std::cout << "Error: " << e.what() << std::endl;
    }
    return robot;
}

std::vector<std::string> namesOf(const std::vector<VirtualRobot::RobotNodePtr>& nodes)
{
    std::vector<std::string> names;
    for (const auto& n : nodes)
    {
        names.push_back(n->getName());
    }
    return names;
}

// ---------------------------------------------------------------- RobotIO::loadRobot
TEST(ManualRobotIO, LoadRobotReturnsTheRobotOrThrowsWithFileAndLine)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    // Counts from the file text (demo_expected.json "structure").
    const json& s = demoExpected().at("structure").at(kDemoArm);
    EXPECT_EQ(robot->getNumberOfRobotNodes(), s.at("nodes").get<std::size_t>());

    // Bad input: <Child> names a node that does not exist, on line 4 of the file.
    TempDir dir;
    const std::string bad = dir.write("bad_robot.xml", "<?xml version='1.0'?>\n"
                                                       "<Robot Type='Bad' RootNode='root'>\n"
                                                       "  <RobotNode name='root'>\n"
                                                       "    <Child name='missing'/>\n"
                                                       "  </RobotNode>\n"
                                                       "</Robot>\n");
    try
    {
        VirtualRobot::RobotIO::loadRobot(bad);
        ADD_FAILURE() << "loading a robot with an unknown child did not throw";
    }
    catch (VirtualRobot::VirtualRobotException& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find(bad + ":4"), std::string::npos) << what;
        EXPECT_EQ(e.line(), 4) << what;
        EXPECT_NE(what.find("missing"), std::string::npos) << what;
    }
    // A file that does not exist.
    EXPECT_THROW(VirtualRobot::RobotIO::loadRobot((dir.path / "nope.xml").string()),
                 VirtualRobotException);
    // The manual's snippet leaves the pointer null on failure.
    EXPECT_FALSE(loadRobot(bad));
}

// ---------------------------------------------------------------- Robot
TEST(ManualRobot, AccessorsOnTheDemoArm)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    const json& s = demoExpected().at("structure").at(kDemoArm);

    EXPECT_EQ(robot->getType(), s.at("type").get<std::string>());
    EXPECT_EQ(robot->getName(), s.at("name").get<std::string>());
    ASSERT_TRUE(robot->getRootNode());
    EXPECT_EQ(robot->getRootNode()->getName(), s.at("root").get<std::string>());

    for (const std::string& name : s.at("node_names").get<std::vector<std::string>>())
    {
        VirtualRobot::RobotNodePtr rn = robot->getRobotNode(name);
        ASSERT_TRUE(rn) << name;
        EXPECT_EQ(rn->getName(), name);
    }
    EXPECT_FALSE(robot->getRobotNode("NoSuchNode"));

    for (const auto& [setName, members] : s.at("node_sets").items())
    {
        VirtualRobot::RobotNodeSetPtr rns = robot->getRobotNodeSet(setName);
        ASSERT_TRUE(rns) << setName;
        EXPECT_EQ(namesOf(rns->getAllRobotNodes()), members.get<std::vector<std::string>>());
        // getSceneObjectSet(name): the same nodes as scene objects.
        VirtualRobot::SceneObjectSetPtr sos = robot->getSceneObjectSet(setName);
        ASSERT_TRUE(sos) << setName;
        ASSERT_EQ(sos->getSize(), members.size());
        for (std::size_t i = 0; i < members.size(); ++i)
        {
            EXPECT_EQ(sos->getSceneObject(i)->getName(), members.at(i).get<std::string>());
            EXPECT_EQ(sos->getSceneObject(i), robot->getRobotNode(members.at(i)));
        }
    }
    EXPECT_FALSE(robot->getRobotNodeSet("NoSuchSet"));
    EXPECT_FALSE(robot->getSceneObjectSet("NoSuchSet"));

    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector("Hand");
    ASSERT_TRUE(eef);
    EXPECT_EQ(eef->getName(), "Hand");
    EXPECT_FALSE(robot->getEndEffector("NoSuchHand"));
}

TEST(ManualRobot, AccessorsOnArmarIII)
{
    SIMOX_REQUIRE_SHARED(kArmar);
    VirtualRobot::RuntimeEnvironment::addDataPath(sharedSimox(""));
    // Relative to the data path, as the manual's programs do.
    VirtualRobot::RobotPtr robot = loadRobot("robots/ArmarIII/ArmarIII.xml");
    ASSERT_TRUE(robot);
    // From the file text: <Robot Type="Armar3" RootNode="Armar3_Base"> (no StandardName, so the
    // name is the type, as in Simox).
    EXPECT_EQ(robot->getType(), "Armar3");
    EXPECT_EQ(robot->getName(), "Armar3");
    EXPECT_EQ(robot->getRootNode()->getName(), "Armar3_Base");

    VirtualRobot::RobotNodeSetPtr rns = robot->getRobotNodeSet("TorsoRightArm");
    ASSERT_TRUE(rns);
    EXPECT_EQ(namesOf(rns->getAllRobotNodes()),
              (std::vector<std::string>{"Hip Pitch", "Hip Roll", "Hip Yaw", "Shoulder 1 R",
                                        "Shoulder 2 R", "Upperarm R", "Elbow R", "Underarm R",
                                        "Wrist 1 R", "Wrist 2 R"}));
    EXPECT_EQ(rns->getSize(), 10u);
    EXPECT_EQ(rns->getTCP()->getName(), "TCP R");
    EXPECT_EQ(robot->getSceneObjectSet("TorsoRightArm")->getSize(), 10u);

    // ArmarIII-RightArm.xml: Elbow R <Limits unit="degree" lo="-114.58" hi="55"/>.
    VirtualRobot::RobotNodePtr rn = robot->getRobotNode("Elbow R");
    ASSERT_TRUE(rn);
    rn->setJointValue(2.0f);
    EXPECT_NEAR(rn->getJointValue(), deg(55.0f), 1e-5f);
    rn->setJointValue(-0.5f);
    EXPECT_NEAR(rn->getJointValue(), -0.5f, 1e-6f);

    // ArmarIII-RightHand.xml: <Endeffector name="Hand R" base="Hand R Base" tcp="TCP R" gcp="GCP
    // R"> with the "Precision Preshape" Ring R J0 = 1, Ring R J1 = 2, Thumb R J0 = 0 (radian).
    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector("Hand R");
    ASSERT_TRUE(eef);
    EXPECT_EQ(eef->getName(), "Hand R");
    EXPECT_EQ(eef->getTcp()->getName(), "TCP R");
    EXPECT_EQ(eef->getGCP()->getName(), "GCP R");
    EXPECT_TRUE(eef->setPreshape("Precision Preshape"));
    EXPECT_NEAR(robot->getRobotNode("Ring R J0")->getJointValue(), 1.0f, 1e-6f);
    EXPECT_NEAR(robot->getRobotNode("Ring R J1")->getJointValue(), 2.0f, 1e-6f);
    EXPECT_NEAR(robot->getRobotNode("Thumb R J0")->getJointValue(), 0.0f, 1e-6f);
    EXPECT_TRUE(robot->getEndEffector("Hand L"));
}

TEST(ManualRobot, CoMCollisionModelsAndVisualization)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    // By hand from demo_arm.xml / demo_hand.xml at q = 0: masses 5, 4, 4, 3.5, 3.5, 2.2, 2.0, 0.5
    // (Base..Joint7) at CoM z = 75, 245, 420, 640, 820, 1040, 1160, 1233; HandBase 0.8 at z = 1306
    // (bbox of box z 0..70 and cylinder z -10..0, +1276); the finger links at their box centres
    // (thumb y = -45, index/middle y = +45, x = +-25). Sum 25.83 kg, sum m*z = 14878.155,
    // sum m*y = (0.24 - 0.09) * 45 = 6.75.
    const Eigen::Vector3f com = robot->getCoMGlobal();
    EXPECT_NEAR(com.z(), 576.0029f, 0.01f);
    EXPECT_NEAR(com.y(), 0.26132f, 0.01f);
    EXPECT_NEAR(com.x(), 0.0f, 0.01f);
    // Moving the base moves the CoM with it.
    robot->setGlobalPose(translation(-450, 0, 750));
    EXPECT_TRUE(vectorNear(robot->getCoMGlobal(), Eigen::Vector3f(-450.0f, 0.26132f, 1326.0029f)));

    // The file gives collision geometry (<UseAsCollisionModel/>) to Base, Joint1..Joint7, HandBase
    // and the 8 finger joints: 17 nodes; tips, Flange, TCP and GCP have none.
    const std::vector<VirtualRobot::CollisionModelPtr> models = robot->getCollisionModels();
    EXPECT_EQ(models.size(), 17u);
    std::set<std::string> names;
    for (const auto& m : models)
    {
        ASSERT_TRUE(m);
        names.insert(m->getName());
        EXPECT_FALSE(m->getTriMeshModel()->empty());
    }
    EXPECT_EQ(names.count("Base"), 1u);
    EXPECT_EQ(names.count("Middle_Joint3"), 1u);
    EXPECT_EQ(names.count("TCP"), 0u);

    using VirtualRobot::SceneObject;
    for (SceneObject::VisualizationType type :
         {SceneObject::Full, SceneObject::Collision, SceneObject::CollisionData})
    {
        std::shared_ptr<VirtualRobot::Visualization> visu =
            robot->getVisualization<VirtualRobot::Visualization>(type);
        ASSERT_TRUE(visu);
        EXPECT_EQ(visu->getNumberOfNodes(), 17u) << "type " << type;
    }
}

TEST(ManualRobot, GlobalPosesAndClone)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    EXPECT_TRUE(poseNear(robot->getGlobalPose(), Eigen::Matrix4f::Identity()));

    // demo_scene.xml puts the base at (-450, 0, 750); at "home" the TCP is then at
    // (-50, 0, 1254) with R = diag(-1, 1, -1) (demo_expected.json).
    const json& home = expectedPose("data/scenes/demo_scene.xml", "home");
    robot->setGlobalPose(translation(-450, 0, 750));
    EXPECT_TRUE(poseNear(robot->getGlobalPose(), translation(-450, 0, 750)));
    robot->setJointValues(configOf(home));
    for (const auto& [node, p] : home.at("nodes").items())
    {
        EXPECT_TRUE(positionNear(robot->getRobotNode(node)->getGlobalPose(), vec3(p))) << node;
    }
    EXPECT_TRUE(
        rotationNear(robot->getRobotNode("TCP")->getGlobalPose(), mat3(home.at("R").at("TCP"))));

    // setGlobalPoseForRobotNode: at q = 0 the TCP is T(0, 0, 1376) from the base, so putting the
    // TCP at P puts the base at P * T(0, 0, -1376).
    robot->setJointValues(std::map<std::string, float>{{"Joint4", 0.0f}, {"Joint6", 0.0f}});
    Eigen::Matrix4f target = translation(100, 200, 300);
    target.block<3, 3>(0, 0) =
        Eigen::AngleAxisf(kPi / 2, Eigen::Vector3f::UnitX()).toRotationMatrix();
    robot->setGlobalPoseForRobotNode(robot->getRobotNode("TCP"), target);
    EXPECT_TRUE(poseNear(robot->getRobotNode("TCP")->getGlobalPose(), target));
    // Rx(90) * (0, 0, -1376) = (0, 1376, 0).
    Eigen::Matrix4f base = target;
    base.block<3, 1>(0, 3) = Eigen::Vector3f(100, 200 + 1376, 300);
    EXPECT_TRUE(poseNear(robot->getGlobalPose(), base));
    EXPECT_NEAR(robot->getRobotNode("Joint4")->getJointValue(), 0.0f, 1e-6f);

    // clone(): the same configuration and pose; afterwards independent.
    robot->setGlobalPose(Eigen::Matrix4f::Identity());
    const json& ready = expectedPose(kDemoArm, "ready");
    robot->setJointValues(configOf(ready));
    VirtualRobot::RobotPtr copy = robot->clone();
    ASSERT_TRUE(copy);
    EXPECT_NE(copy, robot);
    EXPECT_EQ(copy->getName(), robot->getName());
    EXPECT_TRUE(positionNear(copy->getRobotNode("TCP")->getGlobalPose(),
                             vec3(ready.at("nodes").at("TCP"))));
    copy->getRobotNode("Joint2")->setJointValue(0.0f);
    copy->setGlobalPose(translation(1000, 0, 0));
    EXPECT_TRUE(positionNear(robot->getRobotNode("TCP")->getGlobalPose(),
                             vec3(ready.at("nodes").at("TCP"))));
    EXPECT_NEAR(robot->getRobotNode("Joint2")->getJointValue(), deg(45.0f), 1e-5f);
    EXPECT_TRUE(poseNear(robot->getGlobalPose(), Eigen::Matrix4f::Identity()));
}

// ---------------------------------------------------------------- RobotNode
TEST(ManualRobotNode, JointValuesPosesAndCoordinateTransformations)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);

    // Every configuration of demo_expected.json, one joint at a time as in the manual.
    for (const json& entry : demoExpected().at("poses").at(kDemoArm))
    {
        for (const VirtualRobot::RobotNodePtr& n : robot->getRobotNodes())
        {
            if (n->isJoint())
            {
                n->setJointValue(0.0f);
            }
        }
        for (const auto& [joint, value] : configOf(entry))
        {
            VirtualRobot::RobotNodePtr rn = robot->getRobotNode(joint);
            ASSERT_TRUE(rn) << joint;
            rn->setJointValue(value);
        }
        for (const auto& [node, p] : entry.at("nodes").items())
        {
            Eigen::Matrix4f pose = robot->getRobotNode(node)->getGlobalPose();
            EXPECT_TRUE(positionNear(pose, vec3(p))) << entry.at("name") << " " << node;
        }
        for (const auto& [node, r] : entry.at("R").items())
        {
            EXPECT_TRUE(rotationNear(robot->getRobotNode(node)->getGlobalPose(), mat3(r)))
                << entry.at("name") << " " << node;
        }
        if (entry.contains("joint_values"))
        {
            for (const auto& [joint, v] : entry.at("joint_values").items())
            {
                float value = robot->getRobotNode(joint)->getJointValue();
                EXPECT_NEAR(value, v.get<float>(), 1e-5f) << entry.at("name") << " " << joint;
            }
        }
        else
        {
            for (const auto& [joint, v] : configOf(entry))
            {
                EXPECT_NEAR(robot->getRobotNode(joint)->getJointValue(), v, 1e-6f) << joint;
            }
        }
    }

    // Coordinate transformations (manual 3.2.2.4) at "home": TCP at (400, 0, 504), R =
    // diag(-1,1,-1).
    robot->setJointValues(configOf(expectedPose(kDemoArm, "home")));
    VirtualRobot::RobotNodePtr robotNodeHand = robot->getRobotNode("TCP");
    const Eigen::Matrix3f flip = Eigen::Vector3f(-1, 1, -1).asDiagonal();
    // An object 100 mm below the TCP is 100 mm along the TCP's z (pointing down).
    const Eigen::Matrix4f poseObjectGlobal = translation(400, 0, 404);
    Eigen::Matrix4f localObjectPose = robotNodeHand->toLocalCoordinateSystem(poseObjectGlobal);
    EXPECT_TRUE(poseNear(localObjectPose, pose(flip, Eigen::Vector3f(0, 0, 100))));
    // And back: a pose 100 mm along the TCP's z, 20 along its x, is at (380, 0, 404) globally.
    const Eigen::Matrix4f localHandPose = translation(20, 0, 100);
    Eigen::Matrix4f globalHandPose = robotNodeHand->toGlobalCoordinateSystem(localHandPose);
    EXPECT_TRUE(poseNear(globalHandPose, pose(flip, Eigen::Vector3f(380, 0, 404))));

    // getCollisionModel(): Joint1's cylinder r 70, h 190 from z 0 to 190 in the node frame; the
    // model follows the node.
    VirtualRobot::RobotNodePtr j1 = robot->getRobotNode("Joint1");
    ASSERT_TRUE(j1->getCollisionModel());
    const Extents e = extentsOf(*j1->getCollisionModel()->getTriMeshModel());
    EXPECT_NEAR(e.min.z(), 0.0f, 1e-3f);
    EXPECT_NEAR(e.max.z(), 190.0f, 1e-3f);
    EXPECT_NEAR(e.max.x(), 70.0f, 1.0f);
    EXPECT_NEAR(e.min.x(), -70.0f, 1.0f);
    j1->setJointValue(0.3f);
    EXPECT_TRUE(poseNear(j1->getCollisionModel()->getGlobalPose(), j1->getGlobalPose()));
    EXPECT_TRUE(positionNear(j1->getGlobalPose(), Eigen::Vector3f(0, 0, 150)));
    EXPECT_FALSE(robot->getRobotNode("TCP")->getCollisionModel());
    EXPECT_EQ(j1->getName(), "Joint1");
}

// ---------------------------------------------------------------- RobotConfig
TEST(ManualRobotConfig, SetConfigThenApplyToTheRobot)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    // Consider all RobotNodes
    VirtualRobot::RobotConfigPtr c = robot->getConfig();
    ASSERT_TRUE(c);
    // All 15 joints, at their initial value 0.
    EXPECT_EQ(c->getNodeNames().size(),
              demoExpected().at("structure").at(kDemoArm).at("joints").get<std::size_t>());
    const json& twist = expectedPose(kDemoArm, "twist");
    for (const auto& [joint, value] : configOf(twist))
    {
        EXPECT_TRUE(c->setConfig(joint, value)) << joint;
    }
    EXPECT_FALSE(c->setConfig("NoSuchJoint", 0.5f));
    // Nothing moves until the configuration is applied.
    EXPECT_TRUE(
        positionNear(robot->getRobotNode("TCP")->getGlobalPose(), Eigen::Vector3f(0, 0, 1376)));
    EXPECT_TRUE(robot->setConfig(c));
    EXPECT_TRUE(positionNear(robot->getRobotNode("TCP")->getGlobalPose(),
                             vec3(twist.at("nodes").at("TCP"))));
    EXPECT_TRUE(
        rotationNear(robot->getRobotNode("TCP")->getGlobalPose(), mat3(twist.at("R").at("TCP"))));

    // The manual's three lines.
    VirtualRobot::RobotConfigPtr c2 = robot->getConfig();
    c2->setConfig("Joint1", 0.5f);
    robot->setConfig(c2);
    EXPECT_NEAR(robot->getRobotNode("Joint1")->getJointValue(), 0.5f, 1e-6f);
    EXPECT_NEAR(robot->getRobotNode("Joint3")->getJointValue(), deg(90.0f), 1e-5f);
}

// ---------------------------------------------------------------- RobotNodeSet
TEST(ManualRobotNodeSet, JointValuesBothFormsTcpAndSize)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    VirtualRobot::RobotNodeSetPtr rns = robot->getRobotNodeSet("Arm");
    ASSERT_TRUE(rns);
    EXPECT_EQ(rns->getSize(), 7u);
    VirtualRobot::RobotNodePtr tcp = rns->getTCP();
    ASSERT_TRUE(tcp);
    EXPECT_EQ(tcp->getName(), "TCP");
    EXPECT_EQ(rns->getTcp(), tcp);

    std::vector<float> jointValues = rns->getJointValues();
    EXPECT_EQ(jointValues, std::vector<float>(7, 0.0f));

    // "ready" in node-set order Joint1..Joint7.
    const json& ready = expectedPose(kDemoArm, "ready");
    const std::map<std::string, float> readyConfig = configOf(ready);
    for (unsigned int i = 0; i < rns->getSize(); ++i)
    {
        jointValues[i] = readyConfig.at("Joint" + std::to_string(i + 1));
    }
    rns->setJointValues(jointValues);
    EXPECT_TRUE(positionNear(tcp->getGlobalPose(), vec3(ready.at("nodes").at("TCP"))));
    EXPECT_TRUE(rotationNear(tcp->getGlobalPose(), mat3(ready.at("R").at("TCP"))));

    Eigen::VectorXf q;
    rns->getJointValues(q);
    ASSERT_EQ(q.size(), 7);
    for (int i = 0; i < 7; ++i)
    {
        EXPECT_NEAR(q[i], readyConfig.at("Joint" + std::to_string(i + 1)), 1e-6f) << i;
    }

    const json& twist = expectedPose(kDemoArm, "twist");
    const std::map<std::string, float> twistConfig = configOf(twist);
    Eigen::VectorXf qt(7);
    for (int i = 0; i < 7; ++i)
    {
        qt[i] = twistConfig.at("Joint" + std::to_string(i + 1));
    }
    rns->setJointValues(qt);
    EXPECT_TRUE(positionNear(tcp->getGlobalPose(), vec3(twist.at("nodes").at("TCP"))));
    EXPECT_TRUE(rotationNear(tcp->getGlobalPose(), mat3(twist.at("R").at("TCP"))));
    const std::vector<float> back = rns->getJointValues();
    for (int i = 0; i < 7; ++i)
    {
        EXPECT_NEAR(back[static_cast<std::size_t>(i)], qt[i], 1e-6f);
    }
    // A wrong number of values is refused.
    EXPECT_THROW(rns->setJointValues(std::vector<float>(3, 0.0f)), VirtualRobotException);
    EXPECT_THROW(rns->setJointValues(Eigen::VectorXf::Zero(8)), VirtualRobotException);

    // The hand's set: 8 joints, TCP from demo_hand.xml (tcp="TCP").
    EXPECT_EQ(robot->getRobotNodeSet("Hand")->getSize(), 8u);
    EXPECT_EQ(robot->getRobotNodeSet("Hand")->getTcp()->getName(), "TCP");
}

// ---------------------------------------------------------------- EndEffector
TEST(ManualEndEffector, PreshapeOpenActorsTcpAndGcp)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector("Hand");
    ASSERT_TRUE(eef);
    EXPECT_EQ(eef->getName(), "Hand");
    // <Endeffector name="Hand" base="HandBase" tcp="TCP" gcp="GCP">
    EXPECT_EQ(eef->getTcp(), robot->getRobotNode("TCP"));
    EXPECT_EQ(eef->getGCP(), robot->getRobotNode("GCP"));

    const json& hp = expectedPose(kDemoArm, "home_hand_grasp_preshape");
    robot->setJointValues(configOf(expectedPose(kDemoArm, "home")));
    EXPECT_TRUE(positionNear(eef->getTcp()->getGlobalPose(), Eigen::Vector3f(400, 0, 504)));
    EXPECT_TRUE(positionNear(eef->getGCP()->getGlobalPose(), Eigen::Vector3f(400, 0, 464)));

    // Preshape "Grasp": 30/30 thumb, 30/30/20 fingers (degree).
    EXPECT_TRUE(eef->setPreshape("Grasp"));
    for (const auto& [node, p] : hp.at("nodes").items())
    {
        EXPECT_TRUE(positionNear(robot->getRobotNode(node)->getGlobalPose(), vec3(p))) << node;
    }
    EXPECT_TRUE(rotationNear(robot->getRobotNode("Index_Tip")->getGlobalPose(),
                             mat3(hp.at("R").at("Index_Tip"))));
    EXPECT_NEAR(robot->getRobotNode("Index_Joint3")->getJointValue(), deg(20.0f), 1e-5f);
    EXPECT_FALSE(eef->setPreshape("NoSuchPreshape"));

    // openActors(): every finger joint closes with 0..90 degree, so it opens to 0: the open hand
    // at "home" has Index_Tip at Flange (400, 0, 614) + diag(-1,1,-1) * (25, 45, 215) = (375, 45,
    // 399).
    eef->openActors();
    for (const std::string& j : demoExpected()
                                    .at("structure")
                                    .at(kDemoArm)
                                    .at("node_sets")
                                    .at("Hand")
                                    .get<std::vector<std::string>>())
    {
        EXPECT_NEAR(robot->getRobotNode(j)->getJointValue(), 0.0f, 1e-6f) << j;
    }
    EXPECT_TRUE(positionNear(robot->getRobotNode("Index_Tip")->getGlobalPose(),
                             Eigen::Vector3f(375, 45, 399)));
    EXPECT_TRUE(positionNear(robot->getRobotNode("Thumb_Tip")->getGlobalPose(),
                             Eigen::Vector3f(400, -45, 434)));
}

TEST(ManualEndEffector, CloseActors)
{
    VirtualRobot::RobotPtr robot = loadRobot(demoArmFile());
    ASSERT_TRUE(robot);
    robot->setJointValues(configOf(expectedPose(kDemoArm, "home")));
    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector("Hand");
    ASSERT_TRUE(eef);
    eef->openActors();

    // A 30 mm box at the GCP (400, 0, 464): between the thumb (y = -45) and the fingers (y = +45).
    VirtualRobot::ObstaclePtr obstacle = VirtualRobot::Obstacle::createBox(30.0f, 30.0f, 30.0f);
    obstacle->setGlobalPose(translation(400, 0, 464));

    const std::vector<VirtualRobot::EndEffector::ContactInfo> contacts = eef->closeActors(obstacle);
    // The fingers stop on the box, so there are contacts, all with the box, all on hand nodes,
    // and the actor joints have left their open position 0.
    ASSERT_FALSE(contacts.empty());
    const VirtualRobot::RobotNodeSetPtr hand = robot->getRobotNodeSet("HandColModel");
    for (const auto& c : contacts)
    {
        EXPECT_EQ(c.obstacle, obstacle);
        ASSERT_TRUE(c.robotNode);
        EXPECT_TRUE(hand->hasRobotNode(c.robotNode)) << c.robotNode->getName();
    }
    EXPECT_GT(robot->getRobotNode("Thumb_Joint1")->getJointValue(), 0.0f);
    EXPECT_GT(robot->getRobotNode("Index_Joint1")->getJointValue(), 0.0f);
    // The fingers could not close fully (90 degree) around a 30 mm box.
    EXPECT_LT(robot->getRobotNode("Index_Joint1")->getJointValue(), deg(90.0f));

    // The same with a SceneObjectSet.
    eef->openActors();
    auto set = std::make_shared<VirtualRobot::SceneObjectSet>("Obstacles");
    set->addSceneObject(obstacle);
    const auto contactsSet = eef->closeActors(set);
    EXPECT_FALSE(contactsSet.empty());

    // Without obstacles only self-collisions stop the fingers: they close further than on the box.
    const float onBox = robot->getRobotNode("Index_Joint1")->getJointValue();
    eef->openActors();
    eef->closeActors();
    EXPECT_GE(robot->getRobotNode("Index_Joint1")->getJointValue(), onBox - 1e-4f);
}

} // namespace
