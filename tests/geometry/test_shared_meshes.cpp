// Every mesh the shared data set references loads, with the triangle counts that an independent
// count gives: STL headers (or "endfacet" lines), COLLADA <triangles count>, and Coin's own
// triangle callbacks for Inventor/VRML (SoGetPrimitiveCountAction only estimates spheres, cones and
// cylinders, so it cannot serve as the reference).
#include "shared_data.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugins/assimp/assimp_mesh_loader.hpp>
#include <simox/plugins/coin/coin_mesh_loader.hpp>

#include <simox/core/exception.hpp>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoShape.h>
#include <Inventor/nodes/SoSeparator.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace simox::geometry;

namespace
{

std::string readText(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string lower(std::string s)
{
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

std::size_t countOccurrences(const std::string& text, const std::string& needle)
{
    std::size_t n = 0;
    for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
        ++n;
    return n;
}

/// Triangles of a mesh file counted without the project's loaders.
std::size_t independentTriangleCount(const fs::path& path)
{
    const std::string data = readText(path);
    const std::string ext = lower(path.extension().string());
    if (ext == ".stl")
    {
        if (data.size() >= 84)
        {
            std::uint32_t n = 0;
            for (int i = 3; i >= 0; --i)
                n = (n << 8) | static_cast<unsigned char>(data[80 + static_cast<std::size_t>(i)]);
            if (data.size() == 84 + 50ull * n)
                return n;
        }
        return countOccurrences(lower(data), "endfacet");
    }
    if (ext == ".dae")
    {
        std::size_t n = 0;
        const std::regex triangles(R"(<triangles[^>]*count=\"(\d+)\")");
        for (auto it = std::sregex_iterator(data.begin(), data.end(), triangles);
             it != std::sregex_iterator(); ++it)
            n += std::stoul((*it)[1]);
        return n;
    }
    // Inventor / VRML: Coin's triangles counted directly, without the loader's code.
    if (!SoDB::isInitialized())
        SoDB::init();
    SoInput input;
    input.addDirectoryFirst(path.parent_path().string().c_str());
    if (!input.openFile(path.string().c_str()))
        return 0;
    SoSeparator* root = SoDB::readAll(&input);
    SoInput::removeDirectory(path.parent_path().string().c_str());
    if (root == nullptr)
        return 0;
    root->ref();
    std::size_t n = 0;
    SoCallbackAction count;
    count.addTriangleCallback(
        SoShape::getClassTypeId(),
        [](void* counter, SoCallbackAction*, const SoPrimitiveVertex*, const SoPrimitiveVertex*,
           const SoPrimitiveVertex*) { ++*static_cast<std::size_t*>(counter); },
        &n);
    count.apply(root);
    root->unref();
    return n;
}

MeshLoaderSet allLoaders()
{
    MeshLoaderSet loaders;
    loaders.add(std::make_shared<simox::coin::CoinMeshLoader>());
    loaders.add(std::make_shared<simox::assimp::AssimpMeshLoader>());
    return loaders;
}

struct Reference
{
    fs::path file;
    std::string asWritten;
};

/// Loads every referenced mesh of every description file and compares the counts.
void checkCounts(const std::map<std::string, std::vector<Reference>>& byDescription,
                 const std::vector<std::string>& unresolved)
{
    const MeshLoaderSet loaders = allLoaders();
    std::map<fs::path, std::pair<std::size_t, std::size_t>> cache; // loaded, expected
    std::size_t totalFiles = 0;
    for (const auto& [description, references] : byDescription)
    {
        std::size_t loaded = 0, expected = 0;
        std::map<std::string, int> loaderUse;
        for (const Reference& ref : references)
        {
            auto it = cache.find(ref.file);
            if (it == cache.end())
            {
                std::size_t triangles = 0;
                try
                {
                    const MeshLoadResult r = loaders.load(ref.file);
                    triangles = r.mesh.numberOfTriangles();
                    ++loaderUse[r.loader];
                    EXPECT_FALSE(computeAABB(r.mesh).empty()) << ref.file;
                }
                catch (const simox::Exception& e)
                {
                    ADD_FAILURE() << description << ": " << e.what();
                }
                it = cache.emplace(ref.file, std::make_pair(triangles, independentTriangleCount(ref.file)))
                         .first;
                EXPECT_EQ(it->second.first, it->second.second) << ref.file;
                ++totalFiles;
            }
            loaded += it->second.first;
            expected += it->second.second;
        }
        std::cout << "  " << description << ": " << references.size() << " mesh references, "
                  << loaded << " triangles (independent count " << expected << ")";
        for (const auto& [loader, n] : loaderUse)
            std::cout << ", " << loader << " " << n;
        std::cout << '\n';
        EXPECT_EQ(loaded, expected) << description;
    }
    std::cout << "  " << totalFiles << " distinct mesh files loaded\n";
    for (const std::string& u : unresolved)
        std::cout << "  not in the shared data set (skipped): " << u << '\n';
    EXPECT_GT(totalFiles, 0u);
}

} // namespace

TEST(SharedMeshes, EverySimoxXmlMeshLoads)
{
    SIMOX_REQUIRE_SHARED("data/simox");
    const fs::path dataRoot = simox::test::sharedPath("data/simox");
    std::map<std::string, std::vector<Reference>> byDescription;
    std::vector<std::string> unresolved;
    const std::regex fileTag(R"(<File([^>]*)>([^<]*)</File>)", std::regex::icase);
    for (const auto& entry : fs::recursive_directory_iterator(dataRoot))
    {
        if (!entry.is_regular_file() || lower(entry.path().extension().string()) != ".xml")
            continue;
        const std::string text = readText(entry.path());
        const fs::path base = entry.path().parent_path();
        const std::string description = fs::relative(entry.path(), dataRoot).string();
        for (auto it = std::sregex_iterator(text.begin(), text.end(), fileTag);
             it != std::sregex_iterator(); ++it)
        {
            std::string name = (*it)[2];
            name.erase(0, name.find_first_not_of(" \t\r\n"));
            name.erase(name.find_last_not_of(" \t\r\n") + 1);
            std::replace(name.begin(), name.end(), '\\', '/');
            const std::string ext = lower(fs::path(name).extension().string());
            if (ext != ".iv" && ext != ".wrl" && ext != ".stl")
                continue; // robots, objects and scenes included by other files
            // The search order of spec 2.2: as given, the file's folder, the data root, both.
            const fs::path relative = fs::path(name).relative_path();
            const fs::path candidates[] = {base / name, dataRoot / relative,
                                           dataRoot / fs::relative(base, dataRoot) / relative};
            const fs::path* found = nullptr;
            for (const fs::path& c : candidates)
                if (fs::is_regular_file(c))
                {
                    found = &c;
                    break;
                }
            if (found == nullptr)
                unresolved.push_back(description + " -> " + name);
            else
                byDescription[description].push_back({fs::canonical(*found), name});
        }
    }
    checkCounts(byDescription, unresolved);
}

TEST(SharedMeshes, EveryUrdfMeshLoads)
{
    SIMOX_REQUIRE_SHARED("data/urdf");
    const fs::path urdfRoot = simox::test::sharedPath("data/urdf");
    std::map<std::string, std::vector<Reference>> byDescription;
    std::vector<std::string> unresolved;
    const std::regex meshTag(R"(<mesh\s+filename=\"([^\"]+)\")");
    for (const auto& entry : fs::recursive_directory_iterator(urdfRoot))
    {
        if (!entry.is_regular_file() || entry.path().extension() != ".urdf")
            continue;
        // package://example-robot-data/X resolves to the robot's folder (data/urdf/README.md).
        const fs::path package = urdfRoot / *fs::relative(entry.path(), urdfRoot).begin();
        const std::string text = readText(entry.path());
        const std::string description = fs::relative(entry.path(), urdfRoot).string();
        for (auto it = std::sregex_iterator(text.begin(), text.end(), meshTag);
             it != std::sregex_iterator(); ++it)
        {
            const std::string uri = (*it)[1];
            const std::string prefix = "package://example-robot-data/";
            const fs::path file = uri.rfind(prefix, 0) == 0 ? package / uri.substr(prefix.size())
                                                            : entry.path().parent_path() / uri;
            if (fs::is_regular_file(file))
                byDescription[description].push_back({fs::canonical(file), uri});
            else
                unresolved.push_back(description + " -> " + uri);
        }
    }
    EXPECT_TRUE(unresolved.empty()) << unresolved.front();
    checkCounts(byDescription, unresolved);
}

TEST(SharedMeshes, Pr2BinaryStlsWithSolidHeaders)
{
    SIMOX_REQUIRE_SHARED("data/urdf/pr2");
    const fs::path meshes = simox::test::sharedPath("data/urdf/pr2/robots/pr2_description/meshes");
    const std::pair<const char*, std::size_t> files[] = {
        {"base_v0/pr2_wheel.stl", 1380}, {"torso_v0/torso.stl", 2092}, {"tilting_laser_v0/hok_tilt.stl", 516}};
    for (const auto& [name, triangles] : files)
    {
        const MeshFileHeader header = MeshFileHeader::read(meshes / name);
        EXPECT_TRUE(header.startsWith("solid")) << name;
        const MeshLoadResult r = MeshLoaderSet().load(meshes / name);
        EXPECT_EQ(r.format, "stl-binary") << name;
        EXPECT_EQ(r.mesh.numberOfTriangles(), triangles) << name;
        EXPECT_LT(r.mesh.numberOfVertices(), 3 * triangles) << name << ": vertices welded";
        const AxisAlignedBox box = computeAABB(r.mesh);
        std::cout << "  " << name << ": " << triangles << " triangles, AABB " << box.min.transpose()
                  << " / " << box.max.transpose() << " mm\n";
        // PR2 parts are tens of centimetres: metres ×1000, not raw numbers.
        EXPECT_GT(box.extents().maxCoeff(), 20.0f) << name;
        EXPECT_LT(box.extents().maxCoeff(), 2000.0f) << name;
    }
}
