// Mesh loading benchmark: every mesh the ArmarIII robot files and the Panda URDF reference,
// loaded through the built-in loaders plus the coin and assimp plugins (linked directly).
// Usage: bench_meshes [SHARED_DIR] [REPETITIONS]. Prints a table, then one JSON object.
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugins/assimp/assimp_mesh_loader.hpp>
#include <simox/plugins/coin/coin_mesh_loader.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{

std::string readText(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Mesh files named in <File> tags of the XML files directly in `directory`.
std::vector<fs::path> simoxMeshes(const fs::path& directory, const fs::path& dataRoot)
{
    std::set<fs::path> files;
    const std::regex fileTag(R"(<File[^>]*>\s*([^<]*?\.(iv|wrl|stl))\s*</File>)", std::regex::icase);
    for (const auto& entry : fs::directory_iterator(directory))
    {
        if (entry.path().extension() != ".xml")
            continue;
        const std::string text = readText(entry.path());
        for (auto it = std::sregex_iterator(text.begin(), text.end(), fileTag);
             it != std::sregex_iterator(); ++it)
            for (const fs::path& candidate : {directory / (*it)[1].str(), dataRoot / (*it)[1].str()})
                if (fs::is_regular_file(candidate))
                {
                    files.insert(fs::canonical(candidate));
                    break;
                }
    }
    return {files.begin(), files.end()};
}

/// Mesh files of a URDF; package://example-robot-data/ is `package`.
std::vector<fs::path> urdfMeshes(const fs::path& urdf, const fs::path& package)
{
    std::set<fs::path> files;
    const std::string text = readText(urdf);
    const std::regex meshTag(R"(<mesh\s+filename=\"package://example-robot-data/([^\"]+)\")");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), meshTag);
         it != std::sregex_iterator(); ++it)
        if (fs::is_regular_file(package / (*it)[1].str()))
            files.insert(fs::canonical(package / (*it)[1].str()));
    return {files.begin(), files.end()};
}

struct Measurement
{
    std::string name;
    std::size_t files = 0;
    std::size_t triangles = 0;
    std::size_t vertices = 0;
    double minMs = 0, medianMs = 0, maxMs = 0;
};

Measurement measure(const std::string& name, const std::vector<fs::path>& files,
                    const simox::geometry::MeshLoaderSet& loaders, int repetitions)
{
    Measurement m;
    m.name = name;
    m.files = files.size();
    std::vector<double> times;
    for (int r = 0; r < repetitions; ++r)
    {
        std::size_t triangles = 0, vertices = 0;
        const auto start = std::chrono::steady_clock::now();
        for (const fs::path& file : files)
        {
            const simox::geometry::MeshLoadResult result = loaders.load(file);
            triangles += result.mesh.numberOfTriangles();
            vertices += result.mesh.numberOfVertices();
        }
        times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        m.triangles = triangles;
        m.vertices = vertices;
    }
    std::sort(times.begin(), times.end());
    m.minMs = times.front();
    m.medianMs = times[times.size() / 2];
    m.maxMs = times.back();
    return m;
}

} // namespace

int main(int argc, char** argv)
{
    const fs::path shared = argc > 1 ? fs::path(argv[1]) : fs::path(SIMOX_SHARED_DIR);
    const int repetitions = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
    const fs::path simoxData = shared / "data/simox";
    const fs::path armar = simoxData / "robots/ArmarIII";
    const fs::path panda = shared / "data/urdf/panda";
    if (!fs::is_directory(armar) || !fs::is_directory(panda))
    {
        std::cerr << "bench_meshes: missing " << armar << " or " << panda << '\n';
        return 1;
    }

    simox::geometry::MeshLoaderSet loaders;
    loaders.add(std::make_shared<simox::coin::CoinMeshLoader>());
    loaders.add(std::make_shared<simox::assimp::AssimpMeshLoader>());

    std::vector<Measurement> results;
    try
    {
        results.push_back(measure("ArmarIII (Inventor/VRML via coin)", simoxMeshes(armar, simoxData),
                                  loaders, repetitions));
        const fs::path urdf = panda / "robots/panda_description/urdf/panda.urdf";
        results.push_back(measure("Panda URDF (DAE via assimp, STL built-in)",
                                  urdfMeshes(urdf, panda), loaders, repetitions));
    }
    catch (const std::exception& e)
    {
        std::cerr << "bench_meshes: " << e.what() << '\n';
        return 1;
    }

    std::printf("%-44s %6s %10s %10s %10s %10s %10s\n", "set", "files", "triangles", "vertices",
                "min ms", "median ms", "max ms");
    for (const Measurement& m : results)
        std::printf("%-44s %6zu %10zu %10zu %10.1f %10.1f %10.1f\n", m.name.c_str(), m.files,
                    m.triangles, m.vertices, m.minMs, m.medianMs, m.maxMs);
    std::printf("{\"benchmark\": \"bench_meshes\", \"repetitions\": %d, \"results\": [", repetitions);
    for (std::size_t i = 0; i < results.size(); ++i)
    {
        const Measurement& m = results[i];
        std::printf("%s{\"set\": \"%s\", \"files\": %zu, \"triangles\": %zu, \"vertices\": %zu, "
                    "\"min_ms\": %.2f, \"median_ms\": %.2f, \"max_ms\": %.2f}",
                    i ? ", " : "", m.name.c_str(), m.files, m.triangles, m.vertices, m.minMs,
                    m.medianMs, m.maxMs);
    }
    std::printf("]}\n");
    return 0;
}
