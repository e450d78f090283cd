// The viewer's window driven like a user: load, move a slider, switch modes and frames, use
// the end effector, planning and grasp-planning panels, grab the view. Runs under the HeadlessDisplay (Xvfb) when there is
// no display.

#include "eef_panel.hpp"
#include "grasp_planning_panel.hpp"
#include "joint_panel.hpp"
#include "loaded_model.hpp"
#include "main_window.hpp"
#include "planning_panel.hpp"
#include "reachability_panel.hpp"

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <simox/core/exception.hpp>
#include <simox/plugins/osg/osg_scene_graph.hpp>
#include <simox/plugins/osg_qt/osg_viewer_widget.hpp>
#include <simox/visualization/headless_display.hpp>

#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QFrame>
#include <QLayout>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QStatusBar>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

namespace
{

using simox::viewer::MainWindow;

std::string demoArm()
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml";
}

/// Opens the demo arm in a shown 200 x 300 view, waits (up to 10 s) for its GL context, frames it.
void showDemoArm(MainWindow& window)
{
    window.openFile(demoArm());
    window.setViewSize(200, 300);
    window.show();
    QElapsedTimer timer;
    timer.start();
    while (!window.view().context() && timer.elapsed() < 10000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    window.frameAll();
}

/// One display and one QApplication for the process (Qt allows one).
class ViewerWindowTest : public ::testing::Test
{
  protected:
    static void SetUpTestSuite()
    {
        qunsetenv("QT_QPA_PLATFORM");
        display_ = simox::visualization::HeadlessDisplay::acquire();
        static int argc = 1;
        static char name[] = "test_viewer_window";
        static char* argv[] = {name, nullptr};
        application_ = new QApplication(argc, argv);
    }
    static void TearDownTestSuite()
    {
        delete application_;
        application_ = nullptr;
        display_.reset();
    }

    static std::shared_ptr<simox::visualization::HeadlessDisplay> display_;
    static QApplication* application_;
};

std::shared_ptr<simox::visualization::HeadlessDisplay> ViewerWindowTest::display_;
QApplication* ViewerWindowTest::application_ = nullptr;

TEST_F(ViewerWindowTest, SliderMovesTheJointWithoutRebuildingTheScene)
{
    MainWindow window;
    window.openFile(demoArm());
    ASSERT_NE(window.model(), nullptr);
    const VirtualRobot::RobotPtr robot = window.model()->robots().at(0);
    ASSERT_TRUE(window.jointPanel().selectNodeSet("DemoArm: Arm"));
    QSlider* slider = window.jointPanel().sliderFor("Joint2");
    ASSERT_NE(slider, nullptr);
    const int rebuilds = window.sceneRebuilds();
    const Eigen::Vector3f elbowBefore =
        robot->getRobotNode("Joint4")->getGlobalPose().block<3, 1>(0, 3);

    // Joint2's limits are +-120 degrees: 750 of 1000 steps is +60 degrees.
    slider->setValue(750);
    EXPECT_NEAR(robot->getRobotNode("Joint2")->getJointValue(), M_PI / 3.0, 1e-3);
    EXPECT_EQ(window.sceneRebuilds(), rebuilds)
        << "a joint move should only move the OSG transforms";
    // The elbow (400 mm above the shoulder) swings about y: x = 400 sin 60, z = 340 + 400 cos 60.
    const Eigen::Vector3f elbow = robot->getRobotNode("Joint4")->getGlobalPose().block<3, 1>(0, 3);
    EXPECT_NEAR(elbow.z(), 340.0f + 400.0f * 0.5f, 0.5f);
    EXPECT_NEAR(std::abs(elbow.x()), 400.0f * std::sqrt(3.0f) / 2.0f, 0.5f);
    EXPECT_GT((elbow - elbowBefore).norm(), 100.0f);
}

TEST_F(ViewerWindowTest, ModeAndFramesChangeWhatIsDrawn)
{
    MainWindow window;
    window.openFile(demoArm());
    const VirtualRobot::RobotPtr robot = window.model()->robots().at(0);
    // By default only the declared frames: demo_hand.xml declares one, at the TCP.
    ASSERT_EQ(window.drawList().frames.size(), 1u);
    EXPECT_EQ(window.drawList().frames[0].label, "TCP");

    auto settings = window.settings();
    settings.drawing.allFrames = true;
    window.setSettings(settings);
    EXPECT_EQ(window.drawList().frames.size(), robot->getRobotNodes().size());

    settings.drawing.mode = VirtualRobot::SceneObject::CollisionData;
    window.setSettings(settings);
    ASSERT_FALSE(window.drawList().meshes.empty());
    for (const auto& mesh : window.drawList().meshes)
    {
        EXPECT_EQ(mesh.style, simox::visualization::MeshStyle::Wireframe) << mesh.name;
    }
}

TEST_F(ViewerWindowTest, EndEffectorPreshapeAndClose)
{
    MainWindow window;
    window.openFile(demoArm());
    const VirtualRobot::EndEffectorPtr hand = window.endEffectorPanel().currentEndEffector();
    ASSERT_NE(hand, nullptr);
    EXPECT_EQ(hand->getName(), "Hand");

    window.endEffectorPanel().applyPreshape("Grasp");
    const auto preshape = hand->getPreshape("Grasp");
    ASSERT_NE(preshape, nullptr);
    for (const auto& [node, value] : preshape->getRobotNodeJointValueMap())
    {
        EXPECT_NEAR(hand->getRobot()->getRobotNode(node)->getJointValue(), value, 1e-5f) << node;
    }

    // Closing either works (contacts reported) or says why not; it never throws out of the UI.
    window.findChild<QPushButton*>("eef-close")->click();
    const QString message = window.statusBar()->currentMessage();
    EXPECT_TRUE(message.startsWith("Hand: closed") || message.startsWith("Hand: cannot close:"))
        << message.toStdString();
}

TEST_F(ViewerWindowTest, GrabbedViewShowsTheRobot)
{
    MainWindow window;
    showDemoArm(window);
    const simox::visualization::Image image = window.renderImage();
    ASSERT_EQ(image.width, 200);
    ASSERT_EQ(image.height, 300);
    const double share = simox::visualization::coverage(image, {1.0f, 1.0f, 1.0f, 1.0f});
    EXPECT_GT(share, 0.03);
    EXPECT_LT(share, 0.6);
}

TEST_F(ViewerWindowTest, DraggingTheMouseTurnsTheView)
{
    MainWindow window;
    showDemoArm(window);
    const simox::visualization::Image before = window.renderImage();

    // A left-button drag across half the view: the trackball turns the arm out of the picture's
    // centre line, so its silhouette changes.
    QWidget& view = window.view();
    auto send = [&](QEvent::Type type, int x, Qt::MouseButtons buttons)
    {
        QMouseEvent event(
            type, QPointF(x, 150), QPointF(x, 150), QPointF(view.mapToGlobal(QPoint(x, 150))),
            type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
        QApplication::sendEvent(&view, &event);
        window.renderImage(); // one frame per event, as repaints would run them
    };
    send(QEvent::MouseButtonPress, 40, Qt::LeftButton);
    for (int x = 50; x <= 140; x += 10)
        send(QEvent::MouseMove, x, Qt::LeftButton);
    send(QEvent::MouseButtonRelease, 140, Qt::NoButton);
    const simox::visualization::Image after = window.renderImage();

    ASSERT_EQ(before.width, after.width);
    const simox::geometry::Color white{1.0f, 1.0f, 1.0f, 1.0f};
    EXPECT_LT(simox::visualization::silhouetteIoU(before, after, white), 0.9);
    EXPECT_GT(simox::visualization::coverage(after, white), 0.005) << "the robot left the view";
}

TEST_F(ViewerWindowTest, WidgetFillsAnEmptyFrameAsInTheManual)
{
    // RobotViewerOSG: osgRoot = new osg::Group; new osgViewerWidget(osgRoot, UI.frameViewer).
    QFrame frame;
    osg::ref_ptr<osg::Group> osgRoot = new osg::Group;
    auto* widget = new VirtualRobot::osgViewerWidget(osgRoot.get(), &frame);
    ASSERT_NE(frame.layout(), nullptr);
    EXPECT_EQ(frame.layout()->indexOf(widget), 0);

    simox::visualization::DrawList list;
    const auto robot = simox::viewer::LoadedModel::load(demoArm())->robots().at(0);
    simox::visualization::addRobot(list, *robot);
    osgRoot->addChild(simox::osgviz::addDefaultLighting(simox::osgviz::toSceneGraph(list)));
    frame.resize(240, 180);
    frame.show();
    QElapsedTimer timer;
    timer.start();
    while (!widget->context() && timer.elapsed() < 10000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    EXPECT_EQ(widget->size(), frame.size());
    widget->viewAll();
    const simox::visualization::Image image = widget->grabFrame();
    ASSERT_EQ(image.width, 240);
    ASSERT_EQ(image.height, 180);
    EXPECT_GT(simox::visualization::coverage(image, {1.0f, 1.0f, 1.0f, 1.0f}), 0.01);
}

TEST_F(ViewerWindowTest, BadFileKeepsThePreviousModel)
{
    MainWindow window;
    window.openFile(demoArm());
    EXPECT_THROW(window.openFile("no_such_file.xml"), simox::Exception);
    ASSERT_NE(window.model(), nullptr);
    EXPECT_EQ(window.model()->robots().at(0)->getType(), "DemoArm");
}

TEST_F(ViewerWindowTest, PlanningPanelPlansInTheSceneAndPlaysThePathOnTheSliders)
{
    MainWindow window;
    window.openFile(std::string(SIMOX_PROJECT_DATA_DIR) + "/scenes/demo_scene.xml");
    simox::viewer::PlanningPanel& panel = window.planningPanel();
    auto* planners = panel.findChild<QComboBox*>("planning-planner");
    auto* sets = panel.findChild<QComboBox*>("planning-set");
    auto* start = panel.findChild<QComboBox*>("planning-start");
    auto* goal = panel.findChild<QComboBox*>("planning-goal");
    auto* playback = panel.findChild<QSlider*>("planning-playback");
    ASSERT_TRUE(planners && sets && start && goal && playback);
    ASSERT_GE(sets->findText("Arm"), 0);
    sets->setCurrentIndex(sets->findText("Arm"));
    ASSERT_NE(panel.session(), nullptr) << panel.statusText().toStdString();
    EXPECT_GE(planners->findText("rrt"), 0);
    EXPECT_EQ(planners->currentText(), "birrt");
    EXPECT_EQ(start->currentText(), "home");
    EXPECT_EQ(goal->currentText(), "ready");
    // "ready" touches the table; the goal is the sliders' values, captured.
    const VirtualRobot::RobotPtr robot = window.model()->robots().at(0);
    const float goalValues[] = {-0.8f, 0.3f, 0.0f, 1.2f, 0.0f, 1.0f, 0.5f};
    for (int i = 0; i < 7; ++i)
        robot->setJointValue("Joint" + std::to_string(i + 1), goalValues[i]);
    auto* captureGoal = panel.findChild<QPushButton*>("planning-capture-goal");
    ASSERT_NE(captureGoal, nullptr);
    captureGoal->click();
    EXPECT_EQ(goal->currentText(), "captured slider values");
    ASSERT_TRUE(window.jointPanel().selectNodeSet("DemoArm: Arm"));
    const std::size_t linesBefore = window.drawList().lines.size();

    ASSERT_TRUE(panel.startPlan()) << panel.statusText().toStdString();
    panel.waitForPlan();
    ASSERT_FALSE(panel.session()->path().empty()) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.statusText().contains("exact solution")) << panel.statusText().toStdString();
    EXPECT_EQ(window.drawList().lines.size(), linesBefore + 1) << "the TCP trace is drawn";

    // The end of the playback slider puts the robot (and its joint slider) at the goal:
    // Joint2 = 0.3 rad of +-120 degrees is step 500 + 500 * 0.3 / (2 pi / 3) = 571.6.
    playback->setValue(simox::viewer::PlanningPanel::kPlaybackSteps);
    EXPECT_NEAR(robot->getRobotNode("Joint2")->getJointValue(), 0.3, 1e-4);
    EXPECT_NEAR(window.jointPanel().sliderFor("Joint2")->value(), 572, 1);
    playback->setValue(0);
    EXPECT_NEAR(robot->getRobotNode("Joint2")->getJointValue(), 0.0, 1e-4);
}

TEST_F(ViewerWindowTest, GraspPlanningPanelPlansStepsAndDrawsTheHandAtEachGrasp)
{
    MainWindow window;
    window.openFile(std::string(SIMOX_PROJECT_DATA_DIR) + "/objects/ball.xml");
    window.setViewSize(200, 200);
    window.show();
    QElapsedTimer timer;
    timer.start();
    while (!window.view().context() && timer.elapsed() < 10000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    simox::viewer::GraspPlanningPanel& panel = window.graspPlanningPanel();
    EXPECT_EQ(panel.session(), nullptr) << "an object alone has no hand";
    EXPECT_TRUE(panel.statusText().startsWith("No end effector")) << panel.statusText().toStdString();
    panel.loadHand(std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_hand.xml");
    ASSERT_NE(panel.session(), nullptr) << panel.statusText().toStdString();
    auto* eefs = panel.findChild<QComboBox*>("grasp-planning-eef");
    auto* preshapes = panel.findChild<QComboBox*>("grasp-planning-preshape");
    auto* next = panel.findChild<QPushButton*>("grasp-planning-next");
    auto* previous = panel.findChild<QPushButton*>("grasp-planning-previous");
    ASSERT_TRUE(eefs && preshapes && next && previous);
    EXPECT_EQ(eefs->currentText(), "DemoHand: Hand");
    EXPECT_EQ(preshapes->currentText(), "Open");
    window.frameAll();
    const std::size_t pointsBefore = window.drawList().points.size();
    const simox::visualization::Image before = window.renderImage();

    panel.setPlanSettings(2, 60.0, 4);
    ASSERT_TRUE(panel.startPlan()) << panel.statusText().toStdString();
    panel.waitForPlan();
    ASSERT_EQ(panel.session()->grasps().size(), 2u) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.statusText().startsWith("2 of 2 grasps in ")) << panel.statusText().toStdString();
    // The first grasp is shown: its contacts are drawn, the text names its quality.
    EXPECT_EQ(panel.shownGrasp(), 0);
    const simox::grasping::Grasp& first = panel.session()->grasps()[0];
    EXPECT_EQ(window.drawList().points.size(), pointsBefore + first.contacts.size());
    EXPECT_TRUE(panel.graspText().contains("(1 of 2): quality ")) << panel.graspText().toStdString();
    EXPECT_TRUE(panel.graspText().contains(", force closure, ")) << panel.graspText().toStdString();
    EXPECT_FALSE(previous->isEnabled());
    ASSERT_TRUE(next->isEnabled());
    next->click();
    EXPECT_EQ(panel.shownGrasp(), 1);
    EXPECT_FALSE(next->isEnabled());
    EXPECT_TRUE(previous->isEnabled());
    EXPECT_TRUE(panel.graspText().contains("(2 of 2)")) << panel.graspText().toStdString();
    // The picture changes: the hand moved onto the ball, contacts and cones are drawn.
    const simox::visualization::Image after = window.renderImage();
    ASSERT_EQ(after.width, before.width);
    ASSERT_EQ(after.height, before.height);
    std::size_t changed = 0;
    for (std::size_t i = 0; i + 3 < after.rgba.size(); i += 4)
        changed += std::memcmp(&after.rgba[i], &before.rgba[i], 3) != 0;
    EXPECT_GT(changed, after.rgba.size() / 4 / 50);
}

} // namespace

TEST_F(ViewerWindowTest, ReachabilityPanelBuildsShowsAndQueriesTheTcp)
{
    MainWindow window;
    window.openFile(std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml");
    simox::viewer::ReachabilityPanel& panel = window.reachabilityPanel();
    ASSERT_NE(panel.session(), nullptr) << panel.statusText().toStdString();
    auto* sets = panel.findChild<QComboBox*>("reach-set");
    ASSERT_NE(sets, nullptr);
    ASSERT_GE(sets->findText("Arm"), 0);
    sets->setCurrentIndex(sets->findText("Arm"));
    auto meshNamed = [&](const std::string& name)
    {
        for (const auto& m : window.drawList().meshes)
            if (m.name == name)
                return true;
        return false;
    };
    EXPECT_FALSE(meshNamed("reachability"));
    EXPECT_TRUE(panel.queryText().isEmpty());

    // A coarse map (300 mm, 3 x 3 x 1 orientation cells at 3 rad), so 40000 samples fill most
    // of its cells.
    panel.setBuildSettings(40000, 2, 300.0, 3.0);
    ASSERT_TRUE(panel.startBuild()) << panel.statusText().toStdString();
    EXPECT_TRUE(panel.isBuilding());
    panel.waitForBuild();
    EXPECT_FALSE(panel.isBuilding());
    EXPECT_TRUE(panel.statusText().startsWith("40000 poses, ")) << panel.statusText().toStdString();
    EXPECT_EQ(panel.progressPercent(), 100);
    ASSERT_TRUE(panel.session()->hasMap());
    EXPECT_TRUE(meshNamed("reachability")) << "the voxels are drawn";
    // The arm bent half-way is one of its own poses: reachable; the line follows the joints.
    const VirtualRobot::RobotPtr robot = window.model()->robots().at(0);
    const float bent[] = {0.3f, 0.5f, 0.0f, 1.0f, 0.0f, 0.8f, 0.0f};
    for (int i = 0; i < 7; ++i)
        robot->setJointValue("Joint" + std::to_string(i + 1), bent[i]);
    window.refreshScene();
    EXPECT_TRUE(panel.queryText().contains("reachable, entry")) << panel.queryText().toStdString();
    EXPECT_EQ(panel.session()->queryTcp().entry, panel.session()->map().entry(panel.session()->queryTcp().tcpInBase));

    panel.setDisplay(simox::viewer::ReachabilityPanel::Display::CutZ, 300.0);
    EXPECT_TRUE(meshNamed("reachability cut"));
    EXPECT_FALSE(meshNamed("reachability"));
    panel.setDisplay(simox::viewer::ReachabilityPanel::Display::Hidden);
    EXPECT_FALSE(meshNamed("reachability cut"));

    // A map of another robot is refused naming the file; the built map stays.
    EXPECT_THROW(panel.loadMap(std::string(SIMOX_TEST_DATA_DIR) + "/no-such-map.bin"), simox::Exception);
    EXPECT_TRUE(panel.session()->hasMap());
}
