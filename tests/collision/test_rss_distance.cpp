// The pqp backend's RSS distance primitives: segment-rectangle and rectangle-rectangle distances
// on hand-computed cases, and against two triangles per rectangle on random pairs.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <simox/collision/rss_distance.hpp>
#include <simox/collision/triangle_tests.hpp>

using simox::collision::pqp::rectangleDistance;
using simox::collision::pqp::rectangleDistanceLowerBound;
using simox::collision::pqp::RectanglePair;
using simox::collision::pqp::segmentRectangleDistance;

namespace
{

RectanglePair pairOf(const Eigen::Matrix3d& r, const Eigen::Vector3d& t, Eigen::Vector2d halfA,
                     Eigen::Vector2d halfB)
{
    return RectanglePair{r, t, halfA, halfB};
}

/// The exact distance of two rectangles, each as two triangles (independent of the code under
/// test).
double distanceByTriangles(const RectanglePair& p)
{
    const Eigen::Vector3d a0(-p.halfA.x(), -p.halfA.y(), 0), a1(p.halfA.x(), -p.halfA.y(), 0),
        a2(p.halfA.x(), p.halfA.y(), 0), a3(-p.halfA.x(), p.halfA.y(), 0);
    const Eigen::Vector3d e0 = p.halfB.x() * p.r.col(0), e1 = p.halfB.y() * p.r.col(1);
    const Eigen::Vector3d b0 = p.t - e0 - e1, b1 = p.t + e0 - e1, b2 = p.t + e0 + e1,
                          b3 = p.t - e0 + e1;
    const Eigen::Vector3d triA[2][3] = {{a0, a1, a2}, {a0, a2, a3}};
    const Eigen::Vector3d triB[2][3] = {{b0, b1, b2}, {b0, b2, b3}};
    double best = INFINITY;
    for (const auto& ta : triA)
        for (const auto& tb : triB)
        {
            Eigen::Vector3d onA, onB;
            best = std::min(best, simox::collision::triangleDistance(ta, tb, onA, onB));
        }
    return best;
}

} // namespace

TEST(RssDistance, SegmentAgainstRectangleHandComputed)
{
    const Eigen::Vector2d half(10, 5);
    // Parallel above the rectangle at height 4.
    EXPECT_NEAR(segmentRectangleDistance({-20, 0, 4}, {40, 0, 0}, half), 4.0, 1e-12);
    // Through the rectangle.
    EXPECT_NEAR(segmentRectangleDistance({0, 0, 3}, {0, 0, -6}, half), 0.0, 1e-12);
    // Beyond the corner (10, 5, 0): the end (13, 9, 0) is 5 away.
    EXPECT_NEAR(segmentRectangleDistance({13, 9, 0}, {5, 5, 0}, half), 5.0, 1e-12);
    // Crossing the x = 10 edge's extension 3 above and 2 beyond it: the closest point is the
    // middle of the segment (12, 0, 3), 3 above and 2 beyond the edge.
    EXPECT_NEAR(segmentRectangleDistance({12, -20, 3}, {0, 40, 0}, half), std::sqrt(13.0), 1e-12);
    // A segment that dips: from (20, 0, 10) to (0, 0, -10) crosses z = 0 at x = 10, the edge.
    EXPECT_NEAR(segmentRectangleDistance({20, 0, 10}, {-20, 0, -20}, half), 0.0, 1e-12);
    // A point (zero-length segment) above the interior.
    EXPECT_NEAR(segmentRectangleDistance({1, 1, 7}, {0, 0, 0}, half), 7.0, 1e-12);
}

TEST(RssDistance, RectanglesHandComputed)
{
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    // Stacked parallel, 6 apart.
    EXPECT_NEAR(rectangleDistance(pairOf(identity, {1, 1, 6}, {10, 5}, {3, 3})), 6.0, 1e-12);
    // Side by side in one plane with a gap of 2 along x.
    EXPECT_NEAR(rectangleDistance(pairOf(identity, {15, 0, 0}, {10, 5}, {3, 3})), 2.0, 1e-12);
    // B standing upright (its second axis along z) through A's middle: they intersect.
    Eigen::Matrix3d upright;
    upright << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    EXPECT_NEAR(rectangleDistance(pairOf(upright, {0, 0, 1}, {10, 5}, {3, 3})), 0.0, 1e-12);
    // Upright 4 above A: its lower edge is 1 above A.
    EXPECT_NEAR(rectangleDistance(pairOf(upright, {0, 0, 4}, {10, 5}, {3, 3})), 1.0, 1e-12);
    // A large B containing A in its plane: A's edges meet B, distance 0.
    EXPECT_NEAR(rectangleDistance(pairOf(identity, {0, 0, 0}, {1, 1}, {30, 30})), 0.0, 1e-12);
    // B spanning across A's plane through its interior only (A's edges stay outside B).
    Eigen::Matrix3d tilted;
    tilted = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix() *
             Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_NEAR(rectangleDistance(pairOf(tilted, {0.5, 0.2, 0.1}, {10, 5}, {1, 1})), 0.0, 1e-12);
}

TEST(RssDistance, RandomRectanglesEqualTheTriangleDistanceAndBoundItFromBelow)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> length(0.0, 10.0);
    int touching = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const Eigen::Quaterniond q =
            Eigen::Quaterniond(unit(rng), unit(rng), unit(rng), unit(rng)).normalized();
        const Eigen::Vector3d t = 12.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
        // Some flat pairs too: parallel planes are the hard case for closest features.
        const Eigen::Matrix3d r =
            i % 5 == 0
                ? Eigen::Matrix3d(Eigen::AngleAxisd(3.0 * unit(rng), Eigen::Vector3d::UnitZ()))
                : q.toRotationMatrix();
        const RectanglePair pair =
            pairOf(r, t, {length(rng), length(rng)}, {length(rng), length(rng)});
        const double expected = distanceByTriangles(pair);
        touching += expected == 0.0 ? 1 : 0;
        ASSERT_NEAR(rectangleDistance(pair), expected, 1e-9) << "pair " << i;
        ASSERT_LE(rectangleDistanceLowerBound(pair), expected + 1e-9) << "pair " << i;
    }
    EXPECT_GT(touching, 100); // the intersecting case is well covered
}
