#include "shared_data.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <simox/plugins/assimp/assimp_mesh_loader.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

using namespace simox::geometry;

namespace
{
std::filesystem::path mesh(const std::string& name)
{
    return simox::test::testDataDir() / "meshes" / name;
}

MeshLoadResult load(const std::string& name)
{
    return simox::assimp::AssimpMeshLoader().load(mesh(name));
}

void expectBox(const AxisAlignedBox& box, const Eigen::Vector3f& min, const Eigen::Vector3f& max,
               float tolerance = 1e-3f)
{
    EXPECT_LT((box.min - min).cwiseAbs().maxCoeff(), tolerance) << box.min.transpose();
    EXPECT_LT((box.max - max).cwiseAbs().maxCoeff(), tolerance) << box.max.transpose();
}
} // namespace

TEST(AssimpMeshLoader, PlyIsMetres)
{
    const MeshLoadResult r = load("tetrahedron.ply");
    EXPECT_EQ(r.loader, "assimp");
    EXPECT_EQ(r.format, "ply");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 4u);
    EXPECT_EQ(r.mesh.numberOfVertices(), 4u);
    expectBox(computeAABB(r.mesh), {0, 0, 0}, {1000, 1000, 1000});
}

TEST(AssimpMeshLoader, FormatFromContentNotExtension)
{
    const MeshLoadResult r = load("tetrahedron_ply_named.mesh");
    EXPECT_EQ(r.format, "ply");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 4u);
    EXPECT_FALSE(simox::assimp::AssimpMeshLoader().canRead(MeshFileHeader::read(mesh("joint.iv"))));
    EXPECT_FALSE(
        simox::assimp::AssimpMeshLoader().canRead(MeshFileHeader::read(mesh("random_bytes.bin"))));
}

TEST(AssimpMeshLoader, ColladaUnitAndNodeTransformAppliedUpAxisKept)
{
    const MeshLoadResult r = load("quad_centimetres.dae");
    EXPECT_EQ(r.format, "collada");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 2u);
    expectBox(computeAABB(r.mesh), {100, 0, 0}, {1100, 2000, 0});
}

TEST(AssimpMeshLoader, StlAndObjAgreeWithTheBuiltins)
{
    for (const char* name : {"box_10x20x30_binary_solid_header.stl", "box_10x20x30_ascii.stl",
                             "square_pyramid.obj"})
    {
        const MeshLoadResult builtin = MeshLoaderSet().load(mesh(name));
        const MeshLoadResult viaAssimp = load(name);
        EXPECT_EQ(viaAssimp.mesh.numberOfTriangles(), builtin.mesh.numberOfTriangles()) << name;
        EXPECT_EQ(viaAssimp.mesh.numberOfVertices(), builtin.mesh.numberOfVertices()) << name;
        const AxisAlignedBox a = computeAABB(viaAssimp.mesh), b = computeAABB(builtin.mesh);
        expectBox(a, b.min, b.max);
    }
}

TEST(AssimpMeshLoader, BadFilesThrowNamingTheFile)
{
    for (const char* name : {"empty.stl", "random_bytes.bin", "count_mismatch.stl"})
    {
        try
        {
            load(name);
            ADD_FAILURE() << name << " loaded";
        }
        catch (const simox::Exception& e)
        {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    }
}

TEST(AssimpMeshLoader, LoadsThroughThePluginRegistry)
{
    const std::filesystem::path directory = SIMOX_BINARY_DIR "/lib/simox/plugins";
    simox::plugin::PluginRegistry registry;
    registry.loadDirectory(directory);
    ASSERT_TRUE(registry.contains(MeshLoader::kPluginKind, "assimp"))
        << "libsimox-mesh-loader-assimp.so not found in " << directory;
    const MeshLoaderSet loaders = MeshLoaderSet::withPlugins(registry);
    EXPECT_EQ(loaders.load(mesh("quad_centimetres.dae")).loader, "assimp");
    EXPECT_EQ(loaders.load(mesh("square_pyramid.obj")).loader, "obj"); // built-in first
}
