#pragma once
// What kind of Simox file a path holds, and the data-path option of the model commands.

#include "command_line.hpp"

#include <string>
#include <vector>

namespace simox::tool
{

enum class ModelFileKind
{
    Robot,
    ManipulationObject,
    Obstacle,
    Scene
};

/// Reads the file's first matching top-level element (Robot/Model, ManipulationObject,
/// Obstacle, Scene); throws a VirtualRobotException naming the file otherwise.
ModelFileKind detectModelFileKind(const std::string& file);

/// Removes every `--data-path DIR` (or --data-path=DIR) from `rest` and adds DIR to the
/// RuntimeEnvironment's data paths, and every `--package NAME=DIR` to its package paths (a
/// missing folder is a UsageError).
void takeDataPaths(std::vector<std::string>& rest);

} // namespace simox::tool
