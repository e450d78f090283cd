#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/Nodes/RobotNode.h>

namespace VirtualRobot
{

/// A node with a rotational joint.
class SIMOX_FACADE_EXPORT RobotNodeRevolute : public RobotNode
{
  public:
    /// The rotation axis in global coordinates, or in `coordSystem`'s frame when given.
    Eigen::Vector3f getJointRotationAxis(const SceneObjectPtr& coordSystem = {}) const;
    /// The rotation axis in the joint's own frame (as written in the model).
    Eigen::Vector3f getJointRotationAxisInJointCoordSystem() const;

  private:
    friend class Robot;
    using RobotNode::RobotNode;
};

} // namespace VirtualRobot
