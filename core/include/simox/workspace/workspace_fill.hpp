#pragma once
// Filling workspace maps: free functions over (model, data). Each thread fills its own RobotData
// and its own counts (no locks on the hot path); the per-thread results are merged at the end.
// Samples are drawn in blocks, each block from its own seed (seed, block index), so a fill with
// a given seed gives the same map whatever the number of threads, and whatever the number of MPI
// ranks that share the blocks (FillRequest::shareIndex / shareCount).

#include <simox/collision/collision_world.hpp>
#include <simox/core/available_memory.hpp>
#include <simox/core/export.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/workspace/manipulability.hpp>
#include <simox/workspace/workspace_map.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace simox::workspace
{

/// The node set a map describes: its joints, its TCP, the frame of the data, and optionally the
/// self-collision check between two groups of bodies.
struct SIMOX_CORE_EXPORT WorkspaceChain
{
    std::shared_ptr<const model::RobotModel> model;
    std::string nodeSetName;
    kinematics::JointGroup group; ///< the set's nodes
    model::NodeIndex tcp = model::kNoIndex;
    model::NodeIndex base = model::kNoIndex; ///< kNoIndex: world coordinates
    /// Self-collision check (optional): pairs of `world` tested on every sample.
    collision::CollisionWorldPtr world;
    collision::PairSet collisionPairs;
    std::string staticCollisionSet, dynamicCollisionSet;

    /// The chain of node set `nodeSet`; tcp "" -> the set's TCP, base "" -> world coordinates.
    /// Throws simox::Exception when the set is unknown or not a chain (each node an ancestor of
    /// the next), when the base node belongs to the set, or for an unknown node name.
    static WorkspaceChain make(std::shared_ptr<const model::RobotModel> model, const std::string& nodeSet,
                               const std::string& tcp = "", const std::string& base = "");
    /// Adds the self-collision check: pairs between the bodies of the nodes of node sets
    /// `staticSet` and `dynamicSet` in `world` (a world of this chain's model).
    void setCollisionCheck(collision::CollisionWorldPtr world, const std::string& staticSet,
                           const std::string& dynamicSet);
    /// The same with the two groups given as nodes (named for the file's collision set fields).
    void setCollisionCheck(collision::CollisionWorldPtr world, const std::vector<model::NodeIndex>& staticNodes,
                           const std::vector<model::NodeIndex>& dynamicNodes, const std::string& staticName,
                           const std::string& dynamicName);

    /// The TCP pose in the map's frame: G_base^-1 G_tcp (or G_tcp without base).
    Pose relativeTcpPose(const model::RobotData& data) const;
    /// The info fields that describe the chain (robot type, set, limits, tcp, base, collision sets).
    WorkspaceInfo describe(MapKind kind) const;
};

struct FillProgress
{
    std::uint64_t samplesDone = 0;  ///< of this process
    std::uint64_t samplesTotal = 0; ///< of this process
    std::uint64_t cellsFilled = 0;  ///< so far, estimated from the blocks already merged (0: unknown)
};

struct FillRequest
{
    std::uint64_t samples = 0;     ///< poses to add (over all ranks)
    std::uint64_t seed = 0;
    int threads = 1;               ///< 0: std::thread::hardware_concurrency()
    bool checkSelfCollisions = false; ///< needs chain.world
    int maxCollisionRetries = 1000;
    std::uint64_t blockSize = 1024; ///< samples per seeded block (part of the result's identity)
    bool adjustOnOverflow = true;
    /// This process fills blocks b with b % shareCount == shareIndex (MPI ranks).
    int shareIndex = 0;
    int shareCount = 1;
    /// Called from the filling threads, at most every few thousand samples (serialised).
    std::function<void(const FillProgress&)> progress;
    /// Set to true from anywhere to stop early (the samples done so far are kept).
    const std::atomic<bool>* cancel = nullptr;
};

struct FillResult
{
    std::uint64_t posesAdded = 0;
    std::uint64_t collisionConfigs = 0; ///< rejected samples
    std::uint64_t failedSamples = 0;    ///< no collision-free configuration within the retries
    Vector6f achievedMin{}, achievedMax{};
    bool any = false;                   ///< achievedMin/Max are valid
};

/// The exact counts of this process's share of the samples (threads summed). The building
/// block of fillReachability and of the MPI reduction.
SIMOX_CORE_EXPORT CountGrid countPoses(const WorkspaceChain& chain, const WorkspaceGridSpec& spec,
                                       const FillRequest& request, FillResult& result);

/// Adds the request's poses to a reachability map (counts summed, then the 255 rule, see
/// applyCounts) and updates info's counters and achieved bounds.
SIMOX_CORE_EXPORT FillResult fillReachability(const WorkspaceChain& chain, WorkspaceMap& map,
                                              const FillRequest& request);

/// The manipulability variant: every sample's entry round(255 min(1, m / maxManipulability)),
/// at least 1; each cell keeps the maximum. Threads fill their own maps, merged by maximum.
SIMOX_CORE_EXPORT WorkspaceMap manipulabilityPoses(const WorkspaceChain& chain, const WorkspaceGridSpec& spec,
                                                   const ManipulabilityOptions& measure, float maxManipulability,
                                                   const FillRequest& request, FillResult& result);
SIMOX_CORE_EXPORT FillResult fillManipulability(const WorkspaceChain& chain, WorkspaceMap& map,
                                                const ManipulabilityOptions& measure, const FillRequest& request);

/// Updates a map's info after adding poses (loops, rejections, achieved bounds).
SIMOX_CORE_EXPORT void recordFill(WorkspaceMap& map, const FillResult& result);

/// The entry of a manipulability value (spec 1.10).
SIMOX_CORE_EXPORT std::uint8_t manipulabilityEntry(double quality, float maxManipulability);

/// Simox's checkForParameters: `samples` random configurations, the min and max of x widened by
/// 20 % (translation) or 5 % (rotation) of the range; the largest manipulability when `measure`
/// is given. Deterministic for a seed.
struct ParameterEstimate
{
    Vector6f minBounds{}, maxBounds{};
    float maxManipulability = 0;
};
SIMOX_CORE_EXPORT ParameterEstimate estimateParameters(const WorkspaceChain& chain, int samples, std::uint64_t seed,
                                                       OrientationType orientation = OrientationType::Hopf,
                                                       const ManipulabilityOptions* measure = nullptr);

/// Bytes a fill of `spec` could need at most with `threads` threads (the map plus a count grid
/// per thread, every block allocated) and the bytes this machine has available (0: unknown).
SIMOX_CORE_EXPORT std::uint64_t worstCaseFillBytes(const WorkspaceGridSpec& spec, int threads, MapKind kind);
using simox::availableMemoryBytes; // simox/core/available_memory.hpp
/// Throws simox::Exception saying how much memory the grid would need when that is more than
/// available (or more than `limitBytes` when given).
SIMOX_CORE_EXPORT void checkMemory(const WorkspaceGridSpec& spec, int threads, MapKind kind,
                                   std::uint64_t limitBytes = 0);

/// The random generator of block `block` of a fill with `seed`.
SIMOX_CORE_EXPORT std::uint64_t blockSeed(std::uint64_t seed, std::uint64_t block);

} // namespace simox::workspace
