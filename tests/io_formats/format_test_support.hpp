#pragma once
// Shared pieces of the URDF/SRDF/MJCF tests: the shared robots' paths, the mesh loaders with the
// plugins of this build, CSV configurations, files written for bad-input tests.

#include "shared_data.hpp"
#include "temp_dir.hpp"

#include <simox/core/exception.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace simox::test
{

inline std::string urdfPath(const std::string& relative) { return "data/urdf/" + relative; }

/// The built-in loaders plus this build's mesh-loader plugins (assimp reads the DAE visuals).
inline const geometry::MeshLoaderSet& pluginMeshLoaders()
{
    static plugin::PluginRegistry registry;
    static const geometry::MeshLoaderSet loaders = [] {
        registry.loadDirectory(std::filesystem::path(SIMOX_BINARY_DIR) / "lib/simox/plugins");
        return geometry::MeshLoaderSet::withPlugins(registry);
    }();
    return loaders;
}

inline bool haveAssimp() { return pluginMeshLoaders().find("assimp") != nullptr; }

/// The rows of a CSV file with a header line, as numbers.
inline std::vector<std::vector<double>> readCsv(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line))
    {
        if (line.empty())
            continue;
        std::vector<double> row;
        std::stringstream s(line);
        std::string cell;
        while (std::getline(s, cell, ','))
            row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

inline void writeText(const std::filesystem::path& file, const std::string& text)
{
    std::ofstream out(file);
    out << text;
}

/// The message of the simox::Exception that loading `file` throws ("" when none is thrown).
inline std::string loadError(const std::filesystem::path& file, io::LoadOptions options = {})
{
    try
    {
        io::loadRobotModel(file, options);
    }
    catch (const simox::Exception& e)
    {
        return e.what();
    }
    return "";
}

} // namespace simox::test
