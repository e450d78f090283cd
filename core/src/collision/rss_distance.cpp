#include <simox/collision/rss_distance.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace simox::collision::pqp
{

namespace
{

/// The offset of q from its closest point on the rectangle [-h0, h0] x [-h1, h1] x {0}.
inline Eigen::Vector3d offsetFromRectangle(const Eigen::Vector3d& q, const Eigen::Vector2d& half)
{
    return {q.x() - std::clamp(q.x(), -half.x(), half.x()),
            q.y() - std::clamp(q.y(), -half.y(), half.y()), q.z()};
}

} // namespace

double segmentRectangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                const Eigen::Vector2d& half)
{
    // f(u) = squared distance of p + u d to the rectangle is convex and piecewise quadratic;
    // its derivative g(u) = 2 (q - clamp(q)) . d is non-decreasing and linear between the
    // parameters where q crosses x = +-h0 or y = +-h1. The minimum is at the root of g.
    std::array<double, 6> breaks;
    std::size_t count = 0;
    breaks[count++] = 0.0;
    for (int axis = 0; axis < 2; ++axis)
    {
        if (d[axis] == 0.0)
            continue;
        for (double bound : {-half[axis], half[axis]})
        {
            const double u = (bound - p[axis]) / d[axis];
            if (u > 0.0 && u < 1.0)
                breaks[count++] = u;
        }
    }
    // Insertion sort of the at most four inner breaks (std::sort is slower for so few).
    for (std::size_t i = 2; i < count; ++i)
        for (std::size_t j = i; j > 1 && breaks[j - 1] > breaks[j]; --j)
            std::swap(breaks[j - 1], breaks[j]);
    breaks[count++] = 1.0;

    double previousU = 0.0;
    double previousSlope = 0.0;
    for (std::size_t k = 0; k < count; ++k)
    {
        const double u = breaks[k];
        const Eigen::Vector3d offset = offsetFromRectangle(p + u * d, half);
        const double slope = offset.dot(d);
        if (slope >= 0.0 || k + 1 == count)
        {
            if (k == 0 || slope < 0.0)
                return offset.norm(); // minimum at an end of the segment
            // g is linear on [previousU, u]: its root is the minimum.
            const double root =
                previousU + (u - previousU) * (-previousSlope) / (slope - previousSlope);
            return offsetFromRectangle(p + root * d, half).norm();
        }
        previousU = u;
        previousSlope = slope;
    }
    return offsetFromRectangle(p, half).norm(); // not reached: the last break returns
}

double rectangleDistanceLowerBound(const RectanglePair& pair)
{
    double r[3][3], absR[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
        {
            r[i][j] = pair.r(i, j);
            absR[i][j] = std::abs(r[i][j]);
        }
    const double t[3] = {pair.t[0], pair.t[1], pair.t[2]};
    return std::max(rectangleProjectionGap(r, absR, t, pair.halfA, pair.halfB), 0.0);
}

double rectangleDistance(const RectanglePair& pair, double cap)
{
    // The closest pair of two disjoint rectangles has a point on the boundary of one of them,
    // and intersecting rectangles have an edge of one meeting the other: the minimum over
    // B's edges against A and A's edges against B is exact in both cases. The corners' own
    // distances start the minimum (they are distances of real point pairs), and an edge is
    // only solved when the gap between its bounding box and the rectangle is below it.
    const Eigen::Vector3d e0 = pair.halfB.x() * pair.r.col(0);
    const Eigen::Vector3d e1 = pair.halfB.y() * pair.r.col(1);
    const std::array<Eigen::Vector3d, 4> cornersB{pair.t - e0 - e1, pair.t + e0 - e1,
                                                  pair.t + e0 + e1, pair.t - e0 + e1};
    // A in B's frame.
    const Eigen::Vector3d tA = -(pair.r.transpose() * pair.t);
    const Eigen::Vector3d f0 = pair.halfA.x() * pair.r.row(0).transpose();
    const Eigen::Vector3d f1 = pair.halfA.y() * pair.r.row(1).transpose();
    const std::array<Eigen::Vector3d, 4> cornersA{tA - f0 - f1, tA + f0 - f1, tA + f0 + f1,
                                                  tA - f0 + f1};

    double bestSq = cap * cap;
    for (const Eigen::Vector3d& c : cornersB)
        bestSq = std::min(bestSq, offsetFromRectangle(c, pair.halfA).squaredNorm());
    for (const Eigen::Vector3d& c : cornersA)
        bestSq = std::min(bestSq, offsetFromRectangle(c, pair.halfB).squaredNorm());

    auto edgesAgainst =
        [&bestSq](const std::array<Eigen::Vector3d, 4>& corners, const Eigen::Vector2d& half)
    {
        for (std::size_t k = 0; k < 4 && bestSq > 0.0; ++k)
        {
            const Eigen::Vector3d& from = corners[k];
            const Eigen::Vector3d& to = corners[(k + 1) % 4];
            // The gap between the edge's bounding box and the rectangle bounds it from below.
            const Eigen::Vector3d lo = from.cwiseMin(to), hi = from.cwiseMax(to);
            const double gapX = std::max({0.0, lo.x() - half.x(), -half.x() - hi.x()});
            const double gapY = std::max({0.0, lo.y() - half.y(), -half.y() - hi.y()});
            const double gapZ = std::max({0.0, lo.z(), -hi.z()});
            if (gapX * gapX + gapY * gapY + gapZ * gapZ >= bestSq)
                continue;
            const double d = segmentRectangleDistance(from, to - from, half);
            bestSq = std::min(bestSq, d * d);
        }
    };
    edgesAgainst(cornersB, pair.halfA);
    edgesAgainst(cornersA, pair.halfB);
    return std::sqrt(bestSq);
}

} // namespace simox::collision::pqp
