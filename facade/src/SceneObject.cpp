#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <iostream>
#include <simox/math/pose.hpp>
#include <sstream>

namespace VirtualRobot
{

SceneObject::SceneObject(std::string name, VisualizationNodePtr visualization,
                         CollisionModelPtr collisionModel, const Physics& physics)
    : name_(std::move(name)), physics_(physics)
{
    setVisualization(std::move(visualization));
    setCollisionModel(std::move(collisionModel));
}

SceneObject::~SceneObject()
{
    detachGeometry();
}

void SceneObject::detachGeometry()
{
    const bool ownsCollision = collisionModel_ && collisionModel_->getOwner() == this;
    const bool ownsVisualization = visualization_ && visualization_->getOwner() == this;
    if (!ownsCollision && !ownsVisualization)
        return;
    const Eigen::Matrix4f pose = getGlobalPose();
    if (ownsCollision)
        collisionModel_->detach(pose);
    if (ownsVisualization)
        visualization_->detach(pose);
}

Eigen::Matrix4f SceneObject::getGlobalPose() const
{
    return globalPose_;
}

void SceneObject::setGlobalPose(const Eigen::Matrix4f& pose)
{
    globalPose_ = pose;
}

void SceneObject::setCollisionModel(CollisionModelPtr model)
{
    // A model follows one owner; sharing one would move it with both.
    if (model && model->getOwner() && model->getOwner() != this)
        model = model->clone();
    if (collisionModel_ && collisionModel_->getOwner() == this && collisionModel_ != model)
        collisionModel_->detach(getGlobalPose());
    collisionModel_ = std::move(model);
    if (collisionModel_)
        collisionModel_->attachTo(this);
}

void SceneObject::setVisualization(VisualizationNodePtr visualization)
{
    if (visualization && visualization->getOwner() && visualization->getOwner() != this)
        visualization = visualization->clone();
    if (visualization_ && visualization_->getOwner() == this && visualization_ != visualization)
        visualization_->detach(getGlobalPose());
    visualization_ = std::move(visualization);
    if (visualization_)
        visualization_->attachTo(this);
}

VisualizationNodePtr SceneObject::getVisualization(VisualizationType type) const
{
    if (type == Full)
        return visualization_;
    return collisionModel_ ? collisionModel_->getVisualization() : nullptr;
}

Eigen::Vector3f SceneObject::getCoMGlobal() const
{
    return toGlobalCoordinateSystemVec(getCoMLocal());
}

Eigen::Matrix4f SceneObject::toLocalCoordinateSystem(const Eigen::Matrix4f& poseGlobal) const
{
    return simox::math::toMatrix4f(simox::math::fromMatrix4f(getGlobalPose()).inverse() *
                                   simox::math::fromMatrix4f(poseGlobal));
}

Eigen::Vector3f SceneObject::toLocalCoordinateSystemVec(const Eigen::Vector3f& positionGlobal) const
{
    const Eigen::Matrix4f g = getGlobalPose();
    return g.block<3, 3>(0, 0).transpose() * (positionGlobal - g.block<3, 1>(0, 3));
}

Eigen::Matrix4f SceneObject::toGlobalCoordinateSystem(const Eigen::Matrix4f& poseLocal) const
{
    return getGlobalPose() * poseLocal;
}

Eigen::Vector3f SceneObject::toGlobalCoordinateSystemVec(const Eigen::Vector3f& positionLocal) const
{
    const Eigen::Matrix4f g = getGlobalPose();
    return g.block<3, 3>(0, 0) * positionLocal + g.block<3, 1>(0, 3);
}

Eigen::Matrix4f SceneObject::getTransformationTo(const SceneObject& other) const
{
    return toLocalCoordinateSystem(other.getGlobalPose());
}

std::string SceneObject::toString() const
{
    std::ostringstream s;
    const Eigen::Vector3f p = getGlobalPosition();
    s << "SceneObject <" << name_ << "> at (" << p.transpose() << ") mm";
    if (collisionModel_)
        s << ", collision model with " << collisionModel_->getTriMeshModel()->numberOfTriangles()
          << " triangles";
    if (physics_.massKg > 0.0f)
        s << ", " << physics_.toString();
    return s.str();
}

void SceneObject::print() const
{
    std::cout << toString() << '\n';
}

} // namespace VirtualRobot
