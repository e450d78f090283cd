#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <cstdint>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/geometry/tri_mesh.hpp>
#include <string>

namespace VirtualRobot
{

/// The collision geometry of a scene object: a triangle mesh in the owner's frame.
///
/// While attached to a scene object its global pose is the owner's (a robot node's pose comes from
/// the robot's joint state, an object's from the object); a free-standing model keeps the pose it
/// was given. Collision checking itself lives in CollisionChecker (collision issue).
class SIMOX_FACADE_EXPORT CollisionModel
{
  public:
    explicit CollisionModel(std::shared_ptr<const simox::geometry::TriMesh> mesh,
                            std::string name = "");
    ~CollisionModel();
    CollisionModel(const CollisionModel&) = delete;
    CollisionModel& operator=(const CollisionModel&) = delete;

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }
    /// A number unique among live collision models of this process (for caches keyed by model).
    std::uintptr_t getId() const { return reinterpret_cast<std::uintptr_t>(this); }

    /// Never null; empty when there is no geometry.
    const std::shared_ptr<const simox::geometry::TriMesh>& getTriMeshModel() const { return mesh_; }
    /// The collision mesh as a visualization node (follows the same owner).
    const VisualizationNodePtr& getVisualization() const { return visualization_; }

    Eigen::Matrix4f getGlobalPose() const;
    /// Moves a free-standing model; ignored while the model follows an owner.
    void setGlobalPose(const Eigen::Matrix4f& pose);

    /// A free-standing copy (the immutable mesh is shared) at the current pose.
    CollisionModelPtr clone() const;

    /// Owner bookkeeping, used by SceneObject.
    void attachTo(const SceneObject* owner);
    void detach(const Eigen::Matrix4f& lastPose);
    const SceneObject* getOwner() const { return owner_; }

  private:
    std::shared_ptr<const simox::geometry::TriMesh> mesh_;
    std::string name_;
    const SceneObject* owner_ = nullptr;
    Eigen::Matrix4f pose_ = Eigen::Matrix4f::Identity();
    VisualizationNodePtr visualization_;
};

} // namespace VirtualRobot
