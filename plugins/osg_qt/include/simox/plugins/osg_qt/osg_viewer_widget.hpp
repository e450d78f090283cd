#pragma once

#include <simox/plugins/osg_qt/export.hpp>
#include <simox/visualization/image.hpp>

#include <Eigen/Core>

#include <QImage>
#include <QOpenGLWidget>

#include <osg/Node>
#include <osg/ref_ptr>

namespace osgViewer
{
class Viewer;
class GraphicsWindowEmbedded;
} // namespace osgViewer
namespace osgGA
{
class TrackballManipulator;
}

namespace VirtualRobot
{

/// An OpenSceneGraph view inside a Qt widget (the manual's osgViewerWidget, RobotViewerOSG).
///
/// A QOpenGLWidget that drives an osgViewer::Viewer through a GraphicsWindowEmbedded: Qt owns
/// the GL context and the window, OSG draws into the widget's framebuffer in paintGL(). Mouse
/// and keys go to a trackball manipulator (left button rotates, middle or left+right pans,
/// right button or wheel zooms, space goes back to the home view). The widget repaints only on
/// input and scene changes, so an idle viewer costs nothing.
///
/// Embedding: `new OSGViewerWidget(root, frame)` fills `frame` when it has no layout yet (the
/// manual's call with an empty Qt frame from QtDesigner); otherwise add it to a layout yourself.
class SIMOX_OSG_QT_EXPORT OSGViewerWidget : public QOpenGLWidget
{
    Q_OBJECT

  public:
    explicit OSGViewerWidget(osg::Node* scene = nullptr, QWidget* parent = nullptr);
    ~OSGViewerWidget() override;

    /// Shows `scene` (may be null: an empty view). The view is kept; call viewAll() to frame it.
    void setSceneData(osg::Node* scene);
    osg::Node* getSceneData() const;

    /// Frames the whole scene (the trackball's home position for the scene's bounding sphere).
    void viewAll();
    /// Looks from `eye` at `center` with `up` (world mm); the trackball rotates about `center`.
    void setView(const Eigen::Vector3d& eye, const Eigen::Vector3d& center,
                 const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());
    /// The perspective's vertical field of view (default 45 degrees, as
    /// simox::visualization::Camera).
    void setVerticalFieldOfView(double degrees);
    /// Clear colour, RGBA in [0, 1] (default white).
    void setBackgroundColor(float r, float g, float b, float a = 1.0f);

    /// Renders one frame now and returns it at the widget's size in device pixels. Empty when
    /// the widget has no GL context yet (it must have been shown once).
    QImage grabFrameImage();
    /// grabFrameImage() as an opaque RGBA image (a screenshot of the view).
    simox::visualization::Image grabFrame();

    osgViewer::Viewer& viewer() { return *viewer_; }

  protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;

    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

  private:
    void updateProjection();
    double pixelRatio() const;

    osg::ref_ptr<osgViewer::Viewer> viewer_;
    osg::ref_ptr<osgViewer::GraphicsWindowEmbedded> window_;
    osg::ref_ptr<osgGA::TrackballManipulator> manipulator_;
    double verticalFieldOfViewDegrees_ = 45.0;
};

/// The manual's spelling (VirtualRobot::osgViewerWidget(osgRoot, UI.frameViewer)).
using osgViewerWidget = OSGViewerWidget;

/// `image` (any format) as an opaque simox::visualization::Image, row 0 at the top.
SIMOX_OSG_QT_EXPORT simox::visualization::Image toSimoxImage(const QImage& image);

} // namespace VirtualRobot
