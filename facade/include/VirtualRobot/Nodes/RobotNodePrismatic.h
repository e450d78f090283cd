#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/Nodes/RobotNode.h>

namespace VirtualRobot
{

/// A node with a translational joint (values in mm).
class SIMOX_FACADE_EXPORT RobotNodePrismatic : public RobotNode
{
  public:
    /// The translation direction in global coordinates, or in `coordSystem`'s frame when given.
    Eigen::Vector3f getJointTranslationDirection(const SceneObjectPtr& coordSystem = {}) const;
    /// The translation direction in the joint's own frame (as written in the model).
    Eigen::Vector3f getJointTranslationDirectionJointCoordSystem() const;

  private:
    friend class Robot;
    using RobotNode::RobotNode;
};

} // namespace VirtualRobot
