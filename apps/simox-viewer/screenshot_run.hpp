#pragma once
// --screenshot: load, render one frame to a PNG, quit.

#include "viewer_options.hpp"

namespace simox::viewer
{

class MainWindow;

/// Opens options.file in `window`, applies --set, shows the window with a width x height 3D
/// view, renders one frame and writes it to *options.screenshot. Throws VirtualRobotException
/// (or UsageError) with the reason on any failure. Needs a QApplication.
void runScreenshot(MainWindow& window, const ViewerOptions& options);

} // namespace simox::viewer
