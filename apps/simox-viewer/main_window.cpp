#include "main_window.hpp"

#include "eef_panel.hpp"
#include "grasp_panel.hpp"
#include "grasp_planning_panel.hpp"
#include "joint_panel.hpp"
#include "loaded_model.hpp"
#include "model_tree.hpp"
#include "planning_panel.hpp"
#include "reachability_panel.hpp"

#include <simox/core/exception.hpp>
#include <simox/plugins/osg/osg_scene_graph.hpp>
#include <simox/plugins/osg_qt/osg_viewer_widget.hpp>
#include <simox/visualization/camera.hpp>

#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include <exception>

namespace simox::viewer
{

MainWindow::MainWindow(const ViewSettings& settings, QWidget* parent)
    : QMainWindow(parent), settings_(settings)
{
    setWindowTitle("Simox viewer");
    view_ = new VirtualRobot::OSGViewerWidget(nullptr, this);
    view_->setObjectName("osg-view");
    setCentralWidget(view_);
    createPanels();
    createMenus();
    resize(1200, 800);
    statusBar()->showMessage("Open a robot, object or scene (File > Open)");
}

MainWindow::~MainWindow() = default;

void MainWindow::createPanels()
{
    auto dock = [this](const QString& title, QWidget* panel, Qt::DockWidgetArea area)
    {
        auto* widget = new QDockWidget(title, this);
        widget->setObjectName("dock-" + title);
        widget->setWidget(panel);
        addDockWidget(area, widget);
    };
    tree_ = new ModelTree(this);
    dock("Model", tree_, Qt::LeftDockWidgetArea);
    jointPanel_ = new JointPanel(this);
    dock("Joints", jointPanel_, Qt::RightDockWidgetArea);
    eefPanel_ = new EndEffectorPanel(this);
    dock("End effector", eefPanel_, Qt::RightDockWidgetArea);
    graspPanel_ = new GraspPanel(this);
    dock("Grasps", graspPanel_, Qt::RightDockWidgetArea);
    planningPanel_ = new PlanningPanel(this);
    dock("Planning", planningPanel_, Qt::LeftDockWidgetArea);
    graspPlanningPanel_ = new GraspPlanningPanel(this);
    dock("Grasp planning", graspPlanningPanel_, Qt::LeftDockWidgetArea);
    reachabilityPanel_ = new ReachabilityPanel(this);
    dock("Reachability", reachabilityPanel_, Qt::LeftDockWidgetArea);

    connect(tree_, &ModelTree::statusMessage, this, &MainWindow::showStatus);
    connect(jointPanel_, &JointPanel::jointValuesChanged, this, &MainWindow::refreshScene);
    connect(eefPanel_, &EndEffectorPanel::jointValuesChanged, this,
            [this]
            {
                jointPanel_->refreshFromRobots();
                refreshScene();
            });
    connect(eefPanel_, &EndEffectorPanel::statusMessage, this, &MainWindow::showStatus);
    connect(planningPanel_, &PlanningPanel::jointValuesChanged, this,
            [this]
            {
                jointPanel_->refreshFromRobots();
                refreshScene();
            });
    connect(planningPanel_, &PlanningPanel::pathChanged, this, &MainWindow::refreshScene);
    connect(planningPanel_, &PlanningPanel::statusMessage, this, &MainWindow::showStatus);
    connect(graspPlanningPanel_, &GraspPlanningPanel::jointValuesChanged, this,
            [this] { jointPanel_->refreshFromRobots(); });
    connect(graspPlanningPanel_, &GraspPlanningPanel::graspChanged, this, &MainWindow::refreshScene);
    connect(graspPlanningPanel_, &GraspPlanningPanel::statusMessage, this, &MainWindow::showStatus);
    connect(reachabilityPanel_, &ReachabilityPanel::reachChanged, this,
            [this]
            {
                content_ = nullptr; // new meshes: updateTransforms would keep the old ones
                refreshScene();
            });
    connect(reachabilityPanel_, &ReachabilityPanel::statusMessage, this, &MainWindow::showStatus);
    connect(graspPanel_, &GraspPanel::selectionChanged, this,
            [this](int graspSet, bool showHand)
            {
                ViewSettings changed = settings_;
                changed.graspSet = graspSet;
                changed.showHand = showHand;
                setSettings(changed);
            });
}

void MainWindow::createMenus()
{
    QMenu* file = menuBar()->addMenu("&File");
    file->addAction("&Open...", this, &MainWindow::openFileDialog, QKeySequence::Open);
    file->addAction("&Save screenshot...", this, &MainWindow::saveScreenshotDialog,
                    QKeySequence::Save);
    file->addSeparator();
    file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu("&View");
    auto* modes = new QActionGroup(this);
    auto addMode = [&](const QString& text, VirtualRobot::SceneObject::VisualizationType mode,
                       const QKeySequence& key)
    {
        QAction* action = view->addAction(text);
        action->setCheckable(true);
        action->setShortcut(key);
        modes->addAction(action);
        connect(action, &QAction::triggered, this,
                [this, mode]
                {
                    ViewSettings changed = settings_;
                    changed.drawing.mode = mode;
                    setSettings(changed);
                });
        return action;
    };
    fullAction_ = addMode("&Full model", VirtualRobot::SceneObject::Full, Qt::CTRL + Qt::Key_1);
    collisionAction_ =
        addMode("&Collision model", VirtualRobot::SceneObject::Collision, Qt::CTRL + Qt::Key_2);
    collisionDataAction_ = addMode("Collision &data (wireframe)",
                                   VirtualRobot::SceneObject::CollisionData, Qt::CTRL + Qt::Key_3);
    view->addSeparator();
    allFramesAction_ = view->addAction("&All node frames");
    allFramesAction_->setCheckable(true);
    allFramesAction_->setShortcut(Qt::CTRL + Qt::Key_F);
    connect(allFramesAction_, &QAction::toggled, this,
            [this](bool on)
            {
                ViewSettings changed = settings_;
                changed.drawing.allFrames = on;
                setSettings(changed);
            });
    declaredFramesAction_ = view->addAction("D&eclared frames (CoordinateAxis)");
    declaredFramesAction_->setCheckable(true);
    connect(declaredFramesAction_, &QAction::toggled, this,
            [this](bool on)
            {
                ViewSettings changed = settings_;
                changed.drawing.declaredFrames = on;
                setSettings(changed);
            });
    view->addSeparator();
    view->addAction("View a&ll", this, &MainWindow::frameAll, Qt::CTRL + Qt::Key_H);
    syncViewActions();
}

void MainWindow::syncViewActions()
{
    const QSignalBlocker a(allFramesAction_), d(declaredFramesAction_);
    fullAction_->setChecked(settings_.drawing.mode == VirtualRobot::SceneObject::Full);
    collisionAction_->setChecked(settings_.drawing.mode == VirtualRobot::SceneObject::Collision);
    collisionDataAction_->setChecked(settings_.drawing.mode ==
                                     VirtualRobot::SceneObject::CollisionData);
    allFramesAction_->setChecked(settings_.drawing.allFrames);
    declaredFramesAction_->setChecked(settings_.drawing.declaredFrames);
}

void MainWindow::openFile(const std::string& file)
{
    std::unique_ptr<LoadedModel> loaded = LoadedModel::load(file);
    model_ = std::move(loaded);
    modelChanged();
    frameAll();
    setWindowTitle(QString::fromStdString(model_->name()) + " - Simox viewer");
    showStatus(QString::fromStdString("Loaded " + file));
}

void MainWindow::modelChanged()
{
    tree_->setModel(model_.get());
    jointPanel_->setModel(model_.get());
    eefPanel_->setModel(model_.get());
    graspPanel_->setModel(model_.get(), settings_);
    planningPanel_->setModel(model_.get());
    graspPlanningPanel_->setModel(model_.get());
    reachabilityPanel_->setModel(model_.get());
    content_ = nullptr; // new items: rebuild
    refreshScene();
}

void MainWindow::setSettings(const ViewSettings& settings)
{
    settings_ = settings;
    syncViewActions();
    refreshScene();
}

void MainWindow::refreshScene()
{
    drawList_ = model_ ? model_->draw(settings_) : simox::visualization::DrawList{};
    planningPanel_->drawPath(drawList_);
    graspPlanningPanel_->drawGrasp(drawList_);
    reachabilityPanel_->drawReach(drawList_);
    reachabilityPanel_->updateQuery(); // the TCP moved with the joints
    tree_->refreshJointValues();
    if (content_ && simox::osgviz::updateTransforms(*content_, drawList_))
    {
        view_->update();
        return;
    }
    content_ = simox::osgviz::toSceneGraph(drawList_);
    view_->setSceneData(simox::osgviz::addDefaultLighting(content_).get());
    ++sceneRebuilds_;
}

void MainWindow::frameAll()
{
    const Eigen::AlignedBox3d box = simox::visualization::bounds(drawList_);
    if (box.isEmpty())
    {
        view_->viewAll();
        return;
    }
    const double aspect =
        view_->height() > 0 ? static_cast<double>(view_->width()) / view_->height() : 4.0 / 3.0;
    const auto camera = simox::visualization::frameBox(box, aspect);
    view_->setVerticalFieldOfView(camera.verticalFieldOfViewDegrees);
    view_->setView(camera.eye(), box.center(), camera.up());
}

void MainWindow::setViewSize(int width, int height)
{
    view_->setFixedSize(width, height);
    adjustSize();
}

simox::visualization::Image MainWindow::renderImage()
{
    simox::visualization::Image image = view_->grabFrame();
    if (image.empty())
        throw simox::Exception(
            "simox-viewer: the 3D view has no OpenGL context (no display, or GL unavailable)");
    return image;
}

void MainWindow::saveScreenshot(const std::string& path)
{
    simox::visualization::writePng(path, renderImage());
}

void MainWindow::openFileDialog()
{
    const QString file = QFileDialog::getOpenFileName(
        this, "Open a robot, object or scene", QString(), "Robots, objects, scenes (*.xml *.urdf);;All files (*)");
    if (file.isEmpty())
        return;
    try
    {
        openFile(file.toStdString());
    }
    catch (const std::exception& e)
    {
        QMessageBox::warning(this, "Cannot open", QString::fromStdString(e.what()));
        showStatus(QString::fromStdString(e.what()));
    }
}

void MainWindow::saveScreenshotDialog()
{
    const QString file = QFileDialog::getSaveFileName(this, "Save screenshot", "screenshot.png",
                                                      "PNG images (*.png)");
    if (file.isEmpty())
        return;
    try
    {
        saveScreenshot(file.toStdString());
        showStatus("Saved " + file);
    }
    catch (const std::exception& e)
    {
        QMessageBox::warning(this, "Cannot save screenshot", QString::fromStdString(e.what()));
    }
}

void MainWindow::showStatus(const QString& message)
{
    statusBar()->showMessage(message);
}

} // namespace simox::viewer
