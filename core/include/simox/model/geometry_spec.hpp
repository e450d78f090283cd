#pragma once

#include <simox/geometry/primitives.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace simox::model
{

/// One <File> of a <Visualization> or <CollisionModel>.
struct MeshFileRef
{
    std::string path; ///< resolved (absolute when found, as written otherwise)
    std::string type; ///< the factory name as written, lower-cased ("inventor", "osg", ...)
    bool boundingBox = false;
    int line = 0; ///< where the <File> tag is, for messages
    /// Where the file's mesh sits in the owner's frame and its scale along the mesh's own axes
    /// (applied first): a URDF <visual>/<collision> origin and <mesh scale>, an MJCF mesh geom.
    /// Identity and 1 for Simox XML files.
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    bool isPlaced() const
    {
        return pose.matrix() != Eigen::Matrix4d::Identity() || scale != Eigen::Vector3d::Ones();
    }
};

/// <CoordinateAxis> of a visualization.
struct CoordinateAxisSpec
{
    bool enabled = false;
    double scaling = 1.0;
    std::string text;
};

/// What a <Visualization> or <CollisionModel> declares, and the mesh built from it.
struct GeometrySpec
{
    bool present = false; ///< the tag was there and enabled
    /// <Visualization useAsCollisionModel> / <UseAsCollisionModel/>: the visual is the collision model.
    bool useAsCollisionModel = false;
    std::vector<MeshFileRef> files;
    /// Exact primitive shapes (mm) in the owner's frame, placements already accumulated.
    std::vector<geometry::PlacedPrimitive> primitives;
    /// A colour given by the file for the whole geometry (URDF <material>, MJCF geom rgba); it
    /// becomes the material of meshes that bring none.
    std::optional<geometry::Color> color;
    std::string materialName; ///< the file's name for that colour ("" if none)
    /// Triangles in the owner's frame (mm); null until loaded, or when nothing could be loaded.
    std::shared_ptr<const geometry::TriMesh> mesh;

    bool hasMesh() const { return mesh && !mesh->empty(); }
};

} // namespace simox::model
