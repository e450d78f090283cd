#include <VirtualRobot/Visualization/OSGVisualization/OSGVisualization.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/plugins/osg/osg_scene_graph.hpp>

namespace VirtualRobot
{
namespace
{

/// The nodes as a DrawList at their current poses: one mesh item per node (even an empty one,
/// so items and nodes keep their order for updates), then the frames of nodes that show them.
simox::visualization::DrawList toDrawList(const std::vector<VisualizationNodePtr>& nodes)
{
    constexpr double kAxisLength = 50.0; // mm at scaling 1, as the scene builders draw frames
    simox::visualization::DrawList list;
    for (const VisualizationNodePtr& node : nodes)
    {
        if (!node)
            continue;
        simox::visualization::MeshItem mesh;
        mesh.mesh = node->getTriMeshModel();
        mesh.pose = Eigen::Isometry3d(node->getGlobalPose().cast<double>());
        mesh.name = node->getName();
        list.meshes.push_back(std::move(mesh));
        if (node->hasCoordinateSystem())
        {
            simox::visualization::FrameItem frame;
            frame.pose = Eigen::Isometry3d(node->getGlobalPose().cast<double>());
            frame.length = kAxisLength * node->getCoordinateSystemScaling();
            frame.label = node->getCoordinateSystemText();
            list.frames.push_back(std::move(frame));
        }
    }
    return list;
}

} // namespace

OSGVisualization::OSGVisualization(std::vector<VisualizationNodePtr> nodes) : Visualization(std::move(nodes)) {}

OSGVisualization::~OSGVisualization() = default;

std::shared_ptr<OSGVisualization> OSGVisualization::create(const std::vector<VisualizationNodePtr>& nodes)
{
    return std::make_shared<OSGVisualization>(nodes);
}

osg::Node* OSGVisualization::getOSGVisualization()
{
    if (!root_)
        root_ = simox::osgviz::toSceneGraph(toDrawList(nodes_));
    return root_.get();
}

void OSGVisualization::update()
{
    if (!root_)
        return; // built on first use, at the then current poses
    const simox::visualization::DrawList list = toDrawList(nodes_);
    if (simox::osgviz::updateTransforms(*root_, list))
        return;
    // The items changed (a node started showing its axes): rebuild below the same group, so
    // parents that hold getOSGVisualization() see the change.
    osg::ref_ptr<osg::Node> rebuilt = simox::osgviz::toSceneGraph(list);
    osg::Group* group = root_->asGroup();
    osg::Group* source = rebuilt->asGroup();
    group->removeChildren(0, group->getNumChildren());
    for (unsigned int i = 0; i < source->getNumChildren(); ++i)
        group->addChild(source->getChild(i));
}

} // namespace VirtualRobot
