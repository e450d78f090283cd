#pragma once

#include <Eigen/Core>
#include <array>

namespace spheres_example
{

using Triangle = std::array<Eigen::Vector3d, 3>;

struct ClosestPoints
{
    double distance;
    Eigen::Vector3d onFirst;
    Eigen::Vector3d onSecond;
};

/// The point of triangle `t` closest to `p` (Ericson, Real-Time Collision Detection, 5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Triangle& t);

/// Closest points of segments p0-p1 and q0-q1 (Ericson 5.1.9).
ClosestPoints closestPointsOfSegments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

/// Where segment p0-p1 crosses triangle `t`, if it does (coplanar segments are not reported).
bool segmentCrossesTriangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Triangle& t,
                            Eigen::Vector3d& crossing);

/// Whether the triangles touch or overlap, with a point they share.
bool trianglesIntersect(const Triangle& a, const Triangle& b, Eigen::Vector3d& contact);

/// Exact distance between two triangles and the closest points (0 when they intersect).
ClosestPoints triangleDistance(const Triangle& a, const Triangle& b);

} // namespace spheres_example
