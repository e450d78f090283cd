#include "screenshot_run.hpp"

#include "loaded_model.hpp"
#include "main_window.hpp"

#include <simox/core/exception.hpp>
#include <simox/plugins/osg_qt/osg_viewer_widget.hpp>

#include <QApplication>
#include <QElapsedTimer>

namespace simox::viewer
{

void runScreenshot(MainWindow& window, const ViewerOptions& options)
{
    window.openFile(options.file);
    for (const auto& [node, value] : options.jointValues)
        window.model()->setJointValue(node, value);
    window.refreshScene();
    window.setViewSize(options.width, options.height);
    window.show();
    // Wait until the window is mapped and the view has its GL context.
    QElapsedTimer timer;
    timer.start();
    while (!window.view().context() && timer.elapsed() < 10000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    QApplication::processEvents();
    if (window.view().width() != options.width || window.view().height() != options.height)
        throw simox::Exception(
            "simox-viewer: the 3D view is " + std::to_string(window.view().width()) + " x " +
            std::to_string(window.view().height()) + ", not the requested " +
            std::to_string(options.width) + " x " + std::to_string(options.height));
    if (options.camera)
        window.view().setView(options.camera->first, options.camera->second);
    else
        window.frameAll();
    window.saveScreenshot(*options.screenshot);
}

} // namespace simox::viewer
