#pragma once
// Face normals that point out of an object even when its file winds some faces the wrong way
// (ArmarIII's rice box winds opposite faces alike): the measures and the approach need them.

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <Eigen/Core>

#include <vector>

namespace simox::grasping
{

/// One unit normal per triangle of `mesh` (zero for a triangle without area). Faces are turned
/// to agree with their neighbours across edges shared by exactly two faces, then each connected
/// part is turned as a whole so that the volume it encloses is positive.
SIMOX_CORE_EXPORT std::vector<Eigen::Vector3d> outwardFaceNormals(const geometry::TriMesh& mesh);

} // namespace simox::grasping
