#pragma once
// Where a body rests on a plane (a floor, a table top): no backend needed, the mesh's vertices
// against the plane.

#include <simox/collision/collision_backend.hpp>
#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>

#include <vector>

namespace simox::collision
{

/// The vertices of `mesh` at `pose` (world frame) that lie at most `maxDistance` (mm) above the
/// plane through `planePoint` with unit normal `planeNormal`, or below it. Each contact has the
/// plane's normal and, for a vertex below the plane, its depth.
SIMOX_CORE_EXPORT std::vector<Contact>
planeContacts(const geometry::TriMesh& mesh, const Pose& pose, const Eigen::Vector3d& planePoint,
              const Eigen::Vector3d& planeNormal, double maxDistance);

} // namespace simox::collision
