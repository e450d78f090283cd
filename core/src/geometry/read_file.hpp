#pragma once
// Whole-file reading for the built-in loaders. Internal.

#include <simox/core/exception.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace simox::geometry::detail
{

/// The bytes of a regular file. Anything else (a folder, a FIFO, /dev/zero: a name an OBJ's
/// `mtllib` may give) is refused before it is opened, so that no read blocks or never ends.
inline std::string readWholeFile(const std::filesystem::path& path)
{
    std::error_code error;
    const auto status = std::filesystem::status(path, error);
    if (!std::filesystem::exists(status))
        throw simox::Exception(path.string() + ": no such file");
    if (!std::filesystem::is_regular_file(status))
        throw simox::Exception(path.string() + ": not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw simox::Exception(path.string() + ": cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad())
        throw simox::Exception(path.string() + ": read error");
    return buffer.str();
}

} // namespace simox::geometry::detail
