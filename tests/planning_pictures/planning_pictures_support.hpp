#pragma once
// A planned BiRrt of the DemoArm's Arm around a box that blocks the straight joint-space motion
// (as the manual's 4.1 does it for ArmarIII), for the pictures' tests.

#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>
#include <MotionPlanning/Planner/BiRrt.h>
#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/XML/RobotIO.h>

#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <string>

namespace simox::test
{

inline std::string projectFile(const std::string& relative) { return (projectDataDir() / relative).string(); }

struct PlannedArm
{
    VirtualRobot::RobotPtr robot;
    Saba::CSpaceSampledPtr cspace;
    Eigen::VectorXf start, goal;
    Saba::CSpacePathPtr solution;
    Saba::CSpaceTreePtr tree, tree2;
};

/// Start: the arm's zero configuration; goal: a fixed bent pose; the obstacle, an 80 mm cube, at
/// the wrist's (Joint6's) position halfway along the straight motion. Seed 1. Fails the calling test (fatal)
/// when the straight line is not blocked or planning fails.
inline PlannedArm planDemoArm()
{
    PlannedArm p;
    p.robot = VirtualRobot::RobotIO::loadRobot(projectFile("robots/demo_arm/demo_arm.xml"));
    VirtualRobot::RobotNodeSetPtr arm = p.robot->getRobotNodeSet("Arm");
    p.start = Eigen::VectorXf::Zero(arm->getSize());
    p.goal = Eigen::VectorXf::Zero(arm->getSize());
    p.goal << 1.2f, 0.9f, 0.0f, 1.2f, 0.0f, 0.6f, 0.0f;
    arm->setJointValues(0.5f * (p.start + p.goal));
    const Eigen::Vector3f halfway = p.robot->getRobotNode("Joint6")->getGlobalPose().block<3, 1>(0, 3);
    arm->setJointValues(p.start);
    VirtualRobot::ObstaclePtr box = VirtualRobot::Obstacle::createBox(80.0f, 80.0f, 80.0f);
    box->setGlobalPose(Eigen::Affine3f(Eigen::Translation3f(halfway)).matrix());

    VirtualRobot::CDManagerPtr cdm(new VirtualRobot::CDManager());
    cdm->addCollisionModel(p.robot->getRobotNodeSet("ArmColModel"));
    cdm->addCollisionModel(box);
    p.cspace.reset(new Saba::CSpaceSampled(p.robot, cdm, arm, 50000, 1));
    p.cspace->setSamplingSize(0.1f);
    p.cspace->setSamplingSizeDCD(0.05f);
    EXPECT_TRUE(p.cspace->isConfigValid(p.start));
    EXPECT_TRUE(p.cspace->isConfigValid(p.goal));
    EXPECT_FALSE(p.cspace->isPathValid(p.start, p.goal)) << "the box should block the straight motion";

    Saba::BiRrtPtr rrt(new Saba::BiRrt(p.cspace));
    EXPECT_TRUE(rrt->setStart(p.start));
    EXPECT_TRUE(rrt->setGoal(p.goal));
    EXPECT_TRUE(rrt->plan(true));
    p.solution = rrt->getSolution();
    p.tree = rrt->getTree();
    p.tree2 = rrt->getTree2();
    return p;
}

} // namespace simox::test
