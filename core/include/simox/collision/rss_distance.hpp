#pragma once
// Distance between rectangle swept sphere volumes (RSS, the PQP paper's distance volume):
// a rectangle swept by a sphere. Used by the `pqp` backend's distance queries.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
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

/// The largest projection gap of rectangleDistanceLowerBound (negative when all overlap) from
/// plain arrays, inline for the `pqp` traversal: B's rotation `r` in A's frame, `absR` at least
/// |r| (a traversal adds an epsilon), B's centre `t` in A's frame.
inline double rectangleProjectionGap(const double r[3][3], const double absR[3][3],
                                     const double t[3], const Eigen::Vector2d& halfA,
                                     const Eigen::Vector2d& halfB)
{
    const double a0 = halfA[0], a1 = halfA[1];
    const double b0 = halfB[0], b1 = halfB[1];
    // On A's normal and edge directions: A spans 0 resp. [-a_k, a_k], B t_k +- its projection.
    double gap = std::abs(t[2]) - (b0 * absR[2][0] + b1 * absR[2][1]);
    gap = std::max(gap, std::abs(t[0]) - a0 - (b0 * absR[0][0] + b1 * absR[0][1]));
    gap = std::max(gap, std::abs(t[1]) - a1 - (b0 * absR[1][0] + b1 * absR[1][1]));
    // On B's: B spans 0 resp. [-b_k, b_k] around t . axis.
    const double along[3] = {t[0] * r[0][0] + t[1] * r[1][0] + t[2] * r[2][0],
                             t[0] * r[0][1] + t[1] * r[1][1] + t[2] * r[2][1],
                             t[0] * r[0][2] + t[1] * r[1][2] + t[2] * r[2][2]};
    gap = std::max(gap, std::abs(along[2]) - (a0 * absR[0][2] + a1 * absR[1][2]));
    gap = std::max(gap, std::abs(along[0]) - b0 - (a0 * absR[0][0] + a1 * absR[1][0]));
    return std::max(gap, std::abs(along[1]) - b1 - (a0 * absR[0][1] + a1 * absR[1][1]));
}

/// The exact distance between the two closed rectangles (0 when they intersect), or `cap`
/// when that is smaller (the search stops refining once it knows the distance is >= cap).
SIMOX_CORE_EXPORT double rectangleDistance(const RectanglePair& pair,
                                           double cap = std::numeric_limits<double>::infinity());

/// Exact distance between segment [p, p + d] and A's rectangle [-a0, a0] x [-a1, a1] x {0}.
SIMOX_CORE_EXPORT double segmentRectangleDistance(const Eigen::Vector3d& p,
                                                  const Eigen::Vector3d& d,
                                                  const Eigen::Vector2d& half);

} // namespace simox::collision::pqp
