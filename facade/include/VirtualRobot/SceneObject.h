#pragma once

#include <Eigen/Core>
#include <VirtualRobot/Physics.h>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/visualization/model_drawing.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// Anything with a pose and optionally visual and collision geometry: robots, robot nodes,
/// sensors, obstacles, manipulation objects.
///
/// Free objects store their pose; robot nodes and sensors read theirs from the robot's joint
/// state (they override getGlobalPose()). The visualization and collision model attached to an
/// object follow its pose.
class SIMOX_FACADE_EXPORT SceneObject : public std::enable_shared_from_this<SceneObject>
{
  public:
    /// Which geometry (the engine's drawing speaks the same type).
    using VisualizationType = simox::visualization::GeometryKind;
    static constexpr VisualizationType Full = VisualizationType::Full; ///< the visual mesh
    static constexpr VisualizationType Collision = VisualizationType::Collision; ///< the collision mesh
    /// The collision mesh (Simox draws its triangles; viewers may style it).
    static constexpr VisualizationType CollisionData = VisualizationType::CollisionData;
    using Physics = VirtualRobot::Physics;

    explicit SceneObject(std::string name, VisualizationNodePtr visualization = {},
                         CollisionModelPtr collisionModel = {}, const Physics& physics = {});
    virtual ~SceneObject();
    SceneObject(const SceneObject&) = delete;
    SceneObject& operator=(const SceneObject&) = delete;

    const std::string& getName() const { return name_; }
    virtual void setName(const std::string& name) { name_ = name; }

    virtual Eigen::Matrix4f getGlobalPose() const;
    virtual void setGlobalPose(const Eigen::Matrix4f& pose);
    Eigen::Vector3f getGlobalPosition() const { return getGlobalPose().block<3, 1>(0, 3); }

    /// Null when the object has no collision geometry.
    CollisionModelPtr getCollisionModel() const { return collisionModel_; }
    /// Attaches `model` (a model that already follows another object is cloned first).
    void setCollisionModel(CollisionModelPtr model);
    /// The visualization of the given kind; null when the object has none.
    VisualizationNodePtr getVisualization(VisualizationType type = Full) const;
    /// Attaches `visualization` (one that already follows another object is cloned first).
    void setVisualization(VisualizationNodePtr visualization);

    const Physics& getPhysics() const { return physics_; }
    void setPhysics(const Physics& physics) { physics_ = physics; }
    virtual float getMass() const { return physics_.massKg; }
    void setMass(float massKg) { physics_.massKg = massKg; }
    /// CoM in the object's frame (mm).
    virtual Eigen::Vector3f getCoMLocal() const { return physics_.localCoM; }
    virtual Eigen::Vector3f getCoMGlobal() const;
    Physics::SimulationType getSimulationType() const { return physics_.simType; }

    /// G⁻¹ · m: a global pose expressed in this object's frame.
    Eigen::Matrix4f toLocalCoordinateSystem(const Eigen::Matrix4f& poseGlobal) const;
    Eigen::Vector3f toLocalCoordinateSystemVec(const Eigen::Vector3f& positionGlobal) const;
    /// G · m: a pose in this object's frame expressed globally.
    Eigen::Matrix4f toGlobalCoordinateSystem(const Eigen::Matrix4f& poseLocal) const;
    Eigen::Vector3f toGlobalCoordinateSystemVec(const Eigen::Vector3f& positionLocal) const;
    /// The transformation from this object's frame to `other`'s: G_this⁻¹ · G_other.
    Eigen::Matrix4f getTransformationTo(const SceneObject& other) const;

    virtual std::string toString() const;
    void print() const;

  protected:
    /// Call from a derived destructor while getGlobalPose() still works, so that geometry the
    /// user still holds keeps the last pose.
    void detachGeometry();

    std::string name_;
    Eigen::Matrix4f globalPose_ = Eigen::Matrix4f::Identity();
    VisualizationNodePtr visualization_;
    CollisionModelPtr collisionModel_;
    Physics physics_;
};

} // namespace VirtualRobot
