#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/math/pose.hpp>
#include <VirtualRobot/Visualization/SceneDrawing.h>

#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace simox::visualization;
using VirtualRobot::SceneObject;

namespace
{

std::string projectFile(const std::string& relative)
{
    return (simox::test::projectDataDir() / relative).string();
}

VirtualRobot::RobotPtr demoArm()
{
    return VirtualRobot::RobotIO::loadRobot(projectFile("robots/demo_arm/demo_arm.xml"));
}

Eigen::Isometry3d iso(const Eigen::Matrix4f& m) { return simox::math::fromMatrix4f(m); }

} // namespace

TEST(SceneDrawing, RobotMeshesFollowTheNodesAndAreNamedAfterThem)
{
    VirtualRobot::RobotPtr robot = demoArm();
    robot->setJointValue("Joint2", 0.4f);
    DrawList list;
    addRobot(list, *robot);

    std::map<std::string, const MeshItem*> byName;
    for (const MeshItem& item : list.meshes)
        byName[item.name] = &item;
    int withVisual = 0;
    for (const VirtualRobot::RobotNodePtr& node : robot->getRobotNodes())
    {
        const auto visual = node->getVisualization(SceneObject::Full);
        if (!visual || visual->getTriMeshModel()->empty())
            continue;
        ++withVisual;
        const auto found = byName.find("DemoArm/" + node->getName());
        ASSERT_NE(found, byName.end()) << node->getName();
        EXPECT_TRUE(found->second->pose.isApprox(iso(node->getGlobalPose()), 1e-6)) << node->getName();
        EXPECT_EQ(found->second->style, MeshStyle::Shaded);
        EXPECT_EQ(found->second->mesh, visual->getTriMeshModel()) << "meshes are shared, not copied";
    }
    EXPECT_GT(withVisual, 5);
    EXPECT_EQ(static_cast<int>(list.meshes.size()), withVisual);
}

TEST(SceneDrawing, CollisionDataIsWireframeOfTheCollisionMeshes)
{
    VirtualRobot::RobotPtr robot = demoArm();
    DrawList list;
    DrawOptions options;
    options.mode = SceneObject::CollisionData;
    addRobot(list, *robot, options);
    ASSERT_FALSE(list.meshes.empty());
    for (const MeshItem& item : list.meshes)
    {
        EXPECT_EQ(item.style, MeshStyle::Wireframe);
        const std::string node = item.name.substr(item.name.find('/') + 1);
        EXPECT_EQ(item.mesh, robot->getRobotNode(node)->getCollisionModel()->getVisualization()->getTriMeshModel());
    }
}

TEST(SceneDrawing, AllFramesGivesOneFramePerNode)
{
    VirtualRobot::RobotPtr robot = demoArm();
    DrawList list;
    DrawOptions options;
    options.allFrames = true;
    options.frameLength = 40;
    addRobot(list, *robot, options);
    ASSERT_EQ(list.frames.size(), robot->getRobotNodes().size());
    const auto tcp = robot->getRobotNode("TCP");
    bool found = false;
    for (const FrameItem& frame : list.frames)
        if (frame.label == "TCP")
        {
            found = true;
            EXPECT_TRUE(frame.pose.isApprox(iso(tcp->getGlobalPose()), 1e-6));
        }
    EXPECT_TRUE(found);
}

TEST(SceneDrawing, GraspFramesAndTheHandAtAGrasp)
{
    VirtualRobot::RobotPtr robot = demoArm();
    VirtualRobot::ManipulationObjectPtr cup =
        VirtualRobot::ObjectIO::loadManipulationObject(projectFile("objects/cup.xml"));
    Eigen::Matrix4f objectPose = Eigen::Matrix4f::Identity();
    objectPose.block<3, 1>(0, 3) = Eigen::Vector3f(400, 200, 700);
    cup->setGlobalPose(objectPose);
    VirtualRobot::GraspSetPtr grasps = cup->getGraspSet("DemoHandGrasps");
    ASSERT_TRUE(grasps);

    DrawList frames;
    addGraspFrames(frames, *grasps, objectPose, 25.0);
    ASSERT_EQ(frames.frames.size(), grasps->getSize());
    for (unsigned i = 0; i < grasps->getSize(); ++i)
    {
        EXPECT_EQ(frames.frames[i].label, grasps->getGrasp(i)->getName());
        EXPECT_TRUE(frames.frames[i].pose.isApprox(iso(grasps->getGrasp(i)->getTcpPoseGlobal(objectPose)), 1e-5));
        EXPECT_DOUBLE_EQ(frames.frames[i].length, 25.0);
    }

    // The hand at the first grasp: each hand mesh sits relative to the grasp's TCP pose as the
    // node sits relative to the TCP when the hand has the grasp's preshape.
    const VirtualRobot::GraspPtr grasp = grasps->getGrasp(0);
    const VirtualRobot::EndEffectorPtr eef = robot->getEndEffector("Hand");
    const Eigen::Matrix4f robotPoseBefore = robot->getGlobalPose();
    const float shoulderBefore = robot->getRobotNode("Joint2")->getJointValue();
    DrawList hand;
    addHandAtGrasp(hand, *eef, *grasp, objectPose);
    ASSERT_FALSE(hand.meshes.empty());
    EXPECT_TRUE(robot->getGlobalPose().isApprox(robotPoseBefore)) << "the robot itself is not moved";
    EXPECT_EQ(robot->getRobotNode("Joint2")->getJointValue(), shoulderBefore);

    VirtualRobot::RobotPtr reference = robot->clone();
    reference->getEndEffector("Hand")->setPreshape(grasp->getPreshapeName());
    if (!grasp->getConfiguration().empty())
        reference->setJointValues(grasp->getConfiguration());
    const Eigen::Isometry3d tcpInv = iso(reference->getRobotNode(eef->getTcpName())->getGlobalPose()).inverse();
    const Eigen::Isometry3d target = iso(grasp->getTcpPoseGlobal(objectPose));
    for (const MeshItem& item : hand.meshes)
    {
        const std::string node = item.name.substr(item.name.find('/') + 1);
        const Eigen::Isometry3d expected = target * tcpInv * iso(reference->getRobotNode(node)->getGlobalPose());
        EXPECT_TRUE(item.pose.isApprox(expected, 1e-4)) << node;
    }
    EXPECT_LT(hand.meshes.size(), static_cast<std::size_t>(robot->getRobotNodes().size()))
        << "only the end effector's nodes are drawn";
}

TEST(SceneDrawing, ContactsBecomePointsWithApproachLines)
{
    VirtualRobot::EndEffector::ContactInfo contact;
    contact.contactPointObstacleGlobal = Eigen::Vector3f(10, 20, 30);
    contact.approachDirectionGlobal = Eigen::Vector3f(0, 0, -2);
    VirtualRobot::EndEffector::ContactInfo noDirection;
    noDirection.contactPointObstacleGlobal = Eigen::Vector3f(1, 2, 3);
    DrawList list;
    addContacts(list, {contact, noDirection}, 4.0);
    ASSERT_EQ(list.points.size(), 2u);
    EXPECT_TRUE(list.points[0].position.isApprox(Eigen::Vector3d(10, 20, 30)));
    EXPECT_DOUBLE_EQ(list.points[0].radius, 4.0);
    ASSERT_EQ(list.lines.size(), 1u);
    EXPECT_TRUE(list.lines[0].points[1].isApprox(Eigen::Vector3d(10, 20, 50))) << "20 mm back along the approach";
}
