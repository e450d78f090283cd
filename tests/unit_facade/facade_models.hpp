#pragma once
// Small robot models built in code for the facade tests (no XML).

#include <cmath>
#include <memory>
#include <simox/model/robot_model.hpp>
#include <string>
#include <vector>

namespace facade_test
{

using Builder = simox::model::RobotModelBuilder;

inline Builder::NodeEntry node(const std::string& name, const Eigen::Vector3d& offset,
                               simox::model::JointType type,
                               const std::vector<std::string>& children,
                               Eigen::Vector3d axis = Eigen::Vector3d::UnitZ())
{
    Builder::NodeEntry e;
    e.node.name = name;
    e.node.localTransform = simox::math::translation(offset);
    e.node.joint.type = type;
    e.node.joint.axis = axis;
    e.childNames = children;
    return e;
}

/// Base (fixed) -> Joint1 (rev z, +100 z) -> Joint2 (rev z, +200 x) -> TCP (fixed, +100 x)
///   -> Finger (rev y, [0, 1.5]) and Slider (prismatic x, [0, 50] mm) under TCP.
/// Joint1: 2 kg, CoM (100,0,0); Joint2: 1 kg, CoM (50,0,0).
/// Node set "Arm" = Joint1, Joint2 (tcp TCP); end effector "Hand" (base Joint2, tcp TCP) with
/// actor "Finger" and preshape "half" (Finger = 0.75).
inline std::shared_ptr<const simox::model::RobotModel> twoLinkArm()
{
    using simox::model::JointType;
    Builder b("TwoLink", "MyArm", "Base");
    b.addNode(node("Base", Eigen::Vector3d::Zero(), JointType::Fixed, {"Joint1"}));
    auto j1 = node("Joint1", {0, 0, 100}, JointType::Revolute, {"Joint2"});
    j1.node.physics.massKg = 2.0;
    j1.node.physics.comLocation = simox::model::Physics::CoMLocation::Custom;
    j1.node.physics.localCoM = Eigen::Vector3d(100, 0, 0);
    b.addNode(j1);
    auto j2 = node("Joint2", {200, 0, 0}, JointType::Revolute, {"TCP"});
    j2.node.joint.limits = {-2.0, 2.0, false};
    j2.node.physics.massKg = 1.0;
    j2.node.physics.comLocation = simox::model::Physics::CoMLocation::Custom;
    j2.node.physics.localCoM = Eigen::Vector3d(50, 0, 0);
    b.addNode(j2);
    b.addNode(node("TCP", {100, 0, 0}, JointType::Fixed, {"Finger", "Slider"}));
    auto finger = node("Finger", {10, 0, 0}, JointType::Revolute, {}, Eigen::Vector3d::UnitY());
    finger.node.joint.limits = {0.0, 1.5, false};
    b.addNode(finger);
    auto slider = node("Slider", {0, 0, 0}, JointType::Prismatic, {}, Eigen::Vector3d::UnitX());
    slider.node.joint.limits = {0.0, 50.0, false};
    b.addNode(slider);

    Builder::NodeSetEntry arm;
    arm.name = "Arm";
    arm.nodeNames = {"Joint1", "Joint2"};
    arm.tcp = "TCP";
    b.addNodeSet(arm);

    Builder::EndEffectorEntry hand;
    hand.name = "Hand";
    hand.base = "Joint2";
    hand.tcp = "TCP";
    hand.actors = {{"Finger", {{"Finger", 1.0, simox::model::ConsiderAll}}}};
    simox::model::ConfigurationSpec half;
    half.name = "half";
    half.values = {{"Finger", 0.75}};
    hand.preshapes = {half};
    b.addEndEffector(hand);

    Builder::SensorEntry camera;
    camera.sensor.name = "Eye";
    camera.sensor.type = simox::model::SensorSpec::Type::Camera;
    camera.sensor.localTransform = simox::math::translation({0, 0, 5});
    camera.nodeName = "TCP";
    b.addSensor(camera);
    return b.build();
}

} // namespace facade_test
