#pragma once

#include <simox/core/export.hpp>

#include <stdexcept>
#include <string>

namespace VirtualRobot
{

/// The one exception type the library throws for bad input and misuse.
///
/// When the error comes from a file, what() reads `FILE:LINE: message` and file()/line()
/// return the location on their own, so tools can point at it.
class SIMOX_CORE_EXPORT VirtualRobotException : public std::runtime_error
{
public:
    explicit VirtualRobotException(const std::string& message);
    VirtualRobotException(std::string file, int line, const std::string& message);

    /// The file the error was found in, or "" when it did not come from a file.
    const std::string& file() const noexcept { return file_; }
    /// 1-based line in file(), or 0 when unknown.
    int line() const noexcept { return line_; }
    /// The message without the location prefix.
    const std::string& message() const noexcept { return message_; }

private:
    std::string file_;
    int line_ = 0;
    std::string message_;
};

} // namespace VirtualRobot

namespace simox
{
using Exception = VirtualRobot::VirtualRobotException;
} // namespace simox

/// Throws a VirtualRobotException when `condition` is false.
#define THROW_VR_EXCEPTION_IF(condition, message)                                                  \
    do                                                                                             \
    {                                                                                              \
        if (condition)                                                                             \
            throw ::VirtualRobot::VirtualRobotException(message);                                  \
    } while (false)
