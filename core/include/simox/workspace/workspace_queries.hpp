#pragma once
// Queries and post-processing of a workspace map (spec simox-algorithms.md 1.10): sampling a
// reachable pose, 2-D cuts, hole filling, smoothing, volume information. Poses are in the map's
// base frame; the facade converts from global poses.

#include <simox/core/export.hpp>
#include <simox/workspace/workspace_map.hpp>

#include <Eigen/Core>

#include <optional>
#include <random>
#include <vector>

namespace simox::workspace
{

/// Draws random cells (up to `maxTries`) and returns the centre pose of the first non-zero one.
SIMOX_CORE_EXPORT std::optional<Pose> sampleReachablePose(const WorkspaceMap& map, std::mt19937_64& random,
                                                          int maxTries = 10000);

/// A 2-D slice at the reference's height and orientation: entries(i, j) at x = minX + (i+1/2) cell,
/// y = minY + (j+1/2) cell, over the map's x/y bounds.
struct WorkspaceCut2D
{
    Pose reference = Pose::Identity(); ///< in the map's base frame
    Eigen::MatrixXi entries;
    double minX = 0, maxX = 0, minY = 0, maxY = 0;
    double cellSize = 0;
    Eigen::Vector2d cellCentre(int i, int j) const
    {
        return {minX + (i + 0.5) * cellSize, minY + (j + 0.5) * cellSize};
    }
};

/// With sumAngles, each entry is the sum over all orientation cells at that position instead of
/// the entry at the reference's orientation. Throws for cellSize <= 0.
SIMOX_CORE_EXPORT WorkspaceCut2D createCut(const WorkspaceMap& map, const Pose& referenceInBase, double cellSize,
                                           bool sumAngles = false);

/// One non-zero cut cell as a pose (in the map's base frame) and its entry.
struct CutTransformation
{
    Pose transformation = Pose::Identity();
    int value = 0;
};
SIMOX_CORE_EXPORT std::vector<CutTransformation> cutTransformations(const WorkspaceCut2D& cut);

/// Every empty cell with at least `minNeighbors` non-zero face neighbours (12 in 6-D) gets the
/// rounded mean of those neighbours (decided on the map as it was before the call). Returns the
/// number of cells filled.
SIMOX_CORE_EXPORT std::uint64_t fillHoles(WorkspaceMap& map, int minNeighbors);

/// Manipulability smoothing: every cell with at least `minNeighbors` non-zero face neighbours
/// gets the rounded mean of itself (when non-zero) and those neighbours.
SIMOX_CORE_EXPORT void smooth(WorkspaceMap& map, int minNeighbors);

/// The map projected to 3-D: a voxel is filled when any of its orientation cells is non-zero,
/// a border voxel when it is filled and one of its 6 neighbours is empty or outside the grid.
struct VolumeInformation
{
    std::uint64_t filledVoxels = 0;
    std::uint64_t borderVoxels = 0;
    double filledVolumeM3 = 0;
    double borderVolumeM3 = 0;
};
SIMOX_CORE_EXPORT VolumeInformation computeVolumeInformation(const WorkspaceMap& map);

/// The x/y/z extent of the map's bounds (base frame).
SIMOX_CORE_EXPORT void workspaceExtends(const WorkspaceMap& map, Eigen::Vector3d& minBB, Eigen::Vector3d& maxBB);

} // namespace simox::workspace
