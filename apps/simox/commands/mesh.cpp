// simox mesh FILE [--json] [--config FILE]: what a mesh file holds once loaded (in mm) and which
// loader read it.
#include "command_line.hpp"
#include "commands.hpp"

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugin/plugin_discovery.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace simox::tool
{

namespace
{

constexpr const char* kHelp = R"(usage: simox mesh FILE [--json] [--config FILE]

Loads FILE with the first mesh loader that recognises its content: the built-in STL and OBJ
readers, then the mesh-loader plugins found (coin: Inventor/VRML, assimp: COLLADA, PLY, glTF, ...).
A [mesh-loader] backend in the configuration is tried first. Prints the triangle and vertex
counts and the axis-aligned box in millimetres, after the format's unit conversion
(docs/file-formats.md, "Mesh units").
JSON keys: triangles, vertices, aabb {min, max}, loader, format, unit_scale, materials, warnings.
)";

nlohmann::json vector(const Eigen::Vector3f& v)
{
    return nlohmann::json::array({v.x(), v.y(), v.z()});
}

} // namespace

int runMesh(int argc, char** argv)
{
    const CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    rejectUnknownOptions(options.rest, "mesh");
    if (options.rest.size() != 1)
        throw UsageError("mesh: expected one FILE, got " + std::to_string(options.rest.size()) +
                         " arguments (simox mesh --help)");
    const plugin::Config config = loadToolConfig(options);
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    geometry::MeshLoaderSet loaders = geometry::MeshLoaderSet::withPlugins(registry, config);
    const std::string preferred = config.backend(geometry::MeshLoader::kPluginKind);
    if (!preferred.empty() && registry.contains(geometry::MeshLoader::kPluginKind, preferred))
        loaders.prepend(
            plugin::createConfigured<geometry::MeshLoader>(registry, config, preferred));

    const std::filesystem::path file = options.rest.front();
    const geometry::MeshLoadResult result = loaders.load(file);
    const geometry::AxisAlignedBox box = geometry::computeAABB(result.mesh);

    if (options.json)
    {
        nlohmann::json out;
        out["file"] = file.string();
        out["triangles"] = result.mesh.numberOfTriangles();
        out["vertices"] = result.mesh.numberOfVertices();
        out["aabb"] = box.empty() ? nlohmann::json()
                                  : nlohmann::json{{"min", vector(box.min)}, {"max", vector(box.max)}};
        out["loader"] = result.loader;
        out["format"] = result.format;
        out["unit_scale"] = result.unitScale;
        out["materials"] = result.mesh.materials.size();
        out["warnings"] = nlohmann::json::array();
        for (const Warning& w : result.warnings)
            out["warnings"].push_back(w.toString());
        std::cout << jsonText(out) << '\n';
        return 0;
    }
    std::cout << file.string() << '\n'
              << "  loader     " << result.loader << " (" << result.format << ")\n"
              << "  units      file coordinates x" << result.unitScale << " -> mm\n"
              << "  triangles  " << result.mesh.numberOfTriangles() << '\n'
              << "  vertices   " << result.mesh.numberOfVertices() << '\n'
              << "  materials  " << result.mesh.materials.size() << '\n';
    if (!box.empty())
        std::cout << "  aabb min   " << box.min.x() << ' ' << box.min.y() << ' ' << box.min.z()
                  << " mm\n"
                  << "  aabb max   " << box.max.x() << ' ' << box.max.y() << ' ' << box.max.z()
                  << " mm\n";
    for (const Warning& w : result.warnings)
        std::cout << "  " << w.toString() << '\n';
    return 0;
}

} // namespace simox::tool
