#include <simox/plugins/osg_qt/osg_viewer_widget.hpp>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <osgGA/TrackballManipulator>
#include <osgViewer/GraphicsWindow>
#include <osgViewer/Viewer>

#include <algorithm>
#include <cstring>

namespace VirtualRobot
{

namespace
{

int osgButton(Qt::MouseButton button)
{
    switch (button)
    {
    case Qt::LeftButton:
        return 1;
    case Qt::MiddleButton:
        return 2;
    case Qt::RightButton:
        return 3;
    default:
        return 0;
    }
}

/// The OSG key symbol for a Qt key event; 0 when OSG has no use for it.
int osgKey(const QKeyEvent& event)
{
    using Key = osgGA::GUIEventAdapter::KeySymbol;
    switch (event.key())
    {
    case Qt::Key_Escape:
        return Key::KEY_Escape;
    case Qt::Key_Space:
        return Key::KEY_Space;
    case Qt::Key_Left:
        return Key::KEY_Left;
    case Qt::Key_Right:
        return Key::KEY_Right;
    case Qt::Key_Up:
        return Key::KEY_Up;
    case Qt::Key_Down:
        return Key::KEY_Down;
    case Qt::Key_Shift:
        return Key::KEY_Shift_L;
    case Qt::Key_Control:
        return Key::KEY_Control_L;
    case Qt::Key_Alt:
        return Key::KEY_Alt_L;
    default:
        break;
    }
    const QString text = event.text();
    if (text.size() == 1 && text.at(0).unicode() < 128)
        return text.at(0).unicode();
    return 0;
}

} // namespace

OSGViewerWidget::OSGViewerWidget(osg::Node* scene, QWidget* parent) : QOpenGLWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(64, 64);

