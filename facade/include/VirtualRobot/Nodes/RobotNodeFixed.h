#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/Nodes/RobotNode.h>

namespace VirtualRobot
{

/// A node without a joint: a fixed transform from its parent.
class SIMOX_FACADE_EXPORT RobotNodeFixed : public RobotNode
{
  private:
    friend class Robot;
    using RobotNode::RobotNode;
};

} // namespace VirtualRobot
