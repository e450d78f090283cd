#pragma once
// What the reachability panel does, without the GUI: a robot's reachability map, loaded from a
// file (simox reach build) or built for one of its node sets (the engine's seeded fill on
// several threads, bounds estimated as `simox reach build` estimates them), drawn as voxels or a
// cut, and asked whether the robot's TCP where it is now is reachable (its entry).

#include <VirtualRobot/VirtualRobot.h>

#include <simox/visualization/draw_list.hpp>
#include <simox/workspace/workspace_fill.hpp>
#include <simox/workspace/workspace_map.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace simox::viewer
{

struct ReachBuildSettings
{
    std::string nodeSet;
    /// "" -> the set's TCP; base "" -> the set's kinematic root when it is outside the set.
    std::string tcp, base;
    double stepMm = 20.0;   ///< > 0
    double stepRad = 0.4;   ///< > 0
    std::uint64_t samples = 200000; ///< > 0
    unsigned threads = 2;   ///< > 0
    std::uint64_t seed = 0;
};

struct ReachBuildOutcome
{
    /// False when the settings were refused or the fill failed (error says why); the previous
    /// map is kept then.
    bool ran = false;
    std::string error;
    bool cancelled = false;
    std::uint64_t posesAdded = 0;
    std::uint64_t filledCells = 0;
    double seconds = 0;
    /// "200000 poses, 5123 cells filled in 0.4 s", or the error.
    std::string summary() const;
};

/// The TCP's answer.
struct ReachQuery
{
    bool inGrid = false;   ///< the pose lies within the map's bounds
    int entry = 0;         ///< 0: not reachable
    Pose tcpInBase = Pose::Identity();
    bool reachable() const { return entry > 0; }
    /// "TCP (412.0, -3.5, 880.2) mm in Base: reachable, entry 17" / "... outside the map".
    std::string summary() const;
};

/// How draw() shows the map.
struct ReachDrawSettings
{
    /// 'x', 'y' or 'z' with `cutAt` (mm, the map's base frame); 0 draws voxels.
    char cutAxis = 0;
    double cutAt = 0;
    int minEntry = 1;
    float voxelAlpha = 0.5f;
};

class ReachabilitySession
{
  public:
    /// Throws simox::Exception for a null robot.
    explicit ReachabilitySession(VirtualRobot::RobotPtr robot);

    const VirtualRobot::RobotPtr& robot() const { return robot_; }
    /// The robot's node sets that are kinematic chains (the ones a map can be built for).
    std::vector<std::string> chainSets() const;

    /// Loads MAP.bin. Throws simox::Exception naming the file for an unreadable file, a map of
    /// another robot type, or a node set / TCP / base the robot does not have; the previous map
    /// is kept then.
    void load(const std::string& file);
    /// Writes the map (atomically). Throws simox::Exception without a map.
    void save(const std::string& file) const;

    /// Builds a map with the settings from the robot's model (the robot is not touched), on
    /// settings.threads threads, until done or `cancel` turns true (the samples added so far are
    /// kept); `progress` gets the fill's progress from a filling thread. Bad settings and fill
    /// errors (a set that is not a chain, a grid too large for memory) give an outcome with the
    /// error, never an exception. Not to be called from two threads at once; map() changes when
    /// it returns.
    ReachBuildOutcome build(const ReachBuildSettings& settings, const std::atomic<bool>* cancel = nullptr,
                            std::function<void(const workspace::FillProgress&)> progress = {});

    bool hasMap() const { return map_ != nullptr; }
    /// Throws simox::Exception without a map.
    const workspace::WorkspaceMap& map() const;
    /// "TorsoRightArm, 12 x 9 x 14 x 16 x 16 x 4 cells, 23541 filled, 200000 samples"; "" without a map.
    std::string describeMap() const;

    /// The entry of the TCP pose of `data` (robot()->data() when null) in the map's base frame.
    /// Throws simox::Exception without a map.
    ReachQuery queryTcp(const model::RobotData* data = nullptr) const;

    /// The map as voxels or a cut at the robot's current base pose. Nothing without a map.
    /// Throws simox::Exception for a cut outside the map (saying its bounds) or a bad axis.
    void draw(visualization::DrawList& list, const ReachDrawSettings& settings = {}) const;
    /// The global pose of the map's base node at the robot's current joints (identity for a
    /// map in world coordinates or without a map): where draw() puts the map.
    Pose basePose() const;

  private:
    void adopt(workspace::WorkspaceMap map, workspace::WorkspaceChain chain);

    VirtualRobot::RobotPtr robot_;
    std::unique_ptr<workspace::WorkspaceMap> map_;
    std::optional<workspace::WorkspaceChain> chain_;
};

} // namespace simox::viewer
