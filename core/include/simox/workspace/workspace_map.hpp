#pragma once
// A 6-D workspace map as data, with no robot inside: the grid and its parametrisation, the
// counters, and the metadata Simox's binary file carries (spec simox-algorithms.md 1.10 and
// simox-xml-format.md 12). Filled by the free functions of workspace_fill.hpp.

#include <simox/core/export.hpp>
#include <simox/math/pose.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace simox::workspace
{

using Vector6f = std::array<float, 6>;
using Voxel = std::array<int, 6>;

/// How x[3..5] describe the orientation of a pose.
enum class OrientationType : std::uint8_t
{
    Hopf,              ///< Hopf coordinates (the default; files >= 2.8)
    EulerXYZ,          ///< Eigen eulerAngles(0,1,2) (files 2.6)
    EulerXYZExtrinsic, ///< the same angles stored reversed, (gamma, beta, alpha) (files 2.7)
    RPY                ///< roll, pitch, yaw (older files)
};

/// Reachability counts poses per cell; Manipulability keeps the best quality per cell.
enum class MapKind : std::uint8_t
{
    Reachability,
    Manipulability
};

/// Hopf coordinates of a rotation: h0, h1 in [0, 2 pi), h2 in [0, pi/2].
SIMOX_CORE_EXPORT Eigen::Vector3d hopfFromRotation(const Eigen::Matrix3d& rotation);
/// The inverse of hopfFromRotation.
SIMOX_CORE_EXPORT Eigen::Matrix3d rotationFromHopf(const Eigen::Vector3d& hopf);

/// x = (tx, ty, tz, o1, o2, o3) of a pose (mm, rad).
SIMOX_CORE_EXPORT Vector6f poseToVector(const Pose& pose, OrientationType type);
SIMOX_CORE_EXPORT Pose vectorToPose(const Vector6f& x, OrientationType type);

/// The grid: bounds, steps and voxel counts per dimension.
struct SIMOX_CORE_EXPORT WorkspaceGridSpec
{
    float stepTranslation = 0; ///< mm
    float stepRotation = 0;    ///< rad
    Vector6f minBounds{};
    Vector6f maxBounds{};
    Voxel numVoxels{};         ///< n_k = floor((max_k - min_k) / step) + 1
    OrientationType orientation = OrientationType::Hopf;

    /// Checks steps > 0 and min < max per dimension (simox::Exception "expected ..., got ...").
    static WorkspaceGridSpec make(float stepTranslation, float stepRotation, const Vector6f& minBounds,
                                  const Vector6f& maxBounds, OrientationType orientation = OrientationType::Hopf);

    std::uint64_t numberOfXyzCells() const
    {
        return std::uint64_t(numVoxels[0]) * std::uint64_t(numVoxels[1]) * std::uint64_t(numVoxels[2]);
    }
    std::uint64_t orientationBlockSize() const
    {
        return std::uint64_t(numVoxels[3]) * std::uint64_t(numVoxels[4]) * std::uint64_t(numVoxels[5]);
    }
    std::uint64_t numberOfCells() const { return numberOfXyzCells() * orientationBlockSize(); }

    /// The voxel of x (Simox's index rule with its two clamps, see VoxelIndexer); false when x
    /// lies outside.
    bool voxelOf(const Vector6f& x, Voxel& v) const;
    /// The centre of a voxel: min + (i + 1/2) * (max - min) / n (see docs/workspace.md).
    Vector6f cellCentre(const Voxel& v) const;
    std::uint64_t xyzIndex(const Voxel& v) const
    {
        return (std::uint64_t(v[0]) * std::uint64_t(numVoxels[1]) + std::uint64_t(v[1])) * std::uint64_t(numVoxels[2]) +
               std::uint64_t(v[2]);
    }
    std::uint64_t orientationIndex(const Voxel& v) const
    {
        return (std::uint64_t(v[3]) * std::uint64_t(numVoxels[4]) + std::uint64_t(v[4])) * std::uint64_t(numVoxels[5]) +
               std::uint64_t(v[5]);
    }
    bool operator==(const WorkspaceGridSpec& o) const;
};

/// Simox's index rule with the divisions done once: p_k = (x_k - min_k) * (n_k / (max_k - min_k))
/// (float), valid when -1.5 < p_k < n_k + 0.5, index clamp((int)p_k, 0, n_k - 1) (Simox's two
/// clamps: p in (-1.5, 0) is cell 0, p in [n, n + 0.5) is cell n - 1). NaN and infinities are
/// outside. WorkspaceGridSpec::voxelOf, the fills and the queries all index through this.
struct SIMOX_CORE_EXPORT VoxelIndexer
{
    std::array<float, 6> min{}, scale{}, upper{};
    std::array<int, 6> n{};
    Voxel stride{}; ///< xyz index = sum v_k stride_k (k < 3); orientation index likewise (k >= 3)

    VoxelIndexer() = default;
    explicit VoxelIndexer(const WorkspaceGridSpec& spec);

    bool voxelOf(const Vector6f& x, Voxel& v) const
    {
        bool inside = true;
        for (std::size_t k = 0; k < 6; ++k)
        {
            const float p = (x[k] - min[k]) * scale[k];
            inside &= (p > -1.5f) & (p < upper[k]);
            // Clamped before the conversion so that NaN or a huge p never reaches the int cast.
            const float c = p > 0.0f ? (p < float(n[k] - 1) ? p : float(n[k] - 1)) : 0.0f;
            v[k] = static_cast<int>(c);
        }
        return inside;
    }
    std::uint64_t xyzIndex(const Voxel& v) const
    {
        return std::uint64_t(v[0]) * std::uint64_t(stride[0]) + std::uint64_t(v[1]) * std::uint64_t(stride[1]) +
               std::uint64_t(v[2]);
    }
    std::uint64_t orientationIndex(const Voxel& v) const
    {
        return std::uint64_t(v[3]) * std::uint64_t(stride[3]) + std::uint64_t(v[4]) * std::uint64_t(stride[4]) +
               std::uint64_t(v[5]);
    }
};

/// What the map was built from and how (the header of Simox's file).
struct SIMOX_CORE_EXPORT WorkspaceInfo
{
    MapKind kind = MapKind::Reachability;
    std::string robotType;
    std::string nodeSet;
    std::vector<std::pair<float, float>> jointLimits; ///< lo, hi per joint of the set
    std::string tcp;
    std::string base;                 ///< "" -> world coordinates
    std::string staticCollisionSet;   ///< "" -> not set
    std::string dynamicCollisionSet;  ///< "" -> not set
    std::int64_t buildUpLoops = 0;    ///< poses added
    std::int64_t collisionConfigs = 0; ///< samples rejected for self-collision
    Vector6f achievedMin{};           ///< of the poses added (meaningful when buildUpLoops > 0)
    Vector6f achievedMax{};
    // Manipulability's custom block.
    std::string measureName;
    bool considerJointLimits = false;
    float maxManipulability = 1.0f;
    bool considerSelfDistance = false;
    std::string selfDistanceStatic, selfDistanceDynamic;
    float selfDistanceAlpha = 0, selfDistanceBeta = 0;
};

/// The cells: one byte per 6-D cell, each (x,y,z) cell owning a lazily allocated block of
/// n3*n4*n5 bytes. Copyable (deep copy).
class SIMOX_CORE_EXPORT WorkspaceMap
{
  public:
    WorkspaceMap() = default;
    explicit WorkspaceMap(const WorkspaceGridSpec& spec, WorkspaceInfo info = {});
    WorkspaceMap(const WorkspaceMap& other);
    WorkspaceMap& operator=(const WorkspaceMap& other);
    WorkspaceMap(WorkspaceMap&&) noexcept = default;
    WorkspaceMap& operator=(WorkspaceMap&&) noexcept = default;

    const WorkspaceGridSpec& spec() const { return spec_; }
    const WorkspaceInfo& info() const { return info_; }
    WorkspaceInfo& info() { return info_; }

    std::uint8_t get(const Voxel& v) const;
    std::uint8_t get(std::uint64_t xyz, std::uint64_t orientation) const
    {
        const auto& b = blocks_[xyz];
        return b ? b[orientation] : 0;
    }
    void set(const Voxel& v, std::uint8_t value);
    void set(std::uint64_t xyz, std::uint64_t orientation, std::uint8_t value);
    /// The block of an (x,y,z) cell, or null when nothing was stored there.
    const std::uint8_t* block(std::uint64_t xyz) const { return blocks_[xyz].get(); }
    std::uint8_t* blockForWriting(std::uint64_t xyz);

    /// Simox's addPose for one cell: +1 up to 255; at 255 with adjustOnOverflow every cell > 1 is
    /// halved first (minimum 1). Returns the new entry.
    std::uint8_t increment(const Voxel& v, bool adjustOnOverflow = true);
    /// Every entry greater than 1 halved (floor, minimum 1).
    void halveEntries();
    /// Every non-zero entry set to 1.
    void binarize();
    /// All entries 0, blocks freed; the counters of info() reset.
    void clear();

    /// The largest entry.
    std::uint8_t maxEntry() const;
    /// Number of non-zero 6-D cells.
    std::uint64_t filledCells() const;
    /// Number of (x,y,z) cells with a block (bytes in use = this * orientationBlockSize()).
    std::uint64_t allocatedBlocks() const;

    /// Cell-for-cell equality of the entries (not of info()).
    bool sameEntries(const WorkspaceMap& other) const;

    /// The entry at a pose given in the map's base frame (0 outside the grid).
    std::uint8_t entry(const Pose& poseInBase) const;
    bool isReachable(const Pose& poseInBase) const { return entry(poseInBase) > 0; }

  private:
    WorkspaceGridSpec spec_;
    VoxelIndexer indexer_;
    WorkspaceInfo info_;
    std::vector<std::unique_ptr<std::uint8_t[]>> blocks_;
};

/// Exact counts per cell (32 bit), what threads and ranks fill and sum; turned into a map's
/// bytes by applyCounts. Lazily allocated per (x,y,z) cell like WorkspaceMap.
class SIMOX_CORE_EXPORT CountGrid
{
  public:
    explicit CountGrid(const WorkspaceGridSpec& spec);
    const WorkspaceGridSpec& spec() const { return spec_; }
    void add(const Voxel& v, std::uint32_t n = 1)
    {
        std::uint32_t* b = blockForWriting(spec_.xyzIndex(v));
        b[spec_.orientationIndex(v)] += n;
    }
    std::uint32_t* blockForWriting(std::uint64_t xyz);
    const std::uint32_t* block(std::uint64_t xyz) const { return blocks_[xyz].get(); }
    /// this += other (same spec, checked).
    void merge(const CountGrid& other);
    /// The same for the (x,y,z) cells [begin, end) only: threads may merge disjoint ranges of
    /// one grid at once.
    void merge(const CountGrid& other, std::uint64_t begin, std::uint64_t end);
    std::uint64_t numberOfXyzCells() const { return blocks_.size(); }

  private:
    WorkspaceGridSpec spec_;
    std::vector<std::unique_ptr<std::uint32_t[]>> blocks_;
};

/// Adds exact counts to a reachability map's entries: per cell total = entry + count; then,
/// with adjustOnOverflow, every cell > 1 is halved (minimum 1) as often as needed for the largest
/// to fit in 255; without it the totals are clamped at 255. The result depends only on the
/// totals, so any split of the samples over threads or ranks gives the same map.
SIMOX_CORE_EXPORT void applyCounts(WorkspaceMap& map, const CountGrid& counts, bool adjustOnOverflow = true);

/// Cell-wise maximum (manipulability maps): map = max(map, other). Same spec (checked).
SIMOX_CORE_EXPORT void mergeMax(WorkspaceMap& map, const WorkspaceMap& other);

} // namespace simox::workspace
