#include "facade_models.hpp"

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Nodes/RobotNodePrismatic.h>
#include <VirtualRobot/Nodes/RobotNodeRevolute.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Sensor/CameraSensor.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <gtest/gtest.h>
#include <simox/model/kinematics.hpp>

using namespace VirtualRobot;

namespace
{

void expectPosition(const Eigen::Matrix4f& pose, const Eigen::Vector3f& expected, float tol = 1e-3f)
{
    EXPECT_NEAR(pose(0, 3), expected.x(), tol);
    EXPECT_NEAR(pose(1, 3), expected.y(), tol);
    EXPECT_NEAR(pose(2, 3), expected.z(), tol);
}

Eigen::Matrix4f poseAt(const Eigen::Vector3f& p, float yaw = 0.0f)
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 3>(0, 0) = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    m.block<3, 1>(0, 3) = p;
    return m;
}

} // namespace

TEST(FacadeRobot, CreatesNodesOfTheRightKindInPreorder)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    EXPECT_EQ(robot->getName(), "MyArm");
    EXPECT_EQ(robot->getType(), "TwoLink");
    ASSERT_EQ(robot->getRobotNodes().size(), 6u);
    EXPECT_EQ(robot->getRootNode()->getName(), "Base");
    EXPECT_TRUE(std::dynamic_pointer_cast<RobotNodeRevolute>(robot->getRobotNode("Joint1")));
    EXPECT_TRUE(std::dynamic_pointer_cast<RobotNodePrismatic>(robot->getRobotNode("Slider")));
    EXPECT_FALSE(robot->getRobotNode("Joint1")->isTranslationalJoint());
    EXPECT_TRUE(robot->getRobotNode("Slider")->isTranslationalJoint());
    EXPECT_FALSE(robot->getRobotNode("TCP")->isJoint());
    EXPECT_EQ(robot->getRobotNode("nope"), nullptr);
    EXPECT_TRUE(robot->hasRobotNode("TCP"));
    EXPECT_EQ(robot->getRobotNode("Joint2")->getParent()->getName(), "Joint1");
    EXPECT_EQ(robot->getRootNode()->getParent(), nullptr);
    ASSERT_EQ(robot->getRobotNode("TCP")->getChildren().size(), 2u);
    EXPECT_EQ(robot->getRobotNode("Joint1")->getAllChildren().size(), 4u);
}

TEST(FacadeRobot, HandComputedPoses)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotNodePtr j1 = robot->getRobotNode("Joint1");
    RobotNodePtr j2 = robot->getRobotNode("Joint2");
    RobotNodePtr tcp = robot->getRobotNode("TCP");
    expectPosition(tcp->getGlobalPose(), {300, 0, 100});

    j1->setJointValue(static_cast<float>(M_PI_2));
    EXPECT_NEAR(j1->getJointValue(), M_PI_2, 1e-6);
    expectPosition(j2->getGlobalPose(), {0, 200, 100});
    expectPosition(tcp->getGlobalPose(), {0, 300, 100});

    j2->setJointValue(static_cast<float>(M_PI_2));
    expectPosition(tcp->getGlobalPose(), {-100, 200, 100});
    // TCP x axis points along -x after two quarter turns.
    EXPECT_NEAR(tcp->getGlobalPose()(0, 0), -1.0f, 1e-5f);

    Eigen::Matrix4f expectedLocal = Eigen::Matrix4f::Identity();
    expectedLocal(0, 3) = 200.0f;
    EXPECT_TRUE(j2->getLocalTransformation().isApprox(expectedLocal));

    // Global <-> local round trip and a hand-checked point.
    const Eigen::Matrix4f object = poseAt({-100, 250, 100});
    const Eigen::Matrix4f local = tcp->toLocalCoordinateSystem(object);
    // TCP frame: x -> -x global, y -> -y global; object is 50 mm along global +y = local -y.
    expectPosition(local, {0, -50, 0});
    EXPECT_TRUE(tcp->toGlobalCoordinateSystem(local).isApprox(object, 1e-5f));
    EXPECT_TRUE(tcp->toLocalCoordinateSystemVec({-100, 250, 100})
                    .isApprox(Eigen::Vector3f(0, -50, 0), 1e-4f));

    // Axis of Joint2 in global coordinates stays +z.
    auto j2r = std::dynamic_pointer_cast<RobotNodeRevolute>(j2);
    EXPECT_TRUE(j2r->getJointRotationAxis().isApprox(Eigen::Vector3f::UnitZ()));
    auto slider = std::dynamic_pointer_cast<RobotNodePrismatic>(robot->getRobotNode("Slider"));
    EXPECT_TRUE(slider->getJointTranslationDirection().isApprox(Eigen::Vector3f(-1, 0, 0), 1e-5f));
}

