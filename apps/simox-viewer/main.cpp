// simox-viewer: robots, objects and scenes in an OpenSceneGraph view (the manual's RobotViewer,
// RobotViewerOSG and SceneViewer). See docs/viewer.md.

#include "loaded_model.hpp"
#include "main_window.hpp"
#include "screenshot_run.hpp"
#include "viewer_options.hpp"

#include <VirtualRobot/RuntimeEnvironment.h>
#include <simox/visualization/headless_display.hpp>

#include <QApplication>
#include <QMessageBox>
#include <QSurfaceFormat>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>

namespace
{

/// Qt talks to X unless QT_QPA_PLATFORM says otherwise (offscreen, wayland, ...).
bool usesX11()
{
    const char* platform = std::getenv("QT_QPA_PLATFORM");
    return !platform || std::string(platform).empty() || std::string(platform) == "xcb";
}

bool hasDisplay()
{
    const char* display = std::getenv("DISPLAY");
    return (display && simox::visualization::HeadlessDisplay::isReachable(display)) ||
           std::getenv("WAYLAND_DISPLAY");
}

} // namespace

int main(int argc, char** argv)
{
    using namespace simox::viewer;
    ViewerOptions options;
    try
    {
        options = parseViewerOptions(std::vector<std::string>(argv + 1, argv + argc));
    }
    catch (const UsageError& e)
    {
        std::cerr << "simox-viewer: " << e.what() << "\n" << viewerUsage();
        return 2;
    }
    if (options.help)
    {
        std::cout << viewerUsage();
        return 0;
    }
    for (const auto& dir : options.dataPaths)
        VirtualRobot::RuntimeEnvironment::addDataPath(dir);

    // Qt needs its display before QApplication exists; --screenshot brings its own when none.
    std::shared_ptr<simox::visualization::HeadlessDisplay> headless;
    if (usesX11())
    {
        try
        {
            if (options.screenshot)
                headless = simox::visualization::HeadlessDisplay::acquire();
            else if (!hasDisplay())
            {
                std::cerr << "simox-viewer: no display to open a window on ($DISPLAY is unset or "
                             "not answering); "
                             "use --screenshot OUT.png for a picture without one\n";
                return 1;
            }
        }
        catch (const std::exception& e)
        {
            std::cerr << "simox-viewer: " << e.what() << "\n";
            return 1;
        }
    }

    QSurfaceFormat format = QSurfaceFormat::defaultFormat();
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    if (!options.screenshot)
        format.setSamples(4);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication application(argc, argv);
    QApplication::setApplicationName("simox-viewer");

    MainWindow window(options.settings);
    if (options.screenshot)
    {
        try
        {
            runScreenshot(window, options);
            std::cout << "wrote " << *options.screenshot << " (" << options.width << " x "
                      << options.height << ")\n";
            return 0;
        }
        catch (const std::exception& e)
        {
            std::cerr << "simox-viewer: " << e.what() << "\n";
            return 1;
        }
    }

    window.show();
    if (!options.file.empty())
    {
        try
        {
            window.openFile(options.file);
            for (const auto& [node, value] : options.jointValues)
                window.model()->setJointValue(node, value);
            window.refreshScene();
        }
        catch (const std::exception& e)
        {
            std::cerr << "simox-viewer: " << e.what() << "\n";
            QMessageBox::warning(&window, "Cannot open", QString::fromStdString(e.what()));
        }
    }
    return QApplication::exec();
}
