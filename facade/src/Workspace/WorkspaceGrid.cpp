#include <VirtualRobot/Workspace/WorkspaceGrid.h>

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/math/pose.hpp>

#include <algorithm>

namespace VirtualRobot
{

namespace ws = simox::workspace;

WorkspaceGrid::WorkspaceGrid(float minX, float maxX, float minY, float maxY, float discretizeSize)
    : grid_(minX, maxX, minY, maxY, discretizeSize)
{
}

void WorkspaceGrid::setGridPosition(float x, float y)
{
    grid_.setGridPosition(x, y);
}

int WorkspaceGrid::graspId(const GraspPtr& grasp)
{
    if (!grasp)
        return -1;
    const auto it = std::find(grasps_.begin(), grasps_.end(), grasp);
    if (it != grasps_.end())
        return static_cast<int>(it - grasps_.begin());
    grasps_.push_back(grasp);
    return static_cast<int>(grasps_.size() - 1);
}

bool WorkspaceGrid::fillGridData(WorkspaceRepresentationPtr ws, ManipulationObjectPtr object, GraspPtr grasp,
                                 RobotNodePtr baseRobotNode)
{
    if (!object || !grasp)
        throw VirtualRobotException("WorkspaceGrid::fillGridData: no object or no grasp");
    return fillGridData(std::move(ws), grasp->getTcpPoseGlobal(object->getGlobalPose()), grasp, std::move(baseRobotNode));
}

bool WorkspaceGrid::fillGridData(WorkspaceRepresentationPtr ws, const Eigen::Matrix4f& graspGlobal, GraspPtr grasp,
                                 RobotNodePtr baseRobotNode)
{
    if (!ws || !baseRobotNode)
        throw VirtualRobotException("WorkspaceGrid::fillGridData: no workspace or no base node");
    const RobotPtr robot = ws->getRobot();
    const Eigen::Matrix4f keep = robot->getGlobalPose();
    std::vector<WorkspaceRepresentation::WorkspaceCut2DTransformationPtr> ts;
    try
    {
        robot->setGlobalPose(Eigen::Matrix4f::Identity());
        const auto cut = ws->createCut(graspGlobal, static_cast<float>(grid_.cellSize()));
        ts = ws->createCutTransformations(cut, baseRobotNode);
    }
    catch (...)
    {
        robot->setGlobalPose(keep);
        throw;
    }
    robot->setGlobalPose(keep);
    std::vector<ws::CutTransformation> engine;
    for (const auto& t : ts)
        engine.push_back({simox::math::fromMatrix4f(t->transformation), t->value});
    grid_.fill(engine, simox::math::fromMatrix4f(graspGlobal), graspId(grasp));
    return !engine.empty();
}

bool WorkspaceGrid::getRandomPos(int minEntry, float& storeXGlobal, float& storeYGlobal, std::vector<GraspPtr>& storeGrasps,
                                 int maxLoops)
{
    double x = 0, y = 0;
    std::vector<int> ids;
    if (!grid_.randomPosition(minEntry, random_, x, y, ids, maxLoops))
        return false;
    storeXGlobal = static_cast<float>(x);
    storeYGlobal = static_cast<float>(y);
    storeGrasps.clear();
    for (int id : ids)
        storeGrasps.push_back(grasps_[static_cast<std::size_t>(id)]);
    return true;
}

bool WorkspaceGrid::getRandomPos(int minEntry, float& storeXGlobal, float& storeYGlobal, GraspPtr& storeGrasp, int maxLoops)
{
    std::vector<GraspPtr> grasps;
    if (!getRandomPos(minEntry, storeXGlobal, storeYGlobal, grasps, maxLoops))
        return false;
    storeGrasp = grasps.empty() ? nullptr : grasps[static_cast<std::size_t>(random_() % grasps.size())];
    return true;
}

int WorkspaceGrid::getEntry(float x, float y) const
{
    return grid_.entry(x, y);
}

int WorkspaceGrid::getCellEntry(int cellX, int cellY) const
{
    return grid_.cellEntry(cellX, cellY);
}

std::vector<GraspPtr> WorkspaceGrid::getGrasps(int cellX, int cellY) const
{
    std::vector<GraspPtr> out;
    for (int id : grid_.cellGrasps(cellX, cellY))
        out.push_back(grasps_[static_cast<std::size_t>(id)]);
    return out;
}

int WorkspaceGrid::getMaxEntry() const
{
    return grid_.maxEntry();
}

void WorkspaceGrid::getExtends(float& storeMinX, float& storeMaxX, float& storeMinY, float& storeMaxY) const
{
    storeMinX = static_cast<float>(grid_.minX());
    storeMaxX = static_cast<float>(grid_.maxX());
    storeMinY = static_cast<float>(grid_.minY());
    storeMaxY = static_cast<float>(grid_.maxY());
}

void WorkspaceGrid::reset()
{
    grid_.clear();
    grasps_.clear();
}

WorkspaceGridPtr WorkspaceGrid::MergeWorkspaceGrids(const std::vector<WorkspaceGridPtr>& grids)
{
    if (grids.empty() || !grids[0])
        throw VirtualRobotException("MergeWorkspaceGrids: no grids");
    auto out = std::make_shared<WorkspaceGrid>(*grids[0]);
    for (std::size_t i = 1; i < grids.size(); ++i)
    {
        if (!grids[i])
            throw VirtualRobotException("MergeWorkspaceGrids: grid " + std::to_string(i) + " is null");
        // Grasp ids of grid i become ids of the merged grid.
        const ws::WorkspaceGrid& remapped = grids[i]->grid_;
        ws::WorkspaceGrid relinked = remapped;
        relinked.clear();
        for (int x = 0; x < remapped.cellsX(); ++x)
            for (int y = 0; y < remapped.cellsY(); ++y)
            {
                const int e = remapped.cellEntry(x, y);
                if (remapped.cellGrasps(x, y).empty())
                    relinked.setCellEntry(x, y, e);
                for (int id : remapped.cellGrasps(x, y))
                    relinked.setCellEntry(x, y, e, out->graspId(grids[i]->grasps_[static_cast<std::size_t>(id)]));
            }
        out->grid_.merge(relinked);
    }
    return out;
}

} // namespace VirtualRobot
