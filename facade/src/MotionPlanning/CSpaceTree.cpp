#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>

#include <VirtualRobot/VirtualRobotException.h>

#include <algorithm>
#include <map>

namespace Saba
{

CSpaceTreePtr CSpaceTree::fromPlannerData(CSpacePtr cspace,
                                          const simox::planning::PlannerData& data, int tree)
{
    auto result = std::make_shared<CSpaceTree>(std::move(cspace));
    std::map<long, int> renumbered;
    for (std::size_t i = 0; i < data.vertices.size(); ++i)
    {
        const auto& vertex = data.vertices[i];
        if (vertex.tree != tree)
            continue;
        CSpaceNode node;
        node.configuration = vertex.state.cast<float>();
        node.ID = static_cast<unsigned int>(result->nodes_.size());
        // Parents come before their children in planner data.
        auto parent = renumbered.find(vertex.parent);
        node.parentID = parent == renumbered.end() ? -1 : parent->second;
        renumbered[static_cast<long>(i)] = static_cast<int>(node.ID);
        result->nodes_.push_back(node);
    }
    return result;
}

const CSpaceNode& CSpaceTree::getNode(unsigned int id) const
{
    THROW_VR_EXCEPTION_IF(id >= nodes_.size(), "CSpaceTree::getNode: no node " +
                                                   std::to_string(id) + " of " +
                                                   std::to_string(nodes_.size()));
    return nodes_[id];
}

CSpacePathPtr CSpaceTree::getPathToNode(unsigned int id) const
{
    std::vector<Eigen::VectorXf> configs;
    for (int i = static_cast<int>(getNode(id).ID); i >= 0; i = nodes_[static_cast<std::size_t>(i)].parentID)
        configs.push_back(nodes_[static_cast<std::size_t>(i)].configuration);
    std::reverse(configs.begin(), configs.end());
    auto path = std::make_shared<CSpacePath>(cspace_);
    for (const Eigen::VectorXf& config : configs)
        path->addPoint(config);
    return path;
}

} // namespace Saba
