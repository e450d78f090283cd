#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>

namespace VirtualRobot
{

namespace
{
std::shared_ptr<const simox::geometry::TriMesh>
orEmpty(std::shared_ptr<const simox::geometry::TriMesh> mesh)
{
    return mesh ? std::move(mesh) : std::make_shared<const simox::geometry::TriMesh>();
}
} // namespace

VisualizationNode::VisualizationNode(std::shared_ptr<const simox::geometry::TriMesh> mesh,
                                     std::string name)
    : mesh_(orEmpty(std::move(mesh))), name_(std::move(name))
{
}

VisualizationNode::~VisualizationNode() = default;

Eigen::Matrix4f VisualizationNode::getGlobalPose() const
{
    return owner_ ? owner_->getGlobalPose() : pose_;
}

void VisualizationNode::setGlobalPose(const Eigen::Matrix4f& pose)
{
    if (!owner_)
        pose_ = pose;
}

void VisualizationNode::showCoordinateSystem(bool enable, float scaling, const std::string& text)
{
    showAxis_ = enable;
    axisScaling_ = scaling;
    axisText_ = text;
}

VisualizationNodePtr VisualizationNode::clone() const
{
    auto copy = std::make_shared<VisualizationNode>(mesh_, name_);
    copy->pose_ = getGlobalPose();
    copy->showCoordinateSystem(showAxis_, axisScaling_, axisText_);
    return copy;
}

void VisualizationNode::detach(const Eigen::Matrix4f& lastPose)
{
    owner_ = nullptr;
    pose_ = lastPose;
}

} // namespace VirtualRobot
