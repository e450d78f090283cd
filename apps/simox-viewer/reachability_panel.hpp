#pragma once
// Reachability in the viewer: pick a robot and a node set, then load a map (simox reach build's
// file) or build one (steps, samples, seed; off the GUI thread with a progress bar, Stop keeps
// what was filled), show it as voxels or as a cut through x, y or z, and read whether the TCP
// where the sliders put it is reachable (its entry). The logic is ReachabilitySession's.

#include "background_task.hpp"
#include "reachability_session.hpp"

#include <simox/visualization/draw_list.hpp>

#include <QString>
#include <QWidget>

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace simox::viewer
{

class LoadedModel;

class ReachabilityPanel : public QWidget
{
    Q_OBJECT

  public:
    /// What the view shows of the map.
    enum class Display
    {
        Hidden,
        Voxels,
        CutX,
        CutY,
        CutZ
    };

    explicit ReachabilityPanel(QWidget* parent = nullptr);
    /// Stops a running build and waits for it.
    ~ReachabilityPanel() override;

    /// Lists the model's robots (stops a running build first; the map is dropped).
    void setModel(const LoadedModel* model);
    /// The session of the chosen robot; null without one.
    ReachabilitySession* session() { return session_.get(); }

    /// Loads a map for the chosen robot as the Load button does; throws simox::Exception (naming
    /// the file) when it cannot be used, the previous map stays.
    void loadMap(const std::string& file);
    /// Sets the build's samples, seed and steps as the spin boxes do.
    void setBuildSettings(int samples, int seed, double stepMm, double stepRad);
    bool isBuilding() const { return task_.running(); }
    /// Starts the build as the Build button does; false (status says why) when it cannot start.
    bool startBuild();
    /// Waits for a running build and shows its outcome (for tests and scripts).
    void waitForBuild();
    /// The progress bar's value in percent.
    int progressPercent() const;

    void setDisplay(Display display, double cutAtMm = 0.0, int minEntry = 1);
    /// Re-queries the TCP (after joints moved); the query line says the answer.
    void updateQuery();
    const QString& statusText() const { return status_; }
    QString queryText() const;

    /// The map as the display says, at the robot's current base pose (nothing without a map).
    void drawReach(simox::visualization::DrawList& list) const;

  signals:
    /// A new map or another display: the view changes (its meshes are new: rebuild the scene).
    void reachChanged();
    void statusMessage(const QString& message);

  private:
    void fillRobots();
    void fillSets();
    void makeSession();
    void buildFinished();
    void showProgress(std::uint64_t done, std::uint64_t total);
    void showStatus(const QString& text);
    void syncEnabled();
    /// Drops the drawn mesh and says the view changed.
    void changed();

    const LoadedModel* model_ = nullptr;
    std::unique_ptr<ReachabilitySession> session_;
    QString status_;

    BackgroundTask task_;
    ReachBuildOutcome outcome_;
    mutable std::optional<simox::visualization::DrawList> drawn_;

    QComboBox* robots_;
    QComboBox* sets_;
    QDoubleSpinBox* stepMm_;
    QDoubleSpinBox* stepRad_;
    QSpinBox* samples_;
    QSpinBox* seed_;
    QPushButton* build_;
    QPushButton* load_;
    QPushButton* save_;
    QProgressBar* progress_;
    QLabel* statusLabel_;
    QComboBox* display_;
    QDoubleSpinBox* cutAt_;
    QSpinBox* minEntry_;
    QLabel* queryLabel_;
};

} // namespace simox::viewer
