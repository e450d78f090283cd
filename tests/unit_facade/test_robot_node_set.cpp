#include "facade_models.hpp"

#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <gtest/gtest.h>

using namespace VirtualRobot;

TEST(FacadeRobotNodeSet, SetGetRoundTrip)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotNodeSetPtr arm = robot->getRobotNodeSet("Arm");
    ASSERT_TRUE(arm);
    EXPECT_EQ(arm->getSize(), 2u);
    EXPECT_EQ(arm->getTCP()->getName(), "TCP");
    EXPECT_EQ(arm->getTcp(), arm->getTCP());
    EXPECT_EQ(arm->getKinematicRoot()->getName(), "Base");
    EXPECT_EQ(arm->getNode(1)->getName(), "Joint2");
    EXPECT_TRUE(arm->isKinematicChain());
    EXPECT_TRUE(arm->hasRobotNode("Joint1"));
    EXPECT_FALSE(arm->hasRobotNode(robot->getRobotNode("TCP")));

    arm->setJointValues(std::vector<float>{0.5f, -0.25f});
    EXPECT_EQ(arm->getJointValues(), (std::vector<float>{0.5f, -0.25f}));
    Eigen::VectorXf q;
    arm->getJointValues(q);
    EXPECT_TRUE(q.isApprox(Eigen::Vector2f(0.5f, -0.25f)));
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint2")->getJointValue(), -0.25f);

    arm->setJointValues(Eigen::Vector2f(static_cast<float>(M_PI_2), 0.0f));
    const Eigen::Matrix4f tcp = arm->getTCP()->getGlobalPose();
    EXPECT_NEAR(tcp(0, 3), 0.0f, 1e-3f);
    EXPECT_NEAR(tcp(1, 3), 300.0f, 1e-3f);

    Eigen::VectorXf lo, hi;
    arm->getJointLimits(lo, hi);
    EXPECT_FLOAT_EQ(lo[1], -2.0f);
    EXPECT_FLOAT_EQ(hi[1], 2.0f);
    EXPECT_FALSE(arm->checkJointLimits(std::vector<float>{0.0f, 3.0f}));
    EXPECT_FLOAT_EQ(arm->getMass(), 3.0f);
}

TEST(FacadeRobotNodeSet, SizeMismatchNamesBothCounts)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotNodeSetPtr arm = robot->getRobotNodeSet("Arm");
    try
    {
        arm->setJointValues(std::vector<float>{1.0f, 2.0f, 3.0f});
        FAIL() << "no exception";
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_NE(std::string(e.what()).find("expected 2 values, got 3"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(arm->setJointValues(Eigen::VectorXf(1)), VirtualRobotException);
    EXPECT_THROW(arm->getNode(2), VirtualRobotException);
    EXPECT_EQ(robot->getRobotNodeSet("nope"), nullptr);
}

TEST(FacadeRobotNodeSet, ConfigsAndRuntimeSets)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotNodeSetPtr arm = robot->getRobotNodeSet("Arm");
    arm->setJointValues(std::vector<float>{0.1f, 0.2f});
    auto config = std::make_shared<RobotConfig>(robot, "c");
    arm->getJointValues(config);
    EXPECT_FLOAT_EQ(config->getConfig("Joint2"), 0.2f);
    arm->setJointValues(std::vector<float>{0.0f, 0.0f});
    arm->setJointValues(config);
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint1")->getJointValue(), 0.1f);

    // A set the robot does not own keeps the robot alive.
    std::weak_ptr<Robot> weak = robot;
    RobotNodeSetPtr free = RobotNodeSet::createRobotNodeSet(robot, "Free", {"Joint2", "Finger"});
    EXPECT_EQ(free->getTCP()->getName(), "Finger");
    EXPECT_FALSE(robot->hasRobotNodeSet("Free"));
    RobotNodeSetPtr registered =
        RobotNodeSet::createRobotNodeSet(robot, "Registered", {"Joint1"}, "Base", "TCP", true);
    EXPECT_EQ(robot->getRobotNodeSet("Registered"), registered);
    EXPECT_THROW(RobotNodeSet::createRobotNodeSet(robot, "Bad", {"Nope"}), VirtualRobotException);

    SceneObjectSetPtr objects = robot->getSceneObjectSet("Arm");
    ASSERT_TRUE(objects);
    EXPECT_EQ(objects->getSize(), 2u);
    EXPECT_TRUE(objects->hasSceneObject("Joint2"));

    robot.reset();
    arm.reset();
    registered.reset();
    objects.reset();
    ASSERT_FALSE(weak.expired());
    free->setJointValues(std::vector<float>{0.3f, 0.4f});
    EXPECT_FLOAT_EQ(free->getNode(1)->getJointValue(), 0.4f);
    free.reset();
    EXPECT_TRUE(weak.expired());
}
