#pragma once

#include <simox/core/exception.hpp>

namespace VirtualRobot
{

/// The manual's name for the library's exception type (simox::Exception).
using VirtualRobotException = simox::Exception;

} // namespace VirtualRobot

/// The manual's name for SIMOX_THROW_IF.
#define THROW_VR_EXCEPTION_IF(condition, message) SIMOX_THROW_IF(condition, message)
