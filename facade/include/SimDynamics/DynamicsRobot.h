#pragma once
// A robot simulated by a DynamicsWorld (SimDynamics::DynamicsRobot): its joints as motors under
// position, velocity or torque control; readback of angles, speeds, torques and node poses.

#include <SimDynamics/SimDynamics.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

#include <Eigen/Core>

#include <string>

namespace SimDynamics
{

class SIMOX_FACADE_EXPORT DynamicsRobot
{
  public:
    VirtualRobot::RobotPtr getRobot() const { return robot_; }

    /// Position control towards `jointValue` (rad or mm) with `jointVelocity` as feed-forward.
    void actuateNode(const std::string& node, float jointValue, float jointVelocity = 0.0f);
    /// Velocity control (rad/s or mm/s).
    void actuateNodeVel(const std::string& node, float jointVelocity);
    /// Torque (N m) or force (N) control.
    void actuateNodeTorque(const std::string& node, float torque);
    /// No motor: the joint moves freely within its limits.
    void disableNodeActuation(const std::string& node);
    /// Position control of every joint at its current value (holds the robot where it is).
    void actuateAllAtCurrentValues();

    float getJointAngle(const std::string& node) const;
    float getJointSpeed(const std::string& node) const;
    /// The motor's torque (N m) or force (N) in the last step.
    float getJointTorque(const std::string& node) const;
    /// The simulated global pose of a node (mm).
    Eigen::Matrix4f getNodePose(const std::string& node) const;
    /// Copies the simulated joint values into getRobot().
    void syncRobot();

  private:
    friend class DynamicsWorld;
    DynamicsRobot(VirtualRobot::RobotPtr robot, std::weak_ptr<DynamicsWorld> world)
        : robot_(std::move(robot)), world_(std::move(world))
    {
    }
    int jointOf(const std::string& node) const;
    std::shared_ptr<DynamicsWorld> world() const;

    VirtualRobot::RobotPtr robot_;
    std::weak_ptr<DynamicsWorld> world_;
    std::size_t index_ = 0; ///< in the world's SceneWorld::robots, once added
    bool added_ = false;
};

} // namespace SimDynamics
