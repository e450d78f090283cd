#pragma once
// The viewer's window: the OSG view in the middle, the model tree, joint sliders, end effector
// grasp, planning, grasp-planning and reachability panels around it, File and View menus.

#include "view_settings.hpp"

#include <simox/visualization/draw_list.hpp>
#include <simox/visualization/image.hpp>

#include <QMainWindow>

#include <osg/Node>
#include <osg/ref_ptr>

#include <memory>
#include <string>

class QAction;

namespace VirtualRobot
{
class OSGViewerWidget;
}

namespace simox::viewer
{

class EndEffectorPanel;
class GraspPanel;
class GraspPlanningPanel;
class JointPanel;
class LoadedModel;
class ModelTree;
class PlanningPanel;
class ReachabilityPanel;

class MainWindow : public QMainWindow
{
    Q_OBJECT

  public:
    explicit MainWindow(const ViewSettings& settings = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Loads a robot, object or scene file and shows it framed. Throws VirtualRobotException
    /// (the previous model stays) when the file cannot be loaded.
    void openFile(const std::string& file);
    /// Null before a file was opened.
    LoadedModel* model() { return model_.get(); }

    const ViewSettings& settings() const { return settings_; }
    void setSettings(const ViewSettings& settings);

    /// Redraws after joints moved (sliders, end effector, --set): moves the existing OSG
    /// nodes when the content has the same items, else rebuilds the scene graph.
    void refreshScene();
    /// Looks at everything from the front-right-above (simox::visualization::frameBox).
    void frameAll();
    /// Makes the 3D view exactly width x height pixels (for --screenshot).
    void setViewSize(int width, int height);
    /// The view's current picture; throws VirtualRobotException when there is no GL context.
    simox::visualization::Image renderImage();
    /// renderImage() written as a PNG (atomically).
    void saveScreenshot(const std::string& path);

    VirtualRobot::OSGViewerWidget& view() { return *view_; }
    JointPanel& jointPanel() { return *jointPanel_; }
    EndEffectorPanel& endEffectorPanel() { return *eefPanel_; }
    PlanningPanel& planningPanel() { return *planningPanel_; }
    GraspPlanningPanel& graspPlanningPanel() { return *graspPlanningPanel_; }
    ReachabilityPanel& reachabilityPanel() { return *reachabilityPanel_; }
    const simox::visualization::DrawList& drawList() const { return drawList_; }
    /// How often the scene graph was built from scratch (joint moves should not rebuild).
    int sceneRebuilds() const { return sceneRebuilds_; }

  private:
    void createMenus();
    void createPanels();
    void openFileDialog();
    void saveScreenshotDialog();
    void modelChanged();
    void showStatus(const QString& message);
    void syncViewActions();

    ViewSettings settings_;
    std::unique_ptr<LoadedModel> model_;
    simox::visualization::DrawList drawList_;
    osg::ref_ptr<osg::Node> content_;
    int sceneRebuilds_ = 0;

    VirtualRobot::OSGViewerWidget* view_;
    ModelTree* tree_ = nullptr;
    JointPanel* jointPanel_ = nullptr;
    EndEffectorPanel* eefPanel_ = nullptr;
    GraspPanel* graspPanel_ = nullptr;
    PlanningPanel* planningPanel_ = nullptr;
    GraspPlanningPanel* graspPlanningPanel_ = nullptr;
    ReachabilityPanel* reachabilityPanel_ = nullptr;
    QAction* fullAction_ = nullptr;
    QAction* collisionAction_ = nullptr;
    QAction* collisionDataAction_ = nullptr;
    QAction* allFramesAction_ = nullptr;
    QAction* declaredFramesAction_ = nullptr;
};

} // namespace simox::viewer
