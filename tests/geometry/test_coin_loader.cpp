#include "shared_data.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <simox/plugins/coin/coin_mesh_loader.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

#include <cstdlib>

using namespace simox::geometry;

namespace
{
std::filesystem::path mesh(const std::string& name)
{
    return simox::test::testDataDir() / "meshes" / name;
}

MeshLoadResult load(const std::string& name)
{
    return simox::coin::CoinMeshLoader().load(mesh(name));
}

void expectBox(const AxisAlignedBox& box, const Eigen::Vector3f& min, const Eigen::Vector3f& max,
               float tolerance)
{
    EXPECT_LT((box.min - min).cwiseAbs().maxCoeff(), tolerance) << box.min.transpose();
    EXPECT_LT((box.max - max).cwiseAbs().maxCoeff(), tolerance) << box.max.transpose();
}

std::string loadError(const std::string& name)
{
    try
    {
        load(name);
    }
    catch (const simox::Exception& e)
    {
        return e.what();
    }
    ADD_FAILURE() << name << " loaded without an error";
    return {};
}
} // namespace

// The manual's joint.iv has no Units node, so Coin reads it in metres, as Simox does: the
// cylinder comes out 1000 times the size the manual means (docs/file-formats.md, "Mesh units").
TEST(CoinMeshLoader, ManualJointAsWrittenIsMetres)
{
    const MeshLoadResult r = load("joint.iv");
    EXPECT_EQ(r.loader, "coin");
    EXPECT_EQ(r.format, "inventor");
    EXPECT_GT(r.mesh.numberOfTriangles(), 0u);
    const AxisAlignedBox box = computeAABB(r.mesh);
    EXPECT_NEAR(box.min.y(), 0.0f, 1e-2f);
    EXPECT_NEAR(box.max.y(), 500000.0f, 1.0f);
    for (int axis : {0, 2})
    {
        EXPECT_GE(box.min[axis], -40000.0f - 1.0f);
        EXPECT_LE(box.max[axis], 40000.0f + 1.0f);
        EXPECT_GT(box.max[axis], 0.95f * 40000.0f); // a tessellated circle reaches close to r
    }
}

TEST(CoinMeshLoader, ManualJointWithMillimetreUnits)
{
    const MeshLoadResult r = load("joint_mm.iv");
    const AxisAlignedBox box = computeAABB(r.mesh);
    std::cout << "  joint_mm.iv: " << r.mesh.numberOfTriangles() << " triangles, "
              << r.mesh.numberOfVertices() << " vertices, AABB " << box.min.transpose() << " / "
              << box.max.transpose() << '\n';
    EXPECT_NEAR(box.min.y(), 0.0f, 1e-3f);
    EXPECT_NEAR(box.max.y(), 500.0f, 1e-3f);
    for (int axis : {0, 2})
    {
        EXPECT_GE(box.min[axis], -40.0f - 1e-3f);
        EXPECT_LE(box.max[axis], 40.0f + 1e-3f);
        EXPECT_GT(box.max[axis], 0.95f * 40.0f);
        EXPECT_LT(box.min[axis], -0.95f * 40.0f);
    }
}

TEST(CoinMeshLoader, FileIncludesRelativeToTheIncludingFileWithMaterials)
{
    const MeshLoadResult r = load("include_parent.iv");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 24u); // two cubes
    EXPECT_EQ(r.mesh.numberOfVertices(), 16u);
    expectBox(computeAABB(r.mesh), {-1, -10, -15}, {105, 10, 15}, 1e-3f);
    ASSERT_EQ(r.mesh.triangleMaterial.size(), 24u);
    bool red = false, green = false;
    for (std::uint32_t m : r.mesh.triangleMaterial)
    {
        const Color& c = r.mesh.materials[m].diffuse;
        red |= c.r == 1.0f && c.g == 0.0f;
        green |= c.g == 1.0f && c.r == 0.0f;
    }
    EXPECT_TRUE(red);
    EXPECT_TRUE(green);
}

TEST(CoinMeshLoader, IndexedFaceSetPolygonsAreTriangulated)
{
    const MeshLoadResult r = load("indexed_face_set.iv");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 5u); // a square (2) and a pentagon (3)
    EXPECT_EQ(r.mesh.numberOfVertices(), 9u);
    expectBox(computeAABB(r.mesh), {0, 0, 0}, {12, 3, 5}, 1e-4f);
}

TEST(CoinMeshLoader, VrmlScaleTransformAndVrml1)
{
    const MeshLoadResult vrml2 = load("box_scaled.wrl");
    EXPECT_EQ(vrml2.format, "vrml2");
    EXPECT_EQ(vrml2.mesh.numberOfTriangles(), 12u);
    expectBox(computeAABB(vrml2.mesh), {-50, -100, -150}, {50, 100, 150}, 1e-3f);
    ASSERT_FALSE(vrml2.mesh.materials.empty());
    EXPECT_FLOAT_EQ(vrml2.mesh.materials[vrml2.mesh.triangleMaterial[0]].diffuse.b, 1.0f);

    const MeshLoadResult vrml1 = load("box_vrml1.wrl");
    EXPECT_EQ(vrml1.format, "vrml1");
    EXPECT_EQ(vrml1.mesh.numberOfTriangles(), 12u);
    expectBox(computeAABB(vrml1.mesh), {-1, -2, -3}, {1, 2, 3}, 1e-3f);
}

TEST(CoinMeshLoader, BadFilesThrowNamingTheFile)
{
    const std::string missing = loadError("missing_include.iv");
    EXPECT_NE(missing.find("missing_include.iv"), std::string::npos) << missing;
    EXPECT_NE(missing.find("does_not_exist.iv"), std::string::npos) << missing;
    const std::string syntax = loadError("not_inventor.iv");
    EXPECT_NE(syntax.find("not_inventor.iv"), std::string::npos) << syntax;
    EXPECT_NE(loadError("empty.stl").find("empty"), std::string::npos);
    std::cout << "  " << missing << "\n  " << syntax << '\n';
}

TEST(CoinMeshLoader, ReadsByHeaderOnly)
{
    const simox::coin::CoinMeshLoader coin;
    EXPECT_TRUE(coin.canRead(MeshFileHeader::read(mesh("joint.iv"))));
    EXPECT_TRUE(coin.canRead(MeshFileHeader::read(mesh("box_scaled.wrl"))));
    EXPECT_FALSE(coin.canRead(MeshFileHeader::read(mesh("box_10x20x30_ascii.stl"))));
    EXPECT_FALSE(coin.canRead(MeshFileHeader::read(mesh("square_pyramid.obj"))));
}

TEST(CoinMeshLoader, LoadsThroughThePluginRegistry)
{
    const std::filesystem::path directory = SIMOX_BINARY_DIR "/lib/simox/plugins";
    simox::plugin::PluginRegistry registry;
    registry.loadDirectory(directory);
    ASSERT_TRUE(registry.contains(MeshLoader::kPluginKind, "coin"))
        << "libsimox-mesh-loader-coin.so not found in " << directory;
    const MeshLoaderSet loaders = MeshLoaderSet::withPlugins(registry);
    const MeshLoadResult r = loaders.load(mesh("joint_mm.iv"));
    EXPECT_EQ(r.loader, "coin");
    EXPECT_NEAR(computeAABB(r.mesh).max.y(), 500.0f, 1e-3f);
    // STL stays with the built-in reader, which comes first.
    EXPECT_EQ(loaders.load(mesh("box_10x20x30_binary.stl")).loader, "stl");
}
