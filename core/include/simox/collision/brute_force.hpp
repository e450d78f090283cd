#pragma once
// The reference the tests hold every backend to: all triangle pairs, no hierarchy.

#include <Eigen/Geometry>
#include <simox/collision/collision_backend.hpp>
#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

namespace simox::collision
{

/// Whether any triangle of `a` at `poseA` touches any triangle of `b` at `poseB`.
SIMOX_CORE_EXPORT bool bruteForceCollide(const geometry::TriMesh& a, const Eigen::Isometry3d& poseA,
                                         const geometry::TriMesh& b,
                                         const Eigen::Isometry3d& poseB);

/// The minimum distance over all triangle pairs, with witness points in world coordinates.
SIMOX_CORE_EXPORT DistanceResult bruteForceDistance(const geometry::TriMesh& a,
                                                    const Eigen::Isometry3d& poseA,
                                                    const geometry::TriMesh& b,
                                                    const Eigen::Isometry3d& poseB);

} // namespace simox::collision
