#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/convex_hull.hpp>
#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/primitives.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

#include <cmath>

#include <random>
#include <set>

using namespace simox::geometry;

namespace
{
/// Every point lies on the inner side of (or on) every hull face.
void expectAllInside(const ConvexHull& hull, const std::vector<Eigen::Vector3f>& points,
                     float tolerance)
{
    for (std::size_t f = 0; f < hull.mesh.triangles.size(); ++f)
    {
        const Eigen::Vector3f& n = hull.mesh.normals[f];
        const Eigen::Vector3f& a = hull.mesh.vertices[hull.mesh.triangles[f][0]];
        for (const auto& p : points)
            ASSERT_LE(n.dot(p - a), tolerance) << "face " << f;
    }
}

/// Closed 2-manifold: every directed edge has its reverse in another triangle.
void expectClosed(const TriMesh& mesh)
{
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const auto& t : mesh.triangles)
        for (int k = 0; k < 3; ++k)
            EXPECT_TRUE(edges.insert({t[k], t[(k + 1) % 3]}).second);
    for (const auto& [a, b] : edges)
        EXPECT_TRUE(edges.count({b, a})) << a << "->" << b;
    // Euler: V - E + F = 2.
    EXPECT_EQ(static_cast<long>(mesh.vertices.size()) - static_cast<long>(edges.size() / 2) +
                  static_cast<long>(mesh.triangles.size()),
              2);
}
} // namespace

TEST(ConvexHull, CubeWithInteriorPoints)
{
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 8; ++i)
        points.emplace_back((i & 1) ? 1.f : -1.f, (i & 2) ? 1.f : -1.f, (i & 4) ? 1.f : -1.f);
    points.emplace_back(0.f, 0.f, 0.f);
    points.emplace_back(0.5f, -0.2f, 0.1f);
    points.emplace_back(1.f, 0.f, 0.f); // on a face: not a hull vertex
    const ConvexHull hull = computeConvexHull(points);
    EXPECT_EQ(hull.mesh.numberOfVertices(), 8u);
    EXPECT_EQ(hull.mesh.numberOfTriangles(), 12u);
    for (std::uint32_t index : hull.inputIndices)
        EXPECT_LT(index, 8u);
    expectAllInside(hull, points, 1e-5f);
    expectClosed(hull.mesh);
    EXPECT_NEAR(surfaceArea(hull.mesh), 24.0, 1e-5);
}

TEST(ConvexHull, RandomPoints)
{
    std::mt19937 random(42);
    std::normal_distribution<float> gauss(0.f, 100.f);
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 2000; ++i)
        points.emplace_back(gauss(random), gauss(random), gauss(random));
    const ConvexHull hull = computeConvexHull(points);
    EXPECT_GE(hull.mesh.numberOfVertices(), 4u);
    expectAllInside(hull, points, 1e-3f);
    expectClosed(hull.mesh);
    ASSERT_EQ(hull.inputIndices.size(), hull.mesh.vertices.size());
    for (std::size_t i = 0; i < hull.inputIndices.size(); ++i)
        EXPECT_EQ(hull.mesh.vertices[i], points[hull.inputIndices[i]]); // hull vertices ⊂ input
}

TEST(ConvexHull, TessellatedSphereKeepsEveryVertex)
{
    const TriMesh sphere = tessellate(Sphere{50});
    const ConvexHull hull = computeConvexHull(sphere);
    EXPECT_EQ(hull.mesh.numberOfVertices(), sphere.numberOfVertices());
    expectAllInside(hull, sphere.vertices, 1e-3f);
    expectClosed(hull.mesh);
}

TEST(ConvexHull, DegenerateInputThrows)
{
    EXPECT_THROW(computeConvexHull(std::vector<Eigen::Vector3f>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}),
                 simox::Exception);
    std::vector<Eigen::Vector3f> flat;
    for (int i = 0; i < 10; ++i)
        flat.emplace_back(float(i), float(i * i % 7), 0.f);
    EXPECT_THROW(computeConvexHull(flat), simox::Exception);
    flat.emplace_back(std::nanf(""), 0.f, 1.f);
    EXPECT_THROW(computeConvexHull(flat), simox::Exception);
}

TEST(BoundingBox, OrientedBoxOfRotatedBoxIsTight)
{
    TriMesh box = tessellate(Box{100, 20, 10});
    Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
    pose.linear() = (Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()) *
                     Eigen::AngleAxisf(0.3f, Eigen::Vector3f::UnitX()))
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3f(5, 6, 7);
    transformInPlace(box, pose);
    const OrientedBox obb = computeOBB(box);
    EXPECT_NEAR(obb.volume(), 100.f * 20.f * 10.f, 1.0f);
    EXPECT_TRUE(obb.center.isApprox(Eigen::Vector3f(5, 6, 7), 1e-4f));
    for (const auto& v : box.vertices)
        EXPECT_TRUE(obb.contains(v, 1e-3f));
    const AxisAlignedBox aabb = computeAABB(box);
    for (const auto& v : box.vertices)
        EXPECT_TRUE(aabb.contains(v));
    EXPECT_GT(aabb.extents().prod(), obb.volume());
}

TEST(BoundingBox, EmptyAndTransformed)
{
    AxisAlignedBox box;
    EXPECT_TRUE(box.empty());
    EXPECT_TRUE(box.extents().isZero());
    EXPECT_TRUE(box.toMesh().empty());
    box.extend(Eigen::Vector3f(1, 2, 3));
    box.extend(Eigen::Vector3f(-1, 0, 1));
    EXPECT_FALSE(box.empty());
    Eigen::Isometry3f shift = Eigen::Isometry3f::Identity();
    shift.translation() = Eigen::Vector3f(10, 0, 0);
    const AxisAlignedBox moved = box.transformed(shift);
    EXPECT_TRUE(moved.min.isApprox(Eigen::Vector3f(9, 0, 1)));
    EXPECT_TRUE(moved.max.isApprox(Eigen::Vector3f(11, 2, 3)));
}
