#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>

namespace VirtualRobot
{

CollisionModel::CollisionModel(std::shared_ptr<const simox::geometry::TriMesh> mesh,
                               std::string name)
    : mesh_(mesh ? std::move(mesh) : std::make_shared<const simox::geometry::TriMesh>()),
      name_(std::move(name)), visualization_(std::make_shared<VisualizationNode>(mesh_, name_))
{
}

CollisionModel::~CollisionModel() = default;

Eigen::Matrix4f CollisionModel::getGlobalPose() const
{
    return owner_ ? owner_->getGlobalPose() : pose_;
}

void CollisionModel::setGlobalPose(const Eigen::Matrix4f& pose)
{
    if (owner_)
        return;
    pose_ = pose;
    visualization_->setGlobalPose(pose);
}

CollisionModelPtr CollisionModel::clone() const
{
    auto copy = std::make_shared<CollisionModel>(mesh_, name_);
    copy->setGlobalPose(getGlobalPose());
    return copy;
}

void CollisionModel::attachTo(const SceneObject* owner)
{
    owner_ = owner;
    visualization_->attachTo(owner);
}

void CollisionModel::detach(const Eigen::Matrix4f& lastPose)
{
    owner_ = nullptr;
    pose_ = lastPose;
    visualization_->detach(lastPose);
}

} // namespace VirtualRobot
