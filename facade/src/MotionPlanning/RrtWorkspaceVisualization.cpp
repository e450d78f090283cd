#include <MotionPlanning/Visualization/RrtWorkspaceVisualization.h>

#include <MotionPlanning/CSpace/CSpace.h>
#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/visualization/planning_drawing.hpp>

#include <iostream>

namespace Saba
{
RrtWorkspaceVisualization::RrtWorkspaceVisualization(VirtualRobot::RobotPtr robot_,
                                                     CSpacePtr cspace_, const std::string& TCPName)
    : robot(std::move(robot_)), cspace(std::move(cspace_))
{
    if (!robot || !cspace)
        throw VirtualRobot::VirtualRobotException(
            "RrtWorkspaceVisualization: expected a robot and a CSpace, got null");
    robotNodeSet = cspace->getRobotNodeSet();
    init();
    setTCPName(TCPName);
}

RrtWorkspaceVisualization::RrtWorkspaceVisualization(VirtualRobot::RobotPtr robot_,
                                                     VirtualRobot::RobotNodeSetPtr robotNodeSet_,
                                                     const std::string& TCPName)
    : robot(std::move(robot_)), robotNodeSet(std::move(robotNodeSet_))
{
    if (!robot || !robotNodeSet)
        throw VirtualRobot::VirtualRobotException(
            "RrtWorkspaceVisualization: expected a robot and a robot node set, got null");
    init();
    setTCPName(TCPName);
}

RrtWorkspaceVisualization::~RrtWorkspaceVisualization() = default;

void RrtWorkspaceVisualization::init()
{
    // The node set's joints in the robot's model (by name, so a clone or another instance of the
    // same robot works as well as the CSpace's own).
    for (const VirtualRobot::RobotNodePtr& node : robotNodeSet->getAllRobotNodes())
    {
        const simox::model::NodeIndex index = robot->model().findNode(node->getName());
        if (index == simox::model::kNoIndex)
            throw VirtualRobot::VirtualRobotException("RrtWorkspaceVisualization: robot '" +
                                                      robot->getName() + "' has no node '" +
                                                      node->getName() + "' of node set '" +
                                                      robotNodeSet->getName() + "'");
        joints_.push_back(index);
    }
    colors[eRed] = {1.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.5f};
    colors[eGreen] = {0.0f, 1.0f, 0.0f, 0.5f, 0.5f, 0.5f};
    colors[eBlue] = {0.0f, 0.0f, 1.0f, 0.5f, 0.5f, 0.5f};
    colors[eCustom] = {1.0f, 1.0f, 0.0f, 0.5f, 0.5f, 0.5f};
}

void RrtWorkspaceVisualization::reset()
{
    drawList_ = {};
    ++revision_;
}

void RrtWorkspaceVisualization::setTCPName(const std::string& TCPName)
{
    tcpName_ = TCPName;
    tcp_ = robot->model().findNode(TCPName);
    if (tcp_ == simox::model::kNoIndex)
        std::cerr << "RrtWorkspaceVisualization: robot '" << robot->getName() << "' has no node '"
                  << TCPName << "' (nothing will be drawn)\n";
}

void RrtWorkspaceVisualization::setPathStyle(float lineSize, float nodeSize, float renderComplexity)
{
    pathLineSize = lineSize;
    pathNodeSize = nodeSize;
    pathRenderComplexity = renderComplexity;
}

void RrtWorkspaceVisualization::setTreeStyle(float lineSize, float nodeSize, float renderComplexity)
{
    treeLineSize = lineSize;
    treeNodeSize = nodeSize;
    treeRenderComplexity = renderComplexity;
}

void RrtWorkspaceVisualization::setCustomColor(float nodeR, float nodeG, float nodeB, float lineR,
                                               float lineG, float lineB)
{
    colors[eCustom] = {nodeR, nodeG, nodeB, lineR, lineG, lineB};
}

bool RrtWorkspaceVisualization::ready(long dimension) const
{
    if (tcp_ == simox::model::kNoIndex)
        return false;
    if (dimension != static_cast<long>(joints_.size()))
    {
        std::cerr << "RrtWorkspaceVisualization: expected configurations of " << joints_.size()
                  << " values (node set '" << robotNodeSet->getName() << "'), got " << dimension
                  << "\n";
        return false;
    }
    return true;
}

simox::planning::State RrtWorkspaceVisualization::toState(const Eigen::VectorXf& config) const
{
    // The CSpace's rule for float configurations (a value within float rounding of a bound is on it).
    return cspace ? cspace->toState(config) : simox::planning::State(config.cast<double>());
}

bool RrtWorkspaceVisualization::addCSpacePath(CSpacePathPtr path, ColorSet colorSet)
{
    if (!path)
        return false;
    const simox::planning::Path states = path->toEnginePath();
    if (!states.empty() && !ready(states.front().size()))
        return false;
    if (tcp_ == simox::model::kNoIndex)
        return false;
    const RenderColors& c = colors[colorSet];
    simox::visualization::PathStyle style;
    style.lineColor = {c.lineR, c.lineG, c.lineB, 1.0f};
    style.lineWidth = pathLineSize;
    style.nodeColor = {c.nodeR, c.nodeG, c.nodeB, 1.0f};
    style.nodeRadius = pathNodeSize;
    simox::visualization::addTcpTrace(drawList_, robot->model(), robot->data(), joints_, tcp_,
                                      states, style);
    ++revision_;
    return true;
}

bool RrtWorkspaceVisualization::addTree(CSpaceTreePtr tree, ColorSet colorSet)
{
    if (!tree || tcp_ == simox::model::kNoIndex)
        return false;
    const std::vector<CSpaceNode>& nodes = tree->getNodes();
    simox::planning::PlannerData data;
    data.vertices.reserve(nodes.size());
    for (const CSpaceNode& node : nodes)
    {
        if (!ready(node.configuration.size()))
            return false;
        if (node.parentID < -1 || node.parentID >= static_cast<int>(nodes.size()))
        {
            std::cerr << "RrtWorkspaceVisualization: tree node " << node.ID << " has parent "
                      << node.parentID << ", expected -1 or an id below " << nodes.size() << "\n";
            return false;
        }
        simox::planning::PlannerData::Vertex vertex;
        vertex.state = toState(node.configuration);
        vertex.parent = node.parentID;
        data.vertices.push_back(std::move(vertex));
    }
    const RenderColors& c = colors[colorSet];
    simox::visualization::TreeStyle style;
    style.lineColors = {{c.lineR, c.lineG, c.lineB, 1.0f}};
    style.lineWidth = treeLineSize;
    style.nodeColors = {{c.nodeR, c.nodeG, c.nodeB, 1.0f}};
    style.nodeRadius = treeNodeSize;
    simox::visualization::addPlannerTree(drawList_, robot->model(), robot->data(), joints_, tcp_,
                                         data, style);
    ++revision_;
    return true;
}

bool RrtWorkspaceVisualization::addConfiguration(const Eigen::VectorXf& c, ColorSet colorSet,
                                                 float nodeSizeFactor)
{
    if (!ready(c.size()))
        return false;
    const RenderColors& rc = colors[colorSet];
    simox::visualization::addConfigurationMarker(drawList_, robot->model(), robot->data(), joints_,
                                                 tcp_, toState(c), {rc.nodeR, rc.nodeG, rc.nodeB, 1.0f},
                                                 pathNodeSize * nodeSizeFactor);
    ++revision_;
    return true;
}

} // namespace Saba
