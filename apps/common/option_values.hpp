#pragma once
// Values of command-line options shared by `simox` commands and `simox-viewer`, so that the
// same option reads and fails the same way everywhere. Numbers: numeric_option.hpp, the one
// parser of every numeric option.

#include "command_line.hpp"

#include <VirtualRobot/SceneObject.h>

#include <string>
#include <utility>

namespace simox::tool
{

/// NODE=VALUE of --set (VALUE in radians or millimetres).
std::pair<std::string, double> parseJointAssignment(const std::string& text);

/// A picture size in pixels for `option`, an integer within [minimum, maximum].
int parsePixelSize(const std::string& option, const std::string& text, int minimum = 1, int maximum = 16384);

/// --mode: full, collision, or colldata / collisiondata (collision meshes as wireframe).
VirtualRobot::SceneObject::VisualizationType parseVisualizationMode(const std::string& text);

} // namespace simox::tool
