#include "facade_models.hpp"

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/EndEffector/EndEffectorActor.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <gtest/gtest.h>

using namespace VirtualRobot;

TEST(FacadeRobotConfig, ManualSnippet)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    RobotConfigPtr c = robot->getConfig();
    EXPECT_EQ(c->getNodeNames().size(), 4u); // joints only
    EXPECT_TRUE(c->setConfig("Joint1", 0.5f));
    EXPECT_FALSE(c->setConfig("NoSuchNode", 1.0f));
    EXPECT_FALSE(c->hasConfig("NoSuchNode"));
    EXPECT_TRUE(robot->setConfig(c));
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint1")->getJointValue(), 0.5f);
    EXPECT_FLOAT_EQ(c->getConfig("Joint1"), 0.5f);
    EXPECT_THROW(c->getConfig("TCP"), VirtualRobotException);
    EXPECT_EQ(c->getRobotNodeJointValueMap().count("Joint2"), 1u);

    // Applies to a clone by name, values clamped there.
    RobotPtr copy = robot->clone();
    c->setConfig("Joint2", 9.0f);
    EXPECT_TRUE(c->setJointValues(copy));
    EXPECT_FLOAT_EQ(copy->getRobotNode("Joint2")->getJointValue(), 2.0f);
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint2")->getJointValue(), 0.0f);

    c->setTCP("TCP");
    EXPECT_EQ(c->getTCP()->getName(), "TCP");
    const std::string xml = c->toXML();
    EXPECT_NE(xml.find("<Node name='Joint1' unit='radian' value='0.5'/>"), std::string::npos)
        << xml;

    robot->setJointValues(std::map<std::string, float>{{"Joint1", -0.1f}, {"Slider", 20.0f}});
    EXPECT_FLOAT_EQ(robot->getRobotNode("Slider")->getJointValue(), 20.0f);
    EXPECT_THROW(robot->setJointValues(std::map<std::string, float>{{"Nope", 0.0f}}),
                 VirtualRobotException);
}

TEST(FacadeRobotConfig, DoesNotKeepTheRobotAlive)
{
    RobotConfigPtr c;
    {
        RobotPtr robot = Robot::create(facade_test::twoLinkArm());
        c = robot->getConfig();
    }
    EXPECT_EQ(c->getRobot(), nullptr);
    EXPECT_FALSE(c->setJointValues());
}

TEST(FacadeEndEffector, DefinitionPreshapesAndOpening)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    EndEffectorPtr eef = robot->getEndEffector("Hand");
    ASSERT_TRUE(eef);
    EXPECT_EQ(robot->getEndEffector("Nope"), nullptr);
    EXPECT_EQ(eef->getName(), "Hand");
    EXPECT_EQ(eef->getBase()->getName(), "Joint2");
    EXPECT_EQ(eef->getTcp()->getName(), "TCP");
    EXPECT_EQ(eef->getGCP()->getName(), "TCP"); // defaults to the tcp
    EXPECT_EQ(eef->getRobotType(), "TwoLink");
    EXPECT_EQ(eef->getRobot(), robot);
    ASSERT_EQ(eef->getActors().size(), 1u);
    EndEffectorActorPtr finger = eef->getActors()[0];
    EXPECT_EQ(finger->getName(), "Finger");
    EXPECT_FLOAT_EQ(finger->getDirection(robot->getRobotNode("Finger")), 1.0f);
    EXPECT_TRUE(finger->isColliding(robot->getRobotNode("Finger"), EndEffectorActor::eStatic));

    EXPECT_TRUE(eef->hasPreshape("half"));
    EXPECT_TRUE(eef->setPreshape("half"));
    EXPECT_FLOAT_EQ(robot->getRobotNode("Finger")->getJointValue(), 0.75f);
    EXPECT_FALSE(eef->setPreshape("missing"));
    EXPECT_EQ(eef->getPreshape("missing"), nullptr);
    EXPECT_FLOAT_EQ(eef->getPreshape("half")->getConfig("Finger"), 0.75f);

    eef->openActors();
    EXPECT_FLOAT_EQ(robot->getRobotNode("Finger")->getJointValue(),
                    0.0f); // direction > 0: lower limit

    // Closing on nothing finds no contacts (tests/collision/test_close_actors.cpp tests closing).
    EXPECT_TRUE(eef->closeActors().empty());
    EXPECT_TRUE(eef->closeActors(SceneObjectPtr()).empty());
}
