#include "shared_data.hpp"
#include "temp_dir.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/load_geometry.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/obj_loader.hpp>
#include <simox/geometry/stl_loader.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

#include <iostream>

#include <sys/stat.h>

using namespace simox::geometry;

namespace
{
std::filesystem::path mesh(const std::string& name)
{
    return simox::test::testDataDir() / "meshes" / name;
}

void expectBox(const AxisAlignedBox& box, const Eigen::Vector3f& min, const Eigen::Vector3f& max)
{
    EXPECT_LT((box.min - min).norm(), 1e-3f) << box.min.transpose();
    EXPECT_LT((box.max - max).norm(), 1e-3f) << box.max.transpose();
}

/// The message of the exception `load` throws; fails the test when it does not throw.
std::string loadError(const std::filesystem::path& path)
{
    try
    {
        MeshLoaderSet().load(path);
    }
    catch (const simox::Exception& e)
    {
        return e.what();
    }
    ADD_FAILURE() << path << " loaded without an error";
    return {};
}
} // namespace

TEST(StlLoader, AsciiCubeIsWeldedAndConvertedToMillimetres)
{
    const MeshLoadResult r = MeshLoaderSet().load(mesh("box_10x20x30_ascii.stl"));
    EXPECT_EQ(r.loader, "stl");
    EXPECT_EQ(r.format, "stl-ascii");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 12u);
    EXPECT_EQ(r.mesh.numberOfVertices(), 8u);
    expectBox(computeAABB(r.mesh), {0, 0, 0}, {10, 20, 30});
    EXPECT_EQ(r.mesh.normals.size(), 12u);
}

TEST(StlLoader, BinaryCube)
{
    const MeshLoadResult r = MeshLoaderSet().load(mesh("box_10x20x30_binary.stl"));
    EXPECT_EQ(r.format, "stl-binary");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 12u);
    EXPECT_EQ(r.mesh.numberOfVertices(), 8u);
    expectBox(computeAABB(r.mesh), {0, 0, 0}, {10, 20, 30});
}

TEST(StlLoader, BinaryWithSolidHeaderReadsAsBinary)
{
    const MeshFileHeader header = MeshFileHeader::read(mesh("box_10x20x30_binary_solid_header.stl"));
    EXPECT_TRUE(header.startsWith("solid"));
    EXPECT_TRUE(StlLoader::isBinaryStl(header));
    const MeshLoadResult r = MeshLoaderSet().load(header.path);
    EXPECT_EQ(r.format, "stl-binary");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 12u);
    expectBox(computeAABB(r.mesh), {0, 0, 0}, {10, 20, 30});
}

TEST(StlLoader, WithoutWeldingEveryCornerIsSeparate)
{
    MeshLoadOptions options;
    options.weldVertices = false;
    options.computeNormals = false;
    const MeshLoadResult r = StlLoader().load(mesh("box_10x20x30_binary.stl"), options);
    EXPECT_EQ(r.mesh.numberOfVertices(), 36u);
    EXPECT_TRUE(r.mesh.normals.empty());
}

TEST(StlLoader, BadFilesThrowNamingTheFile)
{
    for (const char* name : {"empty.stl", "truncated_binary.stl", "count_mismatch.stl",
                             "nonfinite_ascii.stl", "truncated_ascii.stl"})
    {
        const std::string message = loadError(mesh(name));
        EXPECT_NE(message.find(name), std::string::npos) << message;
        std::cout << "  " << name << ": " << message << '\n';
    }
    EXPECT_NE(loadError(mesh("count_mismatch.stl")).find("declares 100 triangles"),
              std::string::npos);
    EXPECT_NE(loadError(mesh("truncated_binary.stl")).find("declares 12 triangles"),
              std::string::npos);
}

TEST(ObjLoader, PolygonsNegativeIndicesAndMaterials)
{
    const MeshLoadResult r = MeshLoaderSet().load(mesh("square_pyramid.obj"));
    EXPECT_EQ(r.loader, "obj");
    EXPECT_EQ(r.mesh.numberOfTriangles(), 6u);
    EXPECT_EQ(r.mesh.numberOfVertices(), 5u);
    expectBox(computeAABB(r.mesh), {-500, 0, -500}, {500, 2000, 500});
    ASSERT_EQ(r.mesh.materials.size(), 2u);
    ASSERT_EQ(r.mesh.triangleMaterial.size(), 6u);
    EXPECT_FLOAT_EQ(r.mesh.materials[r.mesh.triangleMaterial[0]].diffuse.r, 1.0f); // base
    EXPECT_FLOAT_EQ(r.mesh.materials[r.mesh.triangleMaterial[5]].diffuse.b, 1.0f); // sides
    EXPECT_FLOAT_EQ(r.mesh.materials[r.mesh.triangleMaterial[5]].transparency, 0.5f);
    EXPECT_TRUE(r.warnings.empty());
    // Outward winding: every normal points away from the pyramid's inside.
    const Eigen::Vector3f inside(0, 500, 0);
    for (std::size_t i = 0; i < r.mesh.triangles.size(); ++i)
    {
        const auto& t = r.mesh.triangles[i];
        EXPECT_GT(r.mesh.normals[i].dot(r.mesh.vertices[t[0]] - inside), 0.0f) << i;
    }
}

