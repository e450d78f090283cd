#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>
#include <string>

namespace VirtualRobot
{

/// The visual geometry of a scene object: a triangle mesh (with materials) in the owner's frame.
///
/// Viewer plugins turn these into their scene graphs. While attached to a scene object the node's
/// global pose is the owner's (read on every call, so it follows joint motion); a free-standing
/// node (clone(), or one whose owner was destroyed) keeps the pose it was given.
class SIMOX_FACADE_EXPORT VisualizationNode
{
  public:
    explicit VisualizationNode(std::shared_ptr<const simox::geometry::TriMesh> mesh,
                               std::string name = "");
    ~VisualizationNode();
    VisualizationNode(const VisualizationNode&) = delete;
    VisualizationNode& operator=(const VisualizationNode&) = delete;

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }

    /// Never null; empty when there is no geometry.
    const std::shared_ptr<const simox::geometry::TriMesh>& getTriMeshModel() const { return mesh_; }
    int getNumFaces() const { return static_cast<int>(mesh_->numberOfTriangles()); }

    Eigen::Matrix4f getGlobalPose() const;
    /// Moves a free-standing node; ignored while the node follows an owner.
    void setGlobalPose(const Eigen::Matrix4f& pose);

    /// A coordinate-axis marker for viewers (<CoordinateAxis>).
    void showCoordinateSystem(bool enable, float scaling = 1.0f, const std::string& text = "");
    bool hasCoordinateSystem() const { return showAxis_; }
    float getCoordinateSystemScaling() const { return axisScaling_; }
    const std::string& getCoordinateSystemText() const { return axisText_; }

    /// A free-standing copy (same mesh, shared: meshes are immutable) at the current pose.
    VisualizationNodePtr clone() const;

    /// Owner bookkeeping, used by SceneObject: while attached, getGlobalPose() asks the owner.
    void attachTo(const SceneObject* owner) { owner_ = owner; }
    void detach(const Eigen::Matrix4f& lastPose);
    const SceneObject* getOwner() const { return owner_; }

  private:
    std::shared_ptr<const simox::geometry::TriMesh> mesh_;
    std::string name_;
    const SceneObject* owner_ = nullptr;
    Eigen::Matrix4f pose_ = Eigen::Matrix4f::Identity();
    bool showAxis_ = false;
    float axisScaling_ = 1.0f;
    std::string axisText_;
};

} // namespace VirtualRobot
