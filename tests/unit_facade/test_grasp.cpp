#include "facade_models.hpp"

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <gtest/gtest.h>

using namespace VirtualRobot;

namespace
{

Eigen::Matrix4f pose(const Eigen::Vector3f& t, float yaw)
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 3>(0, 0) = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()).toRotationMatrix();
    m.block<3, 1>(0, 3) = t;
    return m;
}

} // namespace

TEST(FacadeGrasp, PoseFormulas)
{
    // Object 50 mm along the TCP's x axis, rotated 90° about z.
    const Eigen::Matrix4f T = pose({50, 0, 0}, static_cast<float>(M_PI_2));
    Grasp g("g1", "TwoLink", "Hand", T, "manual", 0.8f, "half");

    // Object at (1000, 0, 0), unrotated: TCP = G_obj * T^-1.
    // T^-1 = [Rz(-90), -Rz(-90)*(50,0,0)] = [Rz(-90), (0,50,0)].
    const Eigen::Matrix4f tcp = g.getTcpPoseGlobal(pose({1000, 0, 0}, 0.0f));
    EXPECT_TRUE(tcp.isApprox(pose({1000, 50, 0}, -static_cast<float>(M_PI_2)), 1e-5f)) << tcp;
    // And back: G_tcp * T is the object pose.
    EXPECT_TRUE(g.getObjectTargetPoseGlobal(tcp).isApprox(pose({1000, 0, 0}, 0.0f), 1e-5f));

    // With the robot: TCP of the two-link arm at q = 0 is (300, 0, 100), unrotated.
    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    const Eigen::Matrix4f object = g.getTargetPoseGlobal(robot);
    EXPECT_TRUE(object.isApprox(pose({350, 0, 100}, static_cast<float>(M_PI_2)), 1e-5f)) << object;

    Grasp other("g2", "OtherRobot", "Hand", T);
    EXPECT_THROW(other.getTargetPoseGlobal(robot), VirtualRobotException);
    Grasp noEef("g3", "TwoLink", "NoHand", T);
    EXPECT_THROW(noEef.getTargetPoseGlobal(robot), VirtualRobotException);
}

TEST(FacadeGrasp, AccessorsCloneAndXml)
{
    Grasp g("g1", "TwoLink", "Hand", pose({1, 2, 3}, 0.0f), "manual", 0.5f, "half");
    g.setConfiguration({{"Finger", 0.25f}});
    GraspPtr c = g.clone();
    EXPECT_EQ(c->getName(), "g1");
    EXPECT_EQ(c->getPreshapeName(), "half");
    EXPECT_EQ(c->getCreationMethod(), "manual");
    EXPECT_FLOAT_EQ(c->getQuality(), 0.5f);
    EXPECT_EQ(c->getConfiguration().at("Finger"), 0.25f);
    const std::string xml = g.toXML(1);
    EXPECT_NE(xml.find("\t<Grasp name='g1' quality='0.5' Creation='manual' Preshape='half'>"),
              std::string::npos)
        << xml;
    EXPECT_NE(xml.find("<row1 c1='1' c2='0' c3='0' c4='1'/>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<row3 c1='0' c2='0' c3='1' c4='3'/>"), std::string::npos) << xml;
    EXPECT_NE(xml.find("<Node name='Finger' unit='radian' value='0.25'/>"), std::string::npos)
        << xml;
}

TEST(FacadeGraspSet, LookupsAndErrors)
{
    auto set = std::make_shared<GraspSet>("set", "TwoLink", "Hand");
    auto g1 = std::make_shared<Grasp>("a", "TwoLink", "Hand", Eigen::Matrix4f::Identity());
    auto g2 = std::make_shared<Grasp>("b", "TwoLink", "Hand", Eigen::Matrix4f::Identity());
    set->addGrasp(g1);
    set->addGrasp(g2);
    EXPECT_EQ(set->getSize(), 2u);
    EXPECT_EQ(set->getGrasp(0), g1);
    EXPECT_EQ(set->getGrasp("b"), g2);
    EXPECT_EQ(set->getGrasp("c"), nullptr);
    EXPECT_THROW(set->getGrasp(2), VirtualRobotException);
    EXPECT_THROW(
        set->addGrasp(std::make_shared<Grasp>("a", "TwoLink", "Hand", Eigen::Matrix4f::Identity())),
        VirtualRobotException);
    EXPECT_THROW(
        set->addGrasp(std::make_shared<Grasp>("x", "Other", "Hand", Eigen::Matrix4f::Identity())),
        VirtualRobotException);
    GraspSetPtr copy = set->clone();
    EXPECT_NE(copy->getGrasp(0), g1);
    EXPECT_TRUE(set->removeGrasp(g1));
    EXPECT_EQ(set->getSize(), 1u);
    EXPECT_EQ(copy->getSize(), 2u);
    EXPECT_NE(copy->toXML().find("<GraspSet name='set' RobotType='TwoLink' EndEffector='Hand'>"),
              std::string::npos);

    ManipulationObject object("cup");
    object.addGraspSet(copy);
    object.addGraspSet(std::make_shared<GraspSet>("other", "OtherRobot", "Gripper"));
    EXPECT_EQ(object.getGraspSet("TwoLink", "Hand"), copy);
    EXPECT_EQ(object.getGraspSet("TwoLink", "Gripper"), nullptr);
    EXPECT_EQ(object.getGrasp("b")->getName(), "b");
    EXPECT_EQ(object.getGrasp("zzz"), nullptr);
    EXPECT_THROW(object.addGraspSet(copy), VirtualRobotException);
    EXPECT_THROW(object.addGraspSet(std::make_shared<GraspSet>("set", "TwoLink", "Hand")),
                 VirtualRobotException);

    RobotPtr robot = Robot::create(facade_test::twoLinkArm());
    EXPECT_EQ(object.getGraspSet(robot->getEndEffector("Hand")), copy);
    ManipulationObjectPtr objectCopy = object.clone("cup2");
    EXPECT_EQ(objectCopy->getName(), "cup2");
    EXPECT_EQ(objectCopy->getGraspSets().size(), 2u);
    EXPECT_NE(objectCopy->getGraspSet("set"), copy);
}
