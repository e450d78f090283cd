#pragma once
// Distance between rectangle swept sphere volumes (RSS, the PQP paper's distance volume):
// a rectangle swept by a sphere. Used by the `pqp` backend's distance queries.

#include <Eigen/Core>
#include <limits>
#include <simox/core/export.hpp>

namespace simox::collision::pqp
{

/// Two rectangles, B given in A's frame. A spans [-a0, a0] x [-a1, a1] in A's z = 0 plane;
/// B is centred at `t` and spans `halfB[k] * r.col(k)`, k = 0, 1 (r is B's rotation in A).
struct RectanglePair
{
    Eigen::Matrix3d r;
    Eigen::Vector3d t;
    Eigen::Vector2d halfA;
    Eigen::Vector2d halfB;
};

/// A cheap lower bound of the rectangles' distance: the largest gap of their projections on
/// the two normals and the four edge directions (0 when all overlap).
SIMOX_CORE_EXPORT double rectangleDistanceLowerBound(const RectanglePair& pair);

/// The exact distance between the two closed rectangles (0 when they intersect), or `cap`
/// when that is smaller (the search stops refining once it knows the distance is >= cap).
SIMOX_CORE_EXPORT double rectangleDistance(const RectanglePair& pair,
                                           double cap = std::numeric_limits<double>::infinity());

/// Exact distance between segment [p, p + d] and A's rectangle [-a0, a0] x [-a1, a1] x {0}.
SIMOX_CORE_EXPORT double segmentRectangleDistance(const Eigen::Vector3d& p,
                                                  const Eigen::Vector3d& d,
                                                  const Eigen::Vector2d& half);

} // namespace simox::collision::pqp
