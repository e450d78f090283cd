#include "facade_models.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <gtest/gtest.h>

using namespace VirtualRobot;

TEST(FacadeTrajectory, SizeChecksLengthAndXml)
{
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    auto trajectory = std::make_shared<Trajectory>(robot->getRobotNodeSet("Arm"), "path");
    EXPECT_EQ(trajectory->getDimension(), 2u);
    trajectory->addPoint(Eigen::Vector2f(0, 0));
    trajectory->addPoint(Eigen::Vector2f(3, 4));
    EXPECT_THROW(trajectory->addPoint(Eigen::Vector3f(1, 2, 3)), VirtualRobotException);
    EXPECT_EQ(trajectory->getNumberOfPoints(), 2u);
    EXPECT_FLOAT_EQ(trajectory->getLength(), 5.0f);
    EXPECT_THROW(trajectory->getPoint(2), VirtualRobotException);
    EXPECT_EQ(trajectory->getRobotName(), "MyArm");
    trajectory->apply(1);
    EXPECT_FLOAT_EQ(robot->getRobotNode("Joint2")->getJointValue(), 2.0f); // clamped to the limit
    const std::string xml = trajectory->toXML();
    EXPECT_NE(xml.find("<Trajectory Robot='TwoLink' RobotNodeSet='Arm' name='path' dim='2'>"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<c value='4'/>"), std::string::npos);
    trajectory->reset();
    EXPECT_EQ(trajectory->getNumberOfPoints(), 0u);
}

TEST(FacadeScene, Lookups)
{
    Scene scene("kitchen");
    EXPECT_EQ(scene.getName(), "kitchen");
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    scene.addRobot(robot);
    EXPECT_EQ(scene.getRobot("MyArm"), robot);
    EXPECT_EQ(scene.getRobot("TwoLink"), robot); // by type
    EXPECT_EQ(scene.getRobot("nobody"), nullptr);

    RobotConfigPtr home = robot->getConfig();
    home->setName("home");
    scene.addRobotConfig(robot, home);
    auto other = std::make_shared<RobotConfig>(robot, "up");
    other->setConfig("Joint1", 1.0f);
    scene.addRobotConfig(robot, other);
    EXPECT_EQ(scene.getRobotConfigs(robot).size(), 2u);
    EXPECT_EQ(scene.getRobotConfig("MyArm", "up"), other);
    EXPECT_EQ(scene.getRobotConfig("MyArm", "down"), nullptr);

    ObstaclePtr table = Obstacle::createBox(1000, 20, 600, {}, "table");
    scene.addObstacle(table);
    auto cup = std::make_shared<ManipulationObject>("cup");
    scene.addManipulationObject(cup);
    EXPECT_EQ(scene.getObstacle("table"), table);
    EXPECT_EQ(scene.getManipulationObject("cup"), cup);
    EXPECT_EQ(scene.getManipulationObjects().size(), 1u);
    EXPECT_EQ(scene.getObstacles().size(), 1u);

    auto set = std::make_shared<SceneObjectSet>("all");
    set->addSceneObject(table);
    set->addSceneObject(cup);
    scene.addSceneObjectSet(set);
    EXPECT_EQ(scene.getSceneObjectSet("all"), set);
    EXPECT_EQ(scene.getSceneObjectSets().size(), 1u);

    auto trajectory = std::make_shared<Trajectory>(robot->getRobotNodeSet("Arm"), "t");
    scene.addTrajectory(trajectory);
    EXPECT_EQ(scene.getTrajectory("t"), trajectory);
    EXPECT_EQ(scene.getTrajectories("MyArm").size(), 1u);
    EXPECT_NE(scene.toString().find("trajectory <t>"), std::string::npos);
}
