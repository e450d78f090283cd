#pragma once

#include <simox/core/export.hpp>

#include <stdexcept>
#include <string>

namespace simox
{

/// The one exception type the library throws for bad input and misuse (the facade calls it
/// simox::Exception, the manual's name).
///
/// When the error comes from a file, what() reads `FILE:LINE: message` and file()/line()
/// return the location on their own, so tools can point at it.
class SIMOX_CORE_EXPORT Exception : public std::runtime_error
{
  public:
    explicit Exception(const std::string& message);
    Exception(std::string file, int line, const std::string& message);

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

} // namespace simox

/// Throws a simox::Exception with `message` when `condition` holds.
#define SIMOX_THROW_IF(condition, message)                                                         \
    do                                                                                             \
    {                                                                                              \
        if (condition)                                                                             \
            throw ::simox::Exception(message);                                                     \
    } while (false)
