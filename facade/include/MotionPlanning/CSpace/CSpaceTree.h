#pragma once
// Saba::CSpaceTree: the nodes of one tree a planner grew, for pictures (addTree) and tests.

#include <MotionPlanning/Saba.h>
#include <VirtualRobot/export.h>

#include <simox/planning/planner_data.hpp>

#include <Eigen/Core>

#include <vector>

namespace Saba
{

struct CSpaceNode
{
    Eigen::VectorXf configuration;
    int parentID = -1; ///< -1 for a root
    unsigned int ID = 0;
};

class SIMOX_FACADE_EXPORT CSpaceTree
{
  public:
    explicit CSpaceTree(CSpacePtr cspace) : cspace_(std::move(cspace)) {}

    /// The vertices of tree `tree` of the engine's planner data, parents renumbered.
    static CSpaceTreePtr fromPlannerData(CSpacePtr cspace, const simox::planning::PlannerData& data,
                                         int tree);

    unsigned int getNrOfNodes() const { return static_cast<unsigned int>(nodes_.size()); }
    /// Throws VirtualRobotException for an id out of range.
    const CSpaceNode& getNode(unsigned int id) const;
    const std::vector<CSpaceNode>& getNodes() const { return nodes_; }
    CSpacePtr getCSpace() const { return cspace_; }
    /// The configurations from the node's root to the node.
    CSpacePathPtr getPathToNode(unsigned int id) const;

  private:
    CSpacePtr cspace_;
    std::vector<CSpaceNode> nodes_;
};

} // namespace Saba
