#pragma once
// SimDynamics' pointer aliases.

#include <memory>

namespace SimDynamics
{
class DynamicsWorld;
class DynamicsRobot;
class DynamicsObject;
using DynamicsWorldPtr = std::shared_ptr<DynamicsWorld>;
using DynamicsRobotPtr = std::shared_ptr<DynamicsRobot>;
using DynamicsObjectPtr = std::shared_ptr<DynamicsObject>;
} // namespace SimDynamics
