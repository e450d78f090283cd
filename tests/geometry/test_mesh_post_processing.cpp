// finishLoadedMesh: the one post-processing of every mesh loader (STL, OBJ, coin, assimp).
#include "mesh_test_support.hpp"

#include <simox/core/exception.hpp>
#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/mesh_post_processing.hpp>
#include <simox/geometry/stl_loader.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

using namespace simox::geometry;

namespace
{

/// The soup cube (2 x 2 x 2 in file units) plus one degenerate triangle (three times the same
/// corner).
TriMesh soupCubeWithADegenerateTriangle()
{
    TriMesh soup = simox::test::triangleSoupCube();
    soup.triangles.push_back({0, 0, 0});
    return soup;
}

TEST(FinishLoadedMesh, WeldsScalesAndComputesNormalsKeepingEveryTriangle)
{
    TriMesh mesh = soupCubeWithADegenerateTriangle();
    finishLoadedMesh(mesh, 1000.0, MeshLoadOptions{}, "cube.stl");
    EXPECT_EQ(mesh.numberOfVertices(), 8u);
    EXPECT_EQ(mesh.numberOfTriangles(), 13u);
    ASSERT_EQ(mesh.normals.size(), 13u);
    for (std::size_t i = 0; i < 12; ++i)
        EXPECT_NEAR(mesh.normals[i].norm(), 1.0f, 1e-6f);
    EXPECT_EQ(mesh.normals[12], Eigen::Vector3f::Zero()); // the degenerate one, told apart
    for (const Eigen::Vector3f& v : mesh.vertices)
        EXPECT_NEAR(v.cwiseAbs().maxCoeff(), 1000.0f, 1e-3f);
    EXPECT_NEAR(surfaceArea(mesh), 6.0 * 2000.0 * 2000.0, 1.0);
}

TEST(FinishLoadedMesh, OptionsTurnWeldingAndNormalsOff)
{
    TriMesh mesh = soupCubeWithADegenerateTriangle();
    MeshLoadOptions options;
    options.weldVertices = false;
    options.computeNormals = false;
    finishLoadedMesh(mesh, 1.0, options, "cube.obj");
    EXPECT_EQ(mesh.numberOfVertices(), 36u);
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_EQ(mesh.vertices[0],
              soupCubeWithADegenerateTriangle().vertices[0]); // scale 1: unchanged
}

TEST(FinishLoadedMesh, RefusesBadIndicesBeforeWeldingAndOverflowAfterScaling)
{
    TriMesh bad = soupCubeWithADegenerateTriangle();
    bad.triangles.push_back({0, 1, 99});
    try
    {
        finishLoadedMesh(bad, 1000.0, MeshLoadOptions{}, "bad.obj");
        ADD_FAILURE() << "accepted an index out of range";
    }
    catch (const simox::Exception& e)
    {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad.obj"), std::string::npos) << what;
        EXPECT_NE(what.find("triangle 13 uses vertex index 99"), std::string::npos) << what;
    }
    TriMesh huge = soupCubeWithADegenerateTriangle();
    huge.vertices[5].x() = std::numeric_limits<float>::max() / 10.0f; // finite, but not in mm
    try
    {
        finishLoadedMesh(huge, 1000.0, MeshLoadOptions{}, "huge.stl");
        ADD_FAILURE() << "accepted a coordinate that overflows when scaled";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    }
}

TEST(FinishLoadedMesh, TheStlLoaderGivesWhatItGives)
{
    // An ASCII STL file of the soup cube: the loader's result is finishLoadedMesh of its triangles.
    const TriMesh soup = soupCubeWithADegenerateTriangle();
    const auto path = std::filesystem::temp_directory_path() / "simox_finish_loaded_mesh_cube.stl";
    {
        std::ofstream out(path);
        out << "solid cube\n";
        for (const auto& t : soup.triangles)
        {
            out << "facet normal 0 0 0\nouter loop\n";
            for (std::uint32_t i : t)
                out << "vertex " << soup.vertices[i].x() << ' ' << soup.vertices[i].y() << ' '
                    << soup.vertices[i].z() << '\n';
            out << "endloop\nendfacet\n";
        }
        out << "endsolid cube\n";
    }
    const MeshLoadResult loaded = StlLoader().load(path);
    std::filesystem::remove(path);
    TriMesh expected = simox::test::triangleSoup(soup); // the file's facets, as read
    finishLoadedMesh(expected, StlLoader::kUnitScale, MeshLoadOptions{}, path.string());
    ASSERT_EQ(loaded.mesh.numberOfVertices(), expected.numberOfVertices());
    ASSERT_EQ(loaded.mesh.numberOfTriangles(), expected.numberOfTriangles());
    for (std::size_t i = 0; i < expected.vertices.size(); ++i)
        EXPECT_EQ(loaded.mesh.vertices[i], expected.vertices[i]);
    EXPECT_EQ(loaded.mesh.triangles, expected.triangles);
    EXPECT_EQ(loaded.unitScale, StlLoader::kUnitScale);
}

} // namespace
