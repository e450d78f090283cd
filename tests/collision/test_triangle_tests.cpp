#include <gtest/gtest.h>

#include <random>
#include <simox/collision/triangle_tests.hpp>

using Eigen::Vector3d;
using namespace simox::collision;

namespace
{

struct Tri
{
    Vector3d v[3];
};

Tri tri(Vector3d a, Vector3d b, Vector3d c)
{
    return Tri{{a, b, c}};
}

} // namespace

TEST(TriangleTests, ParallelTrianglesAreTheirPlaneGapApart)
{
    const Tri a = tri({0, 0, 0}, {10, 0, 0}, {0, 10, 0});
    const Tri b = tri({1, 1, 5}, {4, 1, 5}, {1, 4, 5});
    Vector3d p, q;
    EXPECT_FALSE(trianglesIntersect(a.v, b.v));
    EXPECT_NEAR(triangleDistance(a.v, b.v, p, q), 5.0, 1e-12);
    EXPECT_NEAR(p.z(), 0.0, 1e-12);
    EXPECT_NEAR(q.z(), 5.0, 1e-12);
}

TEST(TriangleTests, CrossingTrianglesIntersectAtDistanceZero)
{
    const Tri a = tri({0, 0, 0}, {10, 0, 0}, {0, 10, 0});
    const Tri b = tri({2, 2, -3}, {2, 2, 3}, {3, 8, 0});
    Vector3d p, q;
    EXPECT_TRUE(trianglesIntersect(a.v, b.v));
    EXPECT_EQ(triangleDistance(a.v, b.v, p, q), 0.0);
    EXPECT_NEAR(p.z(), 0.0, 1e-12); // the crossing lies in a's plane
}

TEST(TriangleTests, TouchingAtAVertexCounts)
{
    const Tri a = tri({0, 0, 0}, {10, 0, 0}, {0, 10, 0});
    const Tri b = tri({2, 2, 0}, {2, 2, 5}, {5, 2, 5});
    EXPECT_TRUE(trianglesIntersect(a.v, b.v));
    Vector3d p, q;
    EXPECT_NEAR(triangleDistance(a.v, b.v, p, q), 0.0, 1e-12);
}

TEST(TriangleTests, SkewEdgesGiveTheEdgeDistance)
{
    // a's edge along x at z = 0; b's edge along y at z = 7, both crossing over (5, 0).
    const Tri a = tri({0, 0, 0}, {10, 0, 0}, {5, -10, -10});
    const Tri b = tri({5, -5, 7}, {5, 5, 7}, {5, 0, 20});
    Vector3d p, q;
    EXPECT_FALSE(trianglesIntersect(a.v, b.v));
    EXPECT_NEAR(triangleDistance(a.v, b.v, p, q), 7.0, 1e-12);
    EXPECT_TRUE(p.isApprox(Vector3d(5, 0, 0), 1e-12));
    EXPECT_TRUE(q.isApprox(Vector3d(5, 0, 7), 1e-12));
}

TEST(TriangleTests, CoplanarOverlapAndSeparation)
{
    const Tri a = tri({0, 0, 0}, {10, 0, 0}, {0, 10, 0});
    const Tri inside = tri({1, 1, 0}, {2, 1, 0}, {1, 2, 0});
    const Tri apart = tri({11, 11, 0}, {20, 11, 0}, {11, 20, 0});
    Vector3d p, q;
    EXPECT_TRUE(trianglesIntersect(a.v, inside.v));
    EXPECT_EQ(triangleDistance(a.v, inside.v, p, q), 0.0);
    EXPECT_FALSE(trianglesIntersect(a.v, apart.v));
    // From (5, 5) on a's hypotenuse to (11, 11): 6 * sqrt(2).
    EXPECT_NEAR(triangleDistance(a.v, apart.v, p, q), 6.0 * std::sqrt(2.0), 1e-12);
}

TEST(TriangleTests, DegenerateTrianglesGetDefinedAnswers)
{
    const Tri a = tri({0, 0, 0}, {10, 0, 0}, {0, 10, 0});
    const Tri point = tri({2, 2, 3}, {2, 2, 3}, {2, 2, 3});
    const Tri segment = tri({2, 2, -1}, {2, 2, 1}, {2, 2, 0});
    Vector3d p, q;
    EXPECT_FALSE(trianglesIntersect(a.v, point.v));
    EXPECT_NEAR(triangleDistance(a.v, point.v, p, q), 3.0, 1e-12);
    EXPECT_TRUE(trianglesIntersect(a.v, segment.v));
    EXPECT_NEAR(triangleDistance(a.v, segment.v, p, q), 0.0, 1e-12);
    EXPECT_NEAR(triangleDistance(point.v, point.v, p, q), 0.0, 1e-12);
}

TEST(TriangleTests, RandomPairsDistanceIsConsistentWithOverlapAndSampling)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    auto random = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
    int intersecting = 0;
    for (int trial = 0; trial < 2000; ++trial)
    {
        const Tri a = tri(random(), random(), random());
        const Tri b = tri(random(), random(), random());
        Vector3d p, q;
        const double d = triangleDistance(a.v, b.v, p, q);
        const bool hit = trianglesIntersect(a.v, b.v);
        intersecting += hit ? 1 : 0;
        if (hit)
            EXPECT_LT(d, 1e-9) << "trial " << trial;
        else
            EXPECT_GT(d, 0.0) << "trial " << trial;
        EXPECT_NEAR((p - q).norm(), d, 1e-9);
        // The witnesses lie on their triangles.
        EXPECT_LT((closestPointOnTriangle(p, a.v) - p).norm(), 1e-9);
        EXPECT_LT((closestPointOnTriangle(q, b.v) - q).norm(), 1e-9);
        // No sampled pair of points is closer than the distance.
        std::uniform_real_distribution<double> w(0.0, 1.0);
        for (int s = 0; s < 20; ++s)
        {
            double x = w(rng), y = w(rng);
            if (x + y > 1.0)
                x = 1.0 - x, y = 1.0 - y;
            const Vector3d sa = a.v[0] + x * (a.v[1] - a.v[0]) + y * (a.v[2] - a.v[0]);
            const Vector3d sb = b.v[0] + y * (b.v[1] - b.v[0]) + x * (b.v[2] - b.v[0]);
            EXPECT_GE((sa - sb).norm(), d - 1e-9);
        }
    }
    EXPECT_GT(intersecting, 100); // the sample exercises both answers
    EXPECT_LT(intersecting, 1900);
}
