#pragma once
// Exact queries between triangles and segments (double precision, mm). Shared by the `pqp`
// backend's leaves and by the brute-force reference, so both answer with the same primitives.

#include <Eigen/Geometry>
#include <simox/core/export.hpp>

namespace simox::collision
{

/// Closest points of segments [p0, p1] and [q0, q1]; returns their distance.
/// Degenerate segments (points) are handled.
SIMOX_CORE_EXPORT double segmentSegmentClosestPoints(const Eigen::Vector3d& p0,
                                                     const Eigen::Vector3d& p1,
                                                     const Eigen::Vector3d& q0,
                                                     const Eigen::Vector3d& q1,
                                                     Eigen::Vector3d& onP, Eigen::Vector3d& onQ);

/// Whether two closed triangles share a point (touching counts). Separating-axis test over
/// both normals, the nine edge-edge cross products and the six in-plane edge normals, so
/// coplanar and degenerate (zero-area) triangles get a defined answer.
SIMOX_CORE_EXPORT bool trianglesIntersect(const Eigen::Vector3d a[3], const Eigen::Vector3d b[3]);

/// Minimum distance between two closed triangles and a pair of points realising it
/// (0 and a common point when they intersect).
SIMOX_CORE_EXPORT double triangleDistance(const Eigen::Vector3d a[3], const Eigen::Vector3d b[3],
                                          Eigen::Vector3d& onA, Eigen::Vector3d& onB);

/// Closest point of the closed triangle to `p`.
SIMOX_CORE_EXPORT Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p,
                                                         const Eigen::Vector3d t[3]);

} // namespace simox::collision
