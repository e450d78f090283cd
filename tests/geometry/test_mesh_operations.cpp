#include "mesh_test_support.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/primitives.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

using namespace simox::geometry;

using simox::test::triangleSoupCube;

TEST(MeshOperations, WeldingASoupCubeGivesEightVertices)
{
    TriMesh soup = triangleSoupCube();
    ASSERT_EQ(soup.numberOfVertices(), 36u);
    EXPECT_EQ(weldVertices(soup), 28u);
    EXPECT_EQ(soup.numberOfVertices(), 8u);
    EXPECT_EQ(soup.numberOfTriangles(), 12u);
    validate(soup, "welded");
}

TEST(MeshOperations, ToleranceWeldingMergesNearbyVertices)
{
    TriMesh soup = triangleSoupCube();
    soup.vertices[0] += Eigen::Vector3f(1e-4f, 0, 0);
    TriMesh exact = soup;
    weldVertices(exact);
    EXPECT_EQ(exact.numberOfVertices(), 9u);
    weldVertices(soup, 1e-3f);
    EXPECT_EQ(soup.numberOfVertices(), 8u);
}

TEST(MeshOperations, MergeReindexesAndKeepsMaterials)
{
    TriMesh a = tessellate(Box{1, 1, 1});
    TriMesh b = tessellate(Box{1, 1, 1});
    b.materials.push_back(Material{});
    b.materials[0].diffuse = {1, 0, 0, 1};
    transformInPlace(b, Eigen::Isometry3f(Eigen::Translation3f(10, 0, 0)));
    const TriMesh m = merged(a, b);
    EXPECT_EQ(m.numberOfVertices(), 16u);
    EXPECT_EQ(m.numberOfTriangles(), 24u);
    ASSERT_EQ(m.triangleMaterial.size(), 24u);
    EXPECT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.triangleMaterial.front(), 0u);
    EXPECT_EQ(m.triangleMaterial.back(), 1u);
    EXPECT_FLOAT_EQ(m.materials[m.triangleMaterial.back()].diffuse.r, 1.0f);
    validate(m, "merged");
    const AxisAlignedBox box = computeAABB(m);
    EXPECT_TRUE(box.min.isApprox(Eigen::Vector3f(-0.5f, -0.5f, -0.5f)));
    EXPECT_TRUE(box.max.isApprox(Eigen::Vector3f(10.5f, 0.5f, 0.5f)));
}

TEST(MeshOperations, FaceNormalsAndDegenerateTriangles)
{
    TriMesh mesh;
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
    mesh.triangles = {{0, 1, 2}, {0, 1, 3}};
    computeFaceNormals(mesh);
    EXPECT_TRUE(mesh.normals[0].isApprox(Eigen::Vector3f(0, 0, 1)));
    EXPECT_TRUE(mesh.normals[1].isZero());
}

TEST(MeshOperations, ValidateNamesTheProblem)
{
    TriMesh mesh;
    mesh.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    mesh.triangles = {{0, 1, 3}};
    try
    {
        validate(mesh, "part.stl");
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("part.stl"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("index 3"), std::string::npos) << e.what();
    }
    mesh.triangles = {{0, 1, 2}};
    mesh.vertices[1].x() = std::numeric_limits<float>::infinity();
    EXPECT_THROW(validate(mesh, "part.stl"), simox::Exception);
    mesh.vertices[1].x() = 1;
    mesh.normals.resize(2);
    EXPECT_THROW(validate(mesh, "part.stl"), simox::Exception);
    mesh.normals.clear();
    mesh.triangleMaterial = {1};
    EXPECT_THROW(validate(mesh, "part.stl"), simox::Exception);
}