TEST(FacadeRobot, LimitsClampAndCanBeChanged)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotNodePtr j2 = robot->getRobotNode("Joint2");
    j2->setJointValue(5.0f);
    EXPECT_FLOAT_EQ(j2->getJointValue(), 2.0f);
    EXPECT_FLOAT_EQ(j2->getJointLimitLo(), -2.0f);
    EXPECT_FALSE(j2->checkJointLimits(2.5f));

    RobotPtr before = robot->clone();
    j2->setJointLimits(-1.0f, 1.0f);
    EXPECT_FLOAT_EQ(j2->getJointLimitHi(), 1.0f);
    EXPECT_FLOAT_EQ(j2->getJointValue(), 1.0f);                               // re-clamped
    EXPECT_FLOAT_EQ(before->getRobotNode("Joint2")->getJointLimitHi(), 2.0f); // copy on write
    EXPECT_THROW(j2->setJointLimits(1.0f, -1.0f), VirtualRobotException);

    robot->setEnforceJointLimits(false);
    j2->setJointValue(3.0f);
    EXPECT_FLOAT_EQ(j2->getJointValue(), 3.0f);
    EXPECT_THROW(j2->setGlobalPose(Eigen::Matrix4f::Identity()), VirtualRobotException);
}

TEST(FacadeRobot, CloneHasIndependentJointsAndSharesTheModel)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    robot->getRobotNode("Joint1")->setJointValue(0.3f);
    RobotPtr copy = robot->clone("Copy");
    EXPECT_EQ(copy->getName(), "Copy");
    EXPECT_EQ(&copy->model(), &robot->model());
    EXPECT_FLOAT_EQ(copy->getRobotNode("Joint1")->getJointValue(), 0.3f);

    copy->getRobotNode("Joint1")->setJointValue(-0.7f);
    copy->setGlobalPose(poseAt({1000, 0, 0}));
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint1")->getJointValue(), 0.3f);
    EXPECT_TRUE(robot->getGlobalPose().isIdentity());
    EXPECT_NE(copy->getRobotNode("TCP")->getGlobalPose()(0, 3),
              robot->getRobotNode("TCP")->getGlobalPose()(0, 3));
    // The clone's collision/visual owners are the clone's nodes.
    EXPECT_EQ(copy->getRobotNode("Joint1")->getRobot(), copy);
}

TEST(FacadeRobot, NodePointerKeepsTheRobotAlive)
{
    RobotNodePtr tcp;
    std::weak_ptr<Robot> weak;
    {
        RobotPtr robot = Robot::create(facade_test::twoLinkArm());
        weak = robot;
        tcp = robot->getRobotNode("TCP");
    }
    ASSERT_FALSE(weak.expired());
    tcp->getParent()->getParent()->setJointValue(static_cast<float>(M_PI_2)); // Joint1
    expectPosition(tcp->getGlobalPose(), {0, 300, 100});
    EXPECT_EQ(tcp->getRobot()->getName(), "MyArm");
    tcp.reset();
    EXPECT_TRUE(weak.expired());
}

TEST(FacadeRobot, CollisionModelFollowsNodeAndSurvivesRobot)
{
    auto mesh = std::make_shared<simox::geometry::TriMesh>();
    mesh->vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh->triangles = {{0, 1, 2}};
    simox::model::RobotModelBuilder b("Stick", "", "Root");
    auto root = facade_test::node("Root", Eigen::Vector3d::Zero(),
                                  simox::model::JointType::Revolute, {"Link"});
    b.addNode(root);
    auto link = facade_test::node("Link", {100, 0, 0}, simox::model::JointType::Fixed, {});
    link.node.collision.present = true;
    link.node.collision.mesh = mesh;
    link.node.visualization.present = true;
    link.node.visualization.mesh = mesh;
    b.addNode(link);

    CollisionModelPtr model;
    {
        RobotPtr robot = Robot::create(b.build());
        EXPECT_EQ(robot->getName(), "Stick"); // name defaults to the type
        model = robot->getRobotNode("Link")->getCollisionModel();
        ASSERT_TRUE(model);
        EXPECT_EQ(robot->getCollisionModels().size(), 1u);
        robot->getRootNode()->setJointValue(static_cast<float>(M_PI_2));
        expectPosition(model->getGlobalPose(), {0, 100, 0});
        EXPECT_EQ(robot->getVisualizationNodes(SceneObject::Full).size(), 1u);
        EXPECT_EQ(robot->getVisualizationNodes(SceneObject::Collision).size(), 1u);
        auto visualization = robot->getVisualization(SceneObject::CollisionData);
        ASSERT_TRUE(visualization);
        EXPECT_EQ(visualization->getNumberOfNodes(), 1u);
        CollisionModelPtr copy = model->clone();
        robot->getRootNode()->setJointValue(0.0f);
        expectPosition(copy->getGlobalPose(), {0, 100, 0}); // free-standing copy keeps its pose
        expectPosition(model->getGlobalPose(), {100, 0, 0});
    }
    // The robot is gone (the collision model does not keep it); the model keeps its last pose.
    expectPosition(model->getGlobalPose(), {100, 0, 0});
    EXPECT_EQ(model->getTriMeshModel()->numberOfTriangles(), 1u);
}

