#pragma once
// Base placement (spec simox-algorithms.md 1.11): a 2-D int grid over candidate base positions,
// filled from a reachability map's cut at a grasp, with the grasps that made each cell.

#include <simox/core/export.hpp>
#include <simox/workspace/workspace_queries.hpp>

#include <random>
#include <vector>

namespace simox::workspace
{

class SIMOX_CORE_EXPORT WorkspaceGrid
{
  public:
    /// floor((max - min) / cell) + 1 cells per axis; throws for min >= max or cell <= 0.
    WorkspaceGrid(double minX, double maxX, double minY, double maxY, double cellSize);

    int cellsX() const { return nx_; }
    int cellsY() const { return ny_; }
    double minX() const { return minX_; }
    double minY() const { return minY_; }
    double maxX() const { return minX_ + extentX_; }
    double maxY() const { return minY_ + extentY_; }
    double cellSize() const { return cell_; }

    /// Re-centres the grid at (x, y), keeping its size.
    void setGridPosition(double x, double y);
    /// The cell of a position; false outside.
    bool cellOf(double x, double y, int& i, int& j) const;
    Eigen::Vector2d cellCentre(int i, int j) const;

    int cellEntry(int i, int j) const; ///< 0 outside
    int entry(double x, double y) const;
    /// The grasp ids linked to a cell.
    const std::vector<int>& cellGrasps(int i, int j) const;

    /// Sets a cell to max(existing, value); links `graspId` (>= 0) when value >= the stored value
    /// or value >= 100 (Simox's rule).
    void setCellEntry(int i, int j, int value, int graspId = -1);
    /// Every transformation T (sample pose in the base node's frame) proposes a base position
    /// graspPose * T^-1; its cell and, away from the border, its 8 neighbours are marked.
    void fill(const std::vector<CutTransformation>& transformations, const Pose& graspPose, int graspId = -1);

    /// Random cells (up to maxLoops) until one has entry >= minEntry; its centre and grasps.
    bool randomPosition(int minEntry, std::mt19937_64& random, double& x, double& y, std::vector<int>& grasps,
                        int maxLoops = 50) const;

    int maxEntry() const;
    /// Cells with entry >= minEntry.
    int cellsWithEntry(int minEntry) const;
    void clear();
    /// this = max(this, other) cell by cell, grasp lists joined (same geometry, checked).
    void merge(const WorkspaceGrid& other);
    const Eigen::MatrixXi& entries() const { return data_; }

  private:
    double minX_, minY_, extentX_, extentY_, cell_;
    int nx_, ny_;
    Eigen::MatrixXi data_;
    std::vector<std::vector<int>> grasps_;
};

} // namespace simox::workspace
