#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/Nodes/RobotNode.h>

namespace VirtualRobot
{

/// A node whose joint has several values: planar, spherical or free (URDF floating, MJCF ball and
/// free joints; Simox itself had none). Its values are set through the engine's
/// simox::model::setJointConfiguration; the scalar setJointValue refuses them.
class SIMOX_FACADE_EXPORT RobotNodeMultiDof : public RobotNode
{
  private:
    friend class Robot;
    using RobotNode::RobotNode;
};

} // namespace VirtualRobot
