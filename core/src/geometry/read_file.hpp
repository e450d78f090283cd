#pragma once
// Whole-file reading for the built-in loaders. Internal.

#include <simox/core/exception.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace simox::geometry::detail
{

inline std::string readWholeFile(const std::filesystem::path& path)
{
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
