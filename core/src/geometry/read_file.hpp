#pragma once
// Whole-file reading for the built-in loaders. Internal.

#include <VirtualRobot/VirtualRobotException.h>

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
        throw VirtualRobot::VirtualRobotException(path.string() + ": cannot open the file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad())
        throw VirtualRobot::VirtualRobotException(path.string() + ": read error");
    return buffer.str();
}

} // namespace simox::geometry::detail
