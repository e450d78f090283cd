#pragma once
// The viewer's command line.

#include "command_line.hpp"
#include "view_settings.hpp"

#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace simox::viewer
{

/// A mistake on the command line (the simox tool's type): main() prints it with the usage and
/// exits with status 2.
using UsageError = tool::UsageError;

struct ViewerOptions
{
    /// The robot, object or scene to open ("" opens nothing).
    std::string file;
    /// --screenshot OUT.png: load, render one frame, write it, quit.
    std::optional<std::string> screenshot;
    int width = 800;
    int height = 600;
    /// --set NODE=VALUE, in order (radians or mm).
    std::vector<std::pair<std::string, float>> jointValues;
    std::vector<std::string> dataPaths;
    /// --camera EYE_X EYE_Y EYE_Z CENTER_X CENTER_Y CENTER_Z (mm, z up); unset: frame everything.
    std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> camera;
    ViewSettings settings;
    bool help = false;
};

/// Parses argv[1..]. Throws UsageError naming the bad argument.
ViewerOptions parseViewerOptions(const std::vector<std::string>& arguments);

/// The --help text.
std::string viewerUsage();

} // namespace simox::viewer
