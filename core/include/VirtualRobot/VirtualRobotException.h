#pragma once

#include <simox/core/exception.hpp>

namespace VirtualRobot
{

/// The manual's name for the library's exception type (simox::Exception).
using VirtualRobotException = simox::Exception;

} // namespace VirtualRobot

/// Throws a VirtualRobotException with `message` when `condition` holds.
#define THROW_VR_EXCEPTION_IF(condition, message)                                                  \
    do                                                                                             \
    {                                                                                              \
        if (condition)                                                                             \
            throw ::VirtualRobot::VirtualRobotException(message);                                  \
    } while (false)
