#include <simox/core/exception.hpp>

namespace simox
{
namespace
{
std::string withLocation(const std::string& file, int line, const std::string& message)
{
    if (file.empty())
        return message;
    return file + ":" + std::to_string(line) + ": " + message;
}
} // namespace

Exception::Exception(const std::string& message) : std::runtime_error(message), message_(message) {}

Exception::Exception(std::string file, int line, const std::string& message)
    : std::runtime_error(withLocation(file, line, message)), file_(std::move(file)), line_(line),
      message_(message)
{
}

} // namespace simox
