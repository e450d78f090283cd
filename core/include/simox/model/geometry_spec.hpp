#pragma once

#include <simox/geometry/primitives.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <memory>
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
    /// Triangles in the owner's frame (mm); null until loaded, or when nothing could be loaded.
    std::shared_ptr<const geometry::TriMesh> mesh;

    bool hasMesh() const { return mesh && !mesh->empty(); }
};

} // namespace simox::model
