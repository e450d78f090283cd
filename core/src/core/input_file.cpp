#include <simox/core/input_file.hpp>

namespace simox
{

std::string whyNotARegularFile(const std::filesystem::path& path)
{
    namespace fs = std::filesystem;
    std::error_code error;
    const fs::file_status status = fs::status(path, error);
    switch (status.type())
    {
    case fs::file_type::regular:
        return {};
    case fs::file_type::not_found:
        return "no such file";
    case fs::file_type::directory:
        return "is a folder, not a file";
    case fs::file_type::fifo:
        return "is a FIFO (named pipe), not a regular file";
    case fs::file_type::character:
    case fs::file_type::block:
        return "is a device, not a regular file";
    case fs::file_type::socket:
        return "is a socket, not a regular file";
    default:
        break;
    }
    return error ? "cannot be examined (" + error.message() + ")" : "is not a regular file";
}

} // namespace simox
