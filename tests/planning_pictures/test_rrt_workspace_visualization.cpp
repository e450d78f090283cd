// The manual's RRT workspace visualization (4.1.4) on the project's DemoArm: a BiRrt around an
// obstacle that blocks the straight motion, its trees, its solution and the start configuration
// drawn at the TCP, checked against the robot's own forward kinematics.
#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>
#include <MotionPlanning/Planner/BiRrt.h>
#include <MotionPlanning/Saba.h>
#include <MotionPlanning/Visualization/RrtWorkspaceVisualization.h>
#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/XML/RobotIO.h>

#include "planning_pictures_support.hpp"

#include <gtest/gtest.h>

using namespace VirtualRobot;

namespace
{

/// TCP position of `config` of the arm on a clone (the robot itself is not moved).
Eigen::Vector3d tcpOf(const RobotPtr& robot, const Eigen::VectorXf& config)
{
    RobotPtr clone = robot->clone();
    clone->getRobotNodeSet("Arm")->setJointValues(config);
    return clone->getRobotNode("TCP")->getGlobalPose().block<3, 1>(0, 3).cast<double>();
}

} // namespace

TEST(RrtWorkspaceVisualization, TheManualsCallsDrawTreesPathAndConfigurationAtTheTcp)
{
    simox::test::PlannedArm planned = simox::test::planDemoArm();
    RobotPtr robot = planned.robot;
    const Eigen::VectorXd before = robot->data().q;

    Saba::RrtWorkspaceVisualization w(robot, planned.cspace, "TCP");
    ASSERT_TRUE(w.addTree(planned.tree));
    ASSERT_TRUE(w.addTree(planned.tree2, Saba::RrtWorkspaceVisualization::eBlue));
    ASSERT_TRUE(w.addCSpacePath(planned.solution));
    ASSERT_TRUE(w.addConfiguration(planned.start, Saba::RrtWorkspaceVisualization::eGreen, 3.0f));
    EXPECT_EQ(robot->data().q, before); // the robot's joints untouched (Simox set them)

    const simox::visualization::DrawList& list = w.getDrawList();
    const std::size_t n1 = planned.tree->getNrOfNodes(), n2 = planned.tree2->getNrOfNodes();
    const std::size_t pathPoints = planned.solution->getNrOfPoints();
    EXPECT_GT(n1 + n2, 2u) << "the obstacle should make the planner grow trees";
    EXPECT_GT(pathPoints, 2u);
    // Spheres: every tree node, every path configuration, the start marker.
    ASSERT_EQ(list.points.size(), n1 + n2 + pathPoints + 1);
    // The first tree: its nodes at the TCP in order, red; segments = nodes - roots.
    for (std::size_t i = 0; i < n1; ++i)
    {
        EXPECT_LT((list.points[i].position - tcpOf(robot, planned.tree->getNode(static_cast<unsigned>(i)).configuration)).norm(), 1e-2)
            << "tree node " << i;
        EXPECT_FLOAT_EQ(list.points[i].color.r, 1.0f);
        EXPECT_DOUBLE_EQ(list.points[i].radius, 15.0);
    }
    std::size_t roots1 = 0;
    for (const Saba::CSpaceNode& node : planned.tree->getNodes())
        roots1 += node.parentID < 0 ? 1 : 0;
    std::size_t lineIndex = 0;
    if (n1 > roots1)
    {
        EXPECT_FALSE(list.lines[0].strip);
        EXPECT_EQ(list.lines[0].points.size(), 2 * (n1 - roots1));
        ++lineIndex;
    }
    if (n2 > 1)
        ++lineIndex;
    // The path's trace: a strip from the start's TCP to the goal's, densified.
    ASSERT_EQ(list.lines.size(), lineIndex + 1);
    const simox::visualization::LineItem& trace = list.lines.back();
    EXPECT_TRUE(trace.strip);
    EXPECT_GE(trace.points.size(), pathPoints);
    EXPECT_LT((trace.points.front() - tcpOf(robot, planned.start)).norm(), 1e-2);
    EXPECT_LT((trace.points.back() - tcpOf(robot, planned.goal)).norm(), 1e-2);
    // The start marker: green, 3 x the path's node size.
    const simox::visualization::PointItem& marker = list.points.back();
    EXPECT_LT((marker.position - tcpOf(robot, planned.start)).norm(), 1e-2);
    EXPECT_FLOAT_EQ(marker.color.g, 1.0f);
    EXPECT_DOUBLE_EQ(marker.radius, 45.0);

    const unsigned long revision = w.getRevision();
    w.reset();
    EXPECT_TRUE(w.getDrawList().empty());
    EXPECT_NE(w.getRevision(), revision);
}

TEST(RrtWorkspaceVisualization, WrongSizesAndAnUnknownTcpAddNothing)
{
    RobotPtr robot = RobotIO::loadRobot(simox::test::projectFile("robots/demo_arm/demo_arm.xml"));
    Saba::RrtWorkspaceVisualization w(robot, robot->getRobotNodeSet("Arm"), "TCP");
    EXPECT_FALSE(w.addConfiguration(Eigen::VectorXf::Zero(3)));
    EXPECT_FALSE(w.addCSpacePath(nullptr));
    EXPECT_FALSE(w.addTree(nullptr));
    EXPECT_TRUE(w.getDrawList().empty());
    w.setCustomColor(0.2f, 0.4f, 0.6f);
    EXPECT_TRUE(w.addConfiguration(Eigen::VectorXf::Zero(7), Saba::RrtWorkspaceVisualization::eCustom));
    ASSERT_EQ(w.getDrawList().points.size(), 1u);
    EXPECT_FLOAT_EQ(w.getDrawList().points[0].color.b, 0.6f);

    w.setTCPName("NoSuchNode");
    EXPECT_FALSE(w.addConfiguration(Eigen::VectorXf::Zero(7)));
    EXPECT_EQ(w.getDrawList().points.size(), 1u);
    EXPECT_THROW(Saba::RrtWorkspaceVisualization(nullptr, robot->getRobotNodeSet("Arm"), "TCP"),
                 VirtualRobot::VirtualRobotException);
}
