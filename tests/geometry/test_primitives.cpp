#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/primitives.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace simox::geometry;

namespace
{
void expectBox(const AxisAlignedBox& box, const Eigen::Vector3f& min, const Eigen::Vector3f& max,
               float tolerance = 1e-4f)
{
    EXPECT_TRUE(box.min.isApprox(min, tolerance) || (box.min - min).norm() < tolerance)
        << box.min.transpose() << " vs " << min.transpose();
    EXPECT_TRUE(box.max.isApprox(max, tolerance) || (box.max - max).norm() < tolerance)
        << box.max.transpose() << " vs " << max.transpose();
}

/// Every normal points away from the shape's centre (all shapes here are convex).
void expectOutwardNormals(const TriMesh& mesh, const Eigen::Vector3f& center)
{
    ASSERT_EQ(mesh.normals.size(), mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    {
        const auto& t = mesh.triangles[i];
        const Eigen::Vector3f centroid =
            (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0f;
        EXPECT_GT(mesh.normals[i].dot(centroid - center), 0.0f) << "triangle " << i;
    }
}
} // namespace

TEST(Primitives, BoxHasEightVerticesTwelveTrianglesAndExactBounds)
{
    const TriMesh mesh = tessellate(Box{100, 200, 300});
    EXPECT_EQ(mesh.numberOfVertices(), 8u);
    EXPECT_EQ(mesh.numberOfTriangles(), 12u);
    expectBox(computeAABB(mesh), {-50, -100, -150}, {50, 100, 150});
    expectOutwardNormals(mesh, Eigen::Vector3f::Zero());
    EXPECT_NEAR(surfaceArea(mesh), 2 * (100 * 200 + 200 * 300 + 100 * 300), 1e-3);
}

TEST(Primitives, SphereCountsAndBoundsAtChosenResolution)
{
    TessellationOptions options;
    options.slices = 16;
    options.stacks = 8;
    const TriMesh mesh = tessellate(Sphere{10}, options);
    EXPECT_EQ(mesh.numberOfVertices(), 2u + 7u * 16u);
    EXPECT_EQ(mesh.numberOfTriangles(), 2u * 16u * 7u);
    expectBox(computeAABB(mesh), {-10, -10, -10}, {10, 10, 10});
    expectOutwardNormals(mesh, Eigen::Vector3f::Zero());
    for (const auto& v : mesh.vertices)
        EXPECT_NEAR(v.norm(), 10.0f, 1e-4f);
}

TEST(Primitives, CylinderIsCentredAlongY)
{
    TessellationOptions options;
    options.slices = 12;
    const TriMesh mesh = tessellate(Cylinder{40, 500}, options);
    EXPECT_EQ(mesh.numberOfVertices(), 2u * 12u + 2u);
    EXPECT_EQ(mesh.numberOfTriangles(), 4u * 12u);
    expectBox(computeAABB(mesh), {-40, -250, -40}, {40, 250, 40});
    expectOutwardNormals(mesh, Eigen::Vector3f::Zero());
}

TEST(Primitives, TransformsAccumulate)
{
    Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
    up.translation() = Eigen::Vector3d(0, 100, 0);
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    turn.translation() = Eigen::Vector3d(10, 0, 0);
    const auto placed =
        placePrimitives({Box{10, 10, 10}, Cylinder{5, 20}, Sphere{1}}, {up, turn, up});
    ASSERT_EQ(placed.size(), 3u);
    EXPECT_TRUE(placed[0].pose.translation().isApprox(Eigen::Vector3d(0, 100, 0)));
    EXPECT_TRUE(placed[1].pose.translation().isApprox(Eigen::Vector3d(10, 100, 0)));
    // The third moves 100 along the rotated y, i.e. along -x.
    EXPECT_TRUE(placed[2].pose.translation().isApprox(Eigen::Vector3d(-90, 100, 0)));

    // The cylinder now lies along -x: exact bounds x in 10±10, y in 100±5, z in ±5.
    expectBox(exactBounds(placed[1]), {0, 95, -5}, {20, 105, 5});
    TessellationOptions options;
    options.slices = 16;
    expectBox(computeAABB(tessellate(placed[1], options)), {0, 95, -5}, {20, 105, 5});
    expectBox(exactBounds(placed[2]), {-91, 99, -1}, {-89, 101, 1});
}

TEST(Primitives, MergedPrimitivesKeepAllTriangles)
{
    const auto placed = placePrimitives({Box{1, 1, 1}, Box{2, 2, 2}},
                                        {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()});
    EXPECT_EQ(tessellate(placed).numberOfTriangles(), 24u);
}

TEST(Primitives, BadDimensionsAndResolutionThrow)
{
    EXPECT_THROW(tessellate(Box{1, 0, 1}), simox::Exception);
    EXPECT_THROW(tessellate(Sphere{-1}), simox::Exception);
    EXPECT_THROW(tessellate(Cylinder{1, std::nanf("")}), simox::Exception);
    TessellationOptions coarse;
    coarse.slices = 2;
    EXPECT_THROW(tessellate(Sphere{1}, coarse), simox::Exception);
    EXPECT_THROW(placePrimitives({Sphere{1}}, {}), simox::Exception);
}

TEST(Primitives, Volumes)
{
    EXPECT_DOUBLE_EQ(volume(Box{2, 3, 4}), 24.0);
    EXPECT_NEAR(volume(Sphere{1}), 4.0 / 3.0 * M_PI, 1e-12);
    EXPECT_NEAR(volume(Cylinder{1, 2}), 2.0 * M_PI, 1e-12);
}