TEST(FacadeRobot, CoMOfTwoLinks)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    EXPECT_FLOAT_EQ(robot->getMass(), 3.0f);
    // q = 0: Joint1 CoM (100,0,100), Joint2 CoM (250,0,100) -> (450/3, 0, 100).
    EXPECT_TRUE(robot->getCoMGlobal().isApprox(Eigen::Vector3f(150, 0, 100), 1e-5f));
    robot->getRobotNode("Joint1")->setJointValue(static_cast<float>(M_PI_2));
    // Joint1 CoM (0,100,100), Joint2 CoM (0,250,100).
    EXPECT_TRUE(robot->getCoMGlobal().isApprox(Eigen::Vector3f(0, 150, 100), 1e-4f));
    robot->setGlobalPose(poseAt({10, 20, 30}));
    EXPECT_TRUE(robot->getCoMGlobal().isApprox(Eigen::Vector3f(10, 170, 130), 1e-4f));
    EXPECT_TRUE(robot->getCoMLocal().isApprox(Eigen::Vector3f(0, 150, 100), 1e-4f));

    // Without mass: the root position.
    simox::model::RobotModelBuilder b("Massless", "", "R");
    b.addNode(facade_test::node("R", {5, 6, 7}, simox::model::JointType::Fixed, {}));
    RobotPtr massless = Robot::create(b.build());
    EXPECT_TRUE(massless->getCoMGlobal().isApprox(Eigen::Vector3f(5, 6, 7)));
}

TEST(FacadeRobot, GlobalPoseAndGlobalPoseForRobotNode)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    robot->getRobotNode("Joint1")->setJointValue(0.4f);
    robot->setGlobalPose(poseAt({100, 0, 0}, static_cast<float>(M_PI_2)));
    // Base rotated 90°: TCP at q=(0.4,0): base + Rz(90)*(Rz(0.4)*(300,0,0) + (0,0,100)).
    const Eigen::Vector3f inBase(300.0f * std::cos(0.4f), 300.0f * std::sin(0.4f), 100.0f);
    const Eigen::Vector3f expected =
        Eigen::Vector3f(100, 0, 0) +
        Eigen::AngleAxisf(static_cast<float>(M_PI_2), Eigen::Vector3f::UnitZ()) * inBase;
    expectPosition(robot->getRobotNode("TCP")->getGlobalPose(), expected);
    EXPECT_TRUE((robot->getRobotNode("TCP")->getPoseInRootFrame().block<3, 1>(0, 3).isApprox(
        inBase, 1e-4f)));

    const Eigen::Matrix4f target = poseAt({500, -200, 50}, 0.3f);
    RobotNodePtr tcp = robot->getRobotNode("TCP");
    robot->setGlobalPoseForRobotNode(tcp, target);
    EXPECT_TRUE(tcp->getGlobalPose().isApprox(target, 1e-4f));
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint1")->getJointValue(), 0.4f);
}

TEST(FacadeRobot, SensorsHangOnTheirNode)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    ASSERT_EQ(robot->getSensors().size(), 1u);
    SensorPtr eye = robot->getSensor("Eye");
    ASSERT_TRUE(eye);
    EXPECT_TRUE(std::dynamic_pointer_cast<CameraSensor>(eye));
    EXPECT_EQ(eye->getRobotNode()->getName(), "TCP");
    EXPECT_EQ(robot->getRobotNode("TCP")->getSensors().size(), 1u);
    expectPosition(eye->getGlobalPose(), {300, 0, 105});
    robot->getRobotNode("Joint1")->setJointValue(static_cast<float>(M_PI_2));
    expectPosition(eye->getGlobalPose(), {0, 300, 105});
}

TEST(FacadeRobot, SetModelKeepsNodeObjectsAndAddsSets)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotNodePtr j1 = robot->getRobotNode("Joint1");
    RobotNodeSetPtr arm = robot->getRobotNodeSet("Arm");
    j1->setJointValue(0.25f);
    simox::model::NodeSetSpec extra;
    extra.name = "Extra";
    extra.nodes = {robot->model().findNode("Finger")};
    extra.kinematicRoot = 0;
    extra.tcp = extra.nodes.back();
    robot->setModel(simox::model::withNodeSet(robot->model(), extra));
    EXPECT_TRUE(robot->hasRobotNodeSet("Extra"));
    EXPECT_EQ(robot->getRobotNode("Joint1"), j1);
    EXPECT_EQ(robot->getRobotNodeSet("Arm"), arm);
    EXPECT_FLOAT_EQ(j1->getJointValue(), 0.25f);

    simox::model::RobotModelBuilder b("Other", "", "R");
    b.addNode(facade_test::node("R", {0, 0, 0}, simox::model::JointType::Fixed, {}));
    EXPECT_THROW(robot->setModel(b.build()), VirtualRobotException);
}
