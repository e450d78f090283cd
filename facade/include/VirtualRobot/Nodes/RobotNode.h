#pragma once

#include <Eigen/Core>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <simox/model/node.hpp>
#include <simox/model/types.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// One frame of a robot (a joint and/or a body), a view of node `getIndex()` of the robot's
/// model. Its pose and joint value live in the robot's joint state. Owned by the Robot; a
/// RobotNodePtr keeps the robot alive.
class SIMOX_FACADE_EXPORT RobotNode : public SceneObject
{
  public:
    ~RobotNode() override;

    RobotPtr getRobot() const;
    simox::model::NodeIndex getIndex() const { return index_; }
    /// The engine's description of this node.
    const simox::model::Node& getModelNode() const;

    /// Radians (revolute) or millimetres (prismatic); 0 for fixed nodes.
    float getJointValue() const;
    /// Sets the joint (clamped or wrapped to the limits unless the robot disables that,
    /// propagated to coupled joints) and updates the poses of the subtree.
    void setJointValue(float value);

    Eigen::Matrix4f getGlobalPose() const override;
    /// Robot nodes move with their joints: throws VirtualRobotException (use setJointValue, or
    /// Robot::setGlobalPoseForRobotNode).
    void setGlobalPose(const Eigen::Matrix4f& pose) override;
    /// The pose relative to the robot's base frame.
    Eigen::Matrix4f getPoseInRootFrame() const;
    Eigen::Vector3f getPositionInRootFrame() const;
    /// The fixed transform from the parent's frame (before this node's joint motion).
    Eigen::Matrix4f getLocalTransformation() const;

    float getJointLimitLo() const;
    float getJointLimitHi() const;
    /// Replaces the limits (the robot's model is copied on write; clones keep the old limits).
    void setJointLimits(float lo, float hi);
    bool isLimitless() const;
    void setLimitless(bool limitless);
    /// True when `value` lies within the limits (always true for limitless joints).
    bool checkJointLimits(float value) const;
    /// Clamps `value` into the limits (wraps it for limitless joints).
    void respectJointLimits(float& value) const;
    float getJointValueOffset() const;
    float getMaxVelocity() const;
    float getMaxAcceleration() const;
    float getMaxTorque() const;

    bool isTranslationalJoint() const;
    bool isRotationalJoint() const;
    bool isJoint() const { return isTranslationalJoint() || isRotationalJoint(); }

    /// Null for the root node.
    RobotNodePtr getParent() const;
    std::vector<RobotNodePtr> getChildren() const;
    /// All nodes below this one (preorder), without this node.
    std::vector<RobotNodePtr> getAllChildren() const;
    /// True when `node` is this node or lies below it.
    bool isInSubtree(const RobotNodePtr& node) const;

    std::vector<SensorPtr> getSensors() const;
    SensorPtr getSensor(const std::string& name) const;
    bool hasSensor(const std::string& name) const;

    std::string toString() const override;

    /// getGlobalPose() as the engine keeps it (double precision, no float round trip).
    const simox::Pose& globalPose() const;

  protected:
    RobotNode(Robot& robot, simox::model::NodeIndex index);
    Robot& robot() const { return *robot_; }

  private:
    friend class Robot;
    Robot* robot_;
    simox::model::NodeIndex index_;
};

} // namespace VirtualRobot
