#pragma once
// Grasp planning in the viewer: pick an object and an end effector (of a robot of the loaded
// file, or of a hand loaded beside it), a preshape, the number of grasps, a time limit and a
// seed; Plan runs the engine's planner off the GUI thread; Previous / Next step through the
// planned grasps with the hand shown at each, its quality and force closure in the panel and
// its contacts with friction cones in the view. The logic is GraspPlanningSession's.

#include "grasp_planning_session.hpp"

#include "background_task.hpp"

#include <simox/plugin/config.hpp>
#include <simox/visualization/draw_list.hpp>

#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace simox::viewer
{

class LoadedModel;

class GraspPlanningPanel : public QWidget
{
    Q_OBJECT

  public:
    explicit GraspPlanningPanel(QWidget* parent = nullptr);
    /// Stops a running plan and waits for it.
    ~GraspPlanningPanel() override;

    /// Plugins, the collision backend and the quality measure; by default the config the
    /// `simox` tool would read.
    void setConfig(const plugin::Config& config);
    /// Lists the model's objects and its robots' end effectors (stops a running plan first).
    void setModel(const LoadedModel* model);
    /// Loads a robot file (e.g. a hand) to grasp with, beside the model; drawn by drawGrasp.
    /// Throws VirtualRobotException when the file cannot be loaded.
    void loadHand(const std::string& file);

    /// The session of the chosen end effector and object; null when there is none (the status
    /// says why).
    GraspPlanningSession* session() { return session_.get(); }
    bool isPlanning() const { return task_.running(); }
    /// Sets the count, time limit and seed as the spin boxes do.
    void setPlanSettings(int count, double timeLimitSeconds, int seed);
    /// Starts the plan as the Plan button does; false (status says why) when it cannot start.
    bool startPlan();
    /// Waits for a running plan and shows its outcome (for tests and scripts).
    void waitForPlan();
    /// Shows planned grasp `index` (as Previous / Next do); false when there is no such grasp.
    bool showGrasp(int index);
    /// The grasp shown, -1 for none.
    int shownGrasp() const { return shown_; }
    const QString& statusText() const { return status_; }
    /// The shown grasp's line ("Grasp 0 (1 of 5): quality ..., force closure, 4 contacts").
    QString graspText() const;

    /// The loaded hand (when one was loaded) and the shown grasp's contacts for the view.
    void drawGrasp(simox::visualization::DrawList& list) const;

  signals:
    /// The shown grasp moved a robot's joints or pose.
    void jointValuesChanged();
    /// The view's grasp items changed.
    void graspChanged();
    void statusMessage(const QString& message);

  private:
    void fillChoices();
    void makeSession();
    void planFinished();
    void showStatus(const QString& text);
    void stopWorker();
    void syncEnabled();
    std::vector<VirtualRobot::RobotPtr> robots() const;
    std::vector<VirtualRobot::SceneObjectPtr> objects() const;

    const LoadedModel* model_ = nullptr;
    VirtualRobot::RobotPtr loadedHand_;
    std::optional<plugin::Config> config_;
    std::unique_ptr<GraspPlanningSession> session_;
    QString status_;
    int shown_ = -1;

    BackgroundTask task_;
    GraspPlanOutcome outcome_;

    QComboBox* objects_;
    QComboBox* endEffectors_;
    QPushButton* loadHand_;
    QComboBox* preshapes_;
    QSpinBox* count_;
    QDoubleSpinBox* timeLimit_;
    QSpinBox* seed_;
    QPushButton* plan_;
    QLabel* statusLabel_;
    QPushButton* previous_;
    QPushButton* next_;
    QLabel* graspLabel_;
};

} // namespace simox::viewer
