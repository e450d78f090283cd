#pragma once
// Motion planning in the viewer: pick a robot and node set, start and goal (a configuration of
// the scene, or the slider values captured with a button), a planner of the registry, a time
// limit and a seed; Plan runs it off the GUI thread; Play and the slider move the robot along the
// path. The logic is PlanningSession's; this is its GUI.

#include "planning_session.hpp"

#include "background_task.hpp"

#include <simox/plugin/config.hpp>
#include <simox/visualization/draw_list.hpp>

#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QTimer;

namespace simox::viewer
{

class LoadedModel;

class PlanningPanel : public QWidget
{
    Q_OBJECT

  public:
    /// Playback slider steps from start (0) to goal.
    static constexpr int kPlaybackSteps = 1000;

    explicit PlanningPanel(QWidget* parent = nullptr);
    /// Stops a running plan (it ends at its next iteration) and waits for it.
    ~PlanningPanel() override;

    /// Plugins and the collision backend; by default the config the `simox` tool would read
    /// (SIMOX_CONFIG, ./simox.toml, the user's, the defaults).
    void setConfig(const plugin::Config& config);
    /// Lists the model's robots (stops a running plan first).
    void setModel(const LoadedModel* model);

    /// The session of the chosen robot and set; null when there is none (no robot, or a set
    /// that cannot be planned: the status says why).
    PlanningSession* session() { return session_.get(); }
    bool isPlanning() const { return task_.running(); }
    /// Starts the plan as the Plan button does; false (status says why) when it cannot start.
    bool startPlan();
    /// Waits for a running plan and shows its outcome (for tests and scripts).
    void waitForPlan();
    /// Moves the robot to fraction t of the path (as the playback slider does).
    void showPathAt(double t);
    const QString& statusText() const { return status_; }

    /// The path's TCP trace for the view (nothing without a path).
    void drawPath(simox::visualization::DrawList& list) const;

  signals:
    /// The playback moved the robot's joints.
    void jointValuesChanged();
    /// A new path (or none): the view's trace changes.
    void pathChanged();
    void statusMessage(const QString& message);

  private:
    void fillSets();
    void makeSession();
    void fillConfigurations();
    void capture(QComboBox* which, std::optional<planning::State>& captured);
    std::optional<planning::State> chosenState(QComboBox* which,
                                               const std::optional<planning::State>& captured);
    void planFinished();
    void playTick();
    void setPlaying(bool playing);
    void showStatus(const QString& text);
    void stopWorker();
    void syncEnabled();

    const LoadedModel* model_ = nullptr;
    std::optional<plugin::Config> config_;
    std::unique_ptr<PlanningSession> session_;
    std::optional<planning::State> capturedStart_, capturedGoal_;
    QString status_;

    BackgroundTask task_;
    PlanOutcome outcome_;
    std::string runningPlanner_;

    QComboBox* robots_;
    QComboBox* sets_;
    QComboBox* start_;
    QComboBox* goal_;
    QPushButton* captureStart_;
    QPushButton* captureGoal_;
    QComboBox* planners_;
    QDoubleSpinBox* timeLimit_;
    QSpinBox* seed_;
    QPushButton* plan_;
    QLabel* statusLabel_;
    QPushButton* play_;
    QSlider* playback_;
    QTimer* timer_;
};

} // namespace simox::viewer