    window_ =
        new osgViewer::GraphicsWindowEmbedded(0, 0, std::max(width(), 1), std::max(height(), 1));
    viewer_ = new osgViewer::Viewer;
    viewer_->setThreadingModel(osgViewer::ViewerBase::SingleThreaded);
    // Escape closes the application's windows, not the embedded viewer.
    viewer_->setKeyEventSetsDone(0);
    viewer_->setQuitEventSetsDone(false);
    osg::Camera* camera = viewer_->getCamera();
    camera->setGraphicsContext(window_.get());
    camera->setViewport(0, 0, std::max(width(), 1), std::max(height(), 1));
    camera->setClearColor(osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
    manipulator_ = new osgGA::TrackballManipulator;
    // Repaints happen on input only; a thrown (still spinning) view would need a timer.
    manipulator_->setAllowThrow(false);
    viewer_->setCameraManipulator(manipulator_.get());
    updateProjection();
    if (scene)
        viewer_->setSceneData(scene);

    // The manual's call passes an empty frame: fill it.
    if (parent && !parent->layout())
    {
        auto* layout = new QVBoxLayout(parent);
        layout->setContentsMargins(0, 0, 0, 0);
        layout->addWidget(this);
    }
}

OSGViewerWidget::~OSGViewerWidget()
{
    if (!context())
    {
        // Never shown: no GL objects exist, and OSG must not look for a context to free them in.
        viewer_->getCamera()->setGraphicsContext(nullptr);
        viewer_ = nullptr;
        window_ = nullptr;
        return;
    }
    // OSG releases its GL objects (buffers, display lists) in the widget's context.
    makeCurrent();
    viewer_->setSceneData(nullptr);
    viewer_ = nullptr;
    window_ = nullptr;
    doneCurrent();
}

void OSGViewerWidget::setSceneData(osg::Node* scene)
{
    // osgViewer::View::setSceneData sends the trackball home; keep the user's view instead.
    const osg::Vec3d center = manipulator_->getCenter();
    const osg::Quat rotation = manipulator_->getRotation();
    const double distance = manipulator_->getDistance();
    const bool hadScene = viewer_->getSceneData() != nullptr;
    viewer_->setSceneData(scene);
    if (hadScene)
    {
        manipulator_->setCenter(center);
        manipulator_->setRotation(rotation);
        manipulator_->setDistance(distance);
    }
    update();
}

osg::Node* OSGViewerWidget::getSceneData() const
{
    return const_cast<osgViewer::Viewer&>(*viewer_).getSceneData();
}

void OSGViewerWidget::viewAll()
{
    manipulator_->setAutoComputeHomePosition(true);
    viewer_->home();
    update();
}

void OSGViewerWidget::setView(const Eigen::Vector3d& eye, const Eigen::Vector3d& center,
                              const Eigen::Vector3d& up)
{
    manipulator_->setTransformation(osg::Vec3d(eye.x(), eye.y(), eye.z()),
                                    osg::Vec3d(center.x(), center.y(), center.z()),
                                    osg::Vec3d(up.x(), up.y(), up.z()));
    update();
}

void OSGViewerWidget::setVerticalFieldOfView(double degrees)
{
    verticalFieldOfViewDegrees_ = degrees;
    updateProjection();
    update();
}

void OSGViewerWidget::setBackgroundColor(float r, float g, float b, float a)
{
    viewer_->getCamera()->setClearColor(osg::Vec4(r, g, b, a));
    update();
}

QImage OSGViewerWidget::grabFrameImage()
{
    if (!context())
        return QImage();
    return grabFramebuffer();
}

simox::visualization::Image OSGViewerWidget::grabFrame()
{
    return toSimoxImage(grabFrameImage());
}

void OSGViewerWidget::initializeGL()
{
    // Qt's context is current here; OSG's embedded window only records that it is.
    viewer_->realize();
}

void OSGViewerWidget::resizeGL(int width, int height)
{
    const int w = std::max(1, static_cast<int>(width * pixelRatio() + 0.5));
    const int h = std::max(1, static_cast<int>(height * pixelRatio() + 0.5));
    window_->resized(0, 0, w, h);
    window_->getEventQueue()->windowResize(0, 0, w, h);
    viewer_->getCamera()->setViewport(0, 0, w, h);
    updateProjection();
}

void OSGViewerWidget::paintGL()
{
    // QOpenGLWidget draws into its own framebuffer object, not the window's (0).
    window_->setDefaultFboId(defaultFramebufferObject());
    viewer_->frame();
}

void OSGViewerWidget::updateProjection()
{
    const osg::Viewport* viewport = viewer_->getCamera()->getViewport();
    const double aspect =
        viewport && viewport->height() > 0 ? viewport->width() / viewport->height() : 1.0;
    // Near and far are recomputed from the scene's bounds at every cull.
    viewer_->getCamera()->setProjectionMatrixAsPerspective(verticalFieldOfViewDegrees_, aspect, 1.0,
                                                           10000.0);
}

double OSGViewerWidget::pixelRatio() const
{
    return devicePixelRatioF();
}

void OSGViewerWidget::mousePressEvent(QMouseEvent* event)
{
    window_->getEventQueue()->mouseButtonPress(static_cast<float>(event->x() * pixelRatio()),
                                               static_cast<float>(event->y() * pixelRatio()),
                                               osgButton(event->button()));
    update();
}

void OSGViewerWidget::mouseReleaseEvent(QMouseEvent* event)
{
    window_->getEventQueue()->mouseButtonRelease(static_cast<float>(event->x() * pixelRatio()),
                                                 static_cast<float>(event->y() * pixelRatio()),
                                                 osgButton(event->button()));
    update();
}

void OSGViewerWidget::mouseDoubleClickEvent(QMouseEvent* event)
{
    window_->getEventQueue()->mouseDoubleButtonPress(static_cast<float>(event->x() * pixelRatio()),
                                                     static_cast<float>(event->y() * pixelRatio()),
                                                     osgButton(event->button()));
    update();
}

void OSGViewerWidget::mouseMoveEvent(QMouseEvent* event)
{
    window_->getEventQueue()->mouseMotion(static_cast<float>(event->x() * pixelRatio()),
                                          static_cast<float>(event->y() * pixelRatio()));
    update();
}

void OSGViewerWidget::wheelEvent(QWheelEvent* event)
{
    const int delta = event->angleDelta().y();
    if (delta != 0)
    {
        window_->getEventQueue()->mouseScroll(delta > 0 ? osgGA::GUIEventAdapter::SCROLL_UP
                                                        : osgGA::GUIEventAdapter::SCROLL_DOWN);
        update();
    }
    event->accept();
}

void OSGViewerWidget::keyPressEvent(QKeyEvent* event)
{
    if (const int key = osgKey(*event))
    {
        window_->getEventQueue()->keyPress(key);
        update();
    }
    QOpenGLWidget::keyPressEvent(event);
}

void OSGViewerWidget::keyReleaseEvent(QKeyEvent* event)
{
    if (const int key = osgKey(*event))
    {
        window_->getEventQueue()->keyRelease(key);
        update();
    }
    QOpenGLWidget::keyReleaseEvent(event);
}

simox::visualization::Image toSimoxImage(const QImage& image)
{
    if (image.isNull())
        return {};
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888);
    simox::visualization::Image result(rgba.width(), rgba.height());
    const std::size_t rowBytes = static_cast<std::size_t>(rgba.width()) * 4;
    for (int y = 0; y < rgba.height(); ++y)
        std::memcpy(result.pixel(0, y), rgba.constScanLine(y), rowBytes);
    // A screenshot is opaque whatever alpha the framebuffer kept.
    for (std::size_t i = 3; i < result.rgba.size(); i += 4)
        result.rgba[i] = 255;
    return result;
}

} // namespace VirtualRobot
