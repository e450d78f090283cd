#pragma once
// The manual's base-placement grid (3.2.6, spec 1.11): a 2-D int grid of candidate base
// positions filled from a reachability map at a grasp, with the grasps that made each cell.

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/Workspace/WorkspaceRepresentation.h>
#include <VirtualRobot/export.h>

#include <simox/workspace/workspace_grid.hpp>

#include <memory>
#include <random>
#include <vector>

namespace VirtualRobot
{

class WorkspaceGrid;
using WorkspaceGridPtr = std::shared_ptr<WorkspaceGrid>;

class SIMOX_FACADE_EXPORT WorkspaceGrid
{
  public:
    WorkspaceGrid(float minX, float maxX, float minY, float maxY, float discretizeSize);

    /// Re-centres the grid at (x, y).
    void setGridPosition(float x, float y);

    /// Marks the base positions from which `ws` reaches the grasp: the robot's global pose is set
    /// to identity meanwhile (and restored), the map cut at the grasp's TCP pose, and each cut
    /// cell's pose T (relative to baseRobotNode) proposes G_grasp * T^-1. False when nothing of
    /// the cut is reachable.
    bool fillGridData(WorkspaceRepresentationPtr ws, ManipulationObjectPtr object, GraspPtr grasp,
                      RobotNodePtr baseRobotNode);
    bool fillGridData(WorkspaceRepresentationPtr ws, const Eigen::Matrix4f& graspGlobal, GraspPtr grasp,
                      RobotNodePtr baseRobotNode);

    /// A random cell with entry >= minEntry (up to maxLoops tries): its centre and one of its grasps.
    bool getRandomPos(int minEntry, float& storeXGlobal, float& storeYGlobal, GraspPtr& storeGrasp, int maxLoops = 50);
    bool getRandomPos(int minEntry, float& storeXGlobal, float& storeYGlobal, std::vector<GraspPtr>& storeGrasps,
                      int maxLoops = 50);

    int getEntry(float x, float y) const;
    int getCellEntry(int cellX, int cellY) const;
    std::vector<GraspPtr> getGrasps(int cellX, int cellY) const;
    int getMaxEntry() const;
    int getCellsX() const { return grid_.cellsX(); }
    int getCellsY() const { return grid_.cellsY(); }
    void getExtends(float& storeMinX, float& storeMaxX, float& storeMinY, float& storeMaxY) const;
    void reset();
    void setRandomSeed(std::uint64_t seed) { random_.seed(seed); }

    /// One grid holding the maximum of all (same geometry required).
    static WorkspaceGridPtr MergeWorkspaceGrids(const std::vector<WorkspaceGridPtr>& grids);

    const simox::workspace::WorkspaceGrid& grid() const { return grid_; }

  private:
    int graspId(const GraspPtr& grasp);
    simox::workspace::WorkspaceGrid grid_;
    std::vector<GraspPtr> grasps_;
    std::mt19937_64 random_{0};
};

} // namespace VirtualRobot
