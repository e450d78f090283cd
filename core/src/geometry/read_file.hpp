#pragma once
// Whole-file reading for the built-in loaders. Internal.

#include <simox/core/exception.hpp>
#include <simox/core/input_file.hpp>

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
    if (const std::string why = whyNotARegularFile(path); !why.empty())
        throw simox::Exception(path.string() + ": " + why);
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
