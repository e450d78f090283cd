#include <VirtualRobot/Visualization/CoinVisualization/CoinVisualization.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/math/pose.hpp>
#include <simox/plugins/coin/coin_runtime.hpp>
#include <simox/plugins/coin/coin_scene_graph.hpp>

#include <Inventor/nodes/SoSeparator.h>

namespace VirtualRobot
{

namespace
{
/// As the scene builders draw declared frames (DrawOptions::frameLength), times the node's scaling.
constexpr double kFrameLength = 50.0;
} // namespace

CoinVisualization::CoinVisualization(std::vector<VisualizationNodePtr> nodes)
    : Visualization(std::move(nodes))
{
}

CoinVisualization::~CoinVisualization()
{
    if (root_ != nullptr)
    {
        std::lock_guard<std::mutex> lock(simox::coin::coinMutex());
        root_->unref();
    }
}

std::shared_ptr<CoinVisualization>
CoinVisualization::create(const std::vector<VisualizationNodePtr>& nodes)
{
    return std::make_shared<CoinVisualization>(nodes);
}

simox::visualization::DrawList CoinVisualization::toDrawList() const
{
    simox::visualization::DrawList list;
    for (const VisualizationNodePtr& node : nodes_)
    {
        if (!node)
            continue;
        const Eigen::Isometry3d pose = simox::math::fromMatrix4f(node->getGlobalPose());
        if (!node->getTriMeshModel()->empty())
        {
            simox::visualization::MeshItem item;
            item.mesh = node->getTriMeshModel();
            item.pose = pose;
            item.name = node->getName();
            list.meshes.push_back(std::move(item));
        }
        if (node->hasCoordinateSystem())
        {
            simox::visualization::FrameItem frame;
            frame.pose = pose;
            frame.length = kFrameLength * node->getCoordinateSystemScaling();
            frame.label = node->getCoordinateSystemText();
            list.frames.push_back(std::move(frame));
        }
    }
    return list;
}

SoNode* CoinVisualization::getCoinVisualization()
{
    std::lock_guard<std::mutex> lock(simox::coin::coinMutex());
    simox::coin::initializeCoin();
    const simox::visualization::DrawList list = toDrawList();
    if (root_ == nullptr)
    {
        root_ = simox::coin::toSceneGraph(list);
        root_->ref();
    }
    else if (!simox::coin::updateTransforms(*root_, list))
    {
        // A node started or stopped showing its frame: same root, new children.
        SoSeparator* fresh = simox::coin::toSceneGraph(list);
        fresh->ref();
        root_->removeAllChildren();
        for (int i = 0; i < fresh->getNumChildren(); ++i)
            root_->addChild(fresh->getChild(i));
        fresh->unref();
    }
    return root_;
}

void CoinVisualization::updatePoses()
{
    if (root_ != nullptr)
        getCoinVisualization();
}

} // namespace VirtualRobot