TEST(ObjLoader, BadFilesThrowNamingTheFileAndLine)
{
    const std::string range = loadError(mesh("index_out_of_range.obj"));
    EXPECT_NE(range.find("index_out_of_range.obj:4"), std::string::npos) << range;
    EXPECT_NE(range.find("out of range"), std::string::npos) << range;
    const std::string nonfinite = loadError(mesh("nonfinite.obj"));
    EXPECT_NE(nonfinite.find("nonfinite.obj:3"), std::string::npos) << nonfinite;
}

// A material library that is not a regular file (an endless /dev/zero, a FIFO nobody writes) is
// refused before it is read, with a warning; the mesh loads with the default material.
TEST(ObjLoader, MaterialLibraryThatIsNotARegularFileIsAWarning)
{
    const simox::test::TempDir dir;
    ASSERT_EQ(::mkfifo((dir.path / "fifo.mtl").c_str(), 0600), 0);
    for (const std::string& library : {std::string("/dev/zero"), (dir.path / "fifo.mtl").string(), dir.path.string()})
    {
        SCOPED_TRACE(library);
        const std::string file =
            dir.write("tri.obj", "mtllib " + library + "\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
        const MeshLoadResult r = ObjLoader().load(file);
        EXPECT_EQ(r.mesh.numberOfTriangles(), 1u);
        ASSERT_FALSE(r.warnings.empty());
        EXPECT_EQ(r.warnings[0].line, 1);
        // The words of simox::whyNotARegularFile, as for an input file.
        EXPECT_NE(r.warnings[0].message.find(library + (library == dir.path.string() ? ": is a folder, not a file"
                                                        : library == "/dev/zero"    ? ": is a device, not a regular file"
                                                                                    : ": is a FIFO (named pipe), not a regular file")),
                  std::string::npos)
            << r.warnings[0].message;
    }
}

TEST(MeshLoaderSet, FormatComesFromTheHeaderNotTheExtension)
{
    const MeshLoaderSet loaders;
    EXPECT_EQ(loaders.loaderFor(MeshFileHeader::read(mesh("square_pyramid.obj")))->name(), "obj");
    // Inventor begins with '#', an OBJ comment: the OBJ loader must not take it.
    EXPECT_EQ(loaders.loaderFor(MeshFileHeader::read(mesh("joint.iv"))), nullptr);
    EXPECT_EQ(loaders.loaderFor(MeshFileHeader::read(mesh("box_scaled.wrl"))), nullptr);
    const std::string unknown = loadError(mesh("random_bytes.bin"));
    EXPECT_NE(unknown.find("unknown mesh format"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("random_bytes.bin"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("stl, obj"), std::string::npos) << unknown;
    const std::string missing = loadError(mesh("no_such_file.stl"));
    EXPECT_NE(missing.find("no_such_file.stl: no such file"), std::string::npos) << missing;
}

TEST(LoadGeometry, MergesFilesAndAppliesBoundingBoxAndScaling)
{
    const MeshLoaderSet loaders;
    const Geometry two = loadGeometry(
        {{mesh("box_10x20x30_ascii.stl"), false}, {mesh("square_pyramid.obj"), false}}, loaders);
    EXPECT_EQ(two.mesh.numberOfTriangles(), 18u);
    EXPECT_EQ(two.mesh.numberOfVertices(), 13u);
    EXPECT_EQ(two.loaders, (std::vector<std::string>{"stl", "obj"}));
    validate(two.mesh, "merged");

    const Geometry box = loadGeometry({{mesh("square_pyramid.obj"), true}}, loaders, 0.5f);
    EXPECT_EQ(box.mesh.numberOfTriangles(), 12u);
    EXPECT_EQ(box.mesh.numberOfVertices(), 8u);
    expectBox(computeAABB(box.mesh), {-250, 0, -250}, {250, 1000, 250});
}

TEST(LoadGeometry, PrimitivesAreKeptExactAndTessellated)
{
    GeometrySource source;
    source.primitives = placePrimitives({Box{10, 10, 10}, Sphere{5}},
                                        {Eigen::Isometry3d::Identity(),
                                         Eigen::Isometry3d(Eigen::Translation3d(0, 0, 20))});
    source.scaling = 2.0f;
    const Geometry g = loadGeometry(source, MeshLoaderSet());
    ASSERT_EQ(g.primitives.size(), 2u);
    EXPECT_FLOAT_EQ(std::get<Sphere>(g.primitives[1].shape).radius, 10.0f);
    expectBox(computeAABB(g.mesh), {-10, -10, -10}, {10, 10, 50});

    source.files.push_back({mesh("box_10x20x30_ascii.stl"), false});
    EXPECT_THROW(loadGeometry(source, MeshLoaderSet()), simox::Exception);
}
