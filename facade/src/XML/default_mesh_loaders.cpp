#include "load_defaults.hpp"

#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

namespace VirtualRobot::xmlio
{
namespace
{
struct DefaultLoadSettings
{
    simox::geometry::MeshLoaderSet loaders;
    bool strict = false;
};

// Built once, then only read: the manual's one-argument loadRobot() needs some default, and the
// loaders are stateless. Callers that want control pass RobotIO::LoadOptions.
const DefaultLoadSettings& defaultLoadSettings()
{
    static const DefaultLoadSettings settings = [] {
        DefaultLoadSettings s;
        try
        {
            const simox::plugin::Config config =
                simox::plugin::loadConfig(simox::plugin::ConfigSearch::fromEnvironment());
            if (const simox::plugin::ConfigEntry* strict = config.find("mesh-loader.strict"))
                s.strict = std::get<bool>(strict->value);
            simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(config);
            s.loaders = simox::geometry::MeshLoaderSet::withPlugins(registry, config);
        }
        catch (const VirtualRobotException& e)
        {
            // A broken config must not make robots unloadable: fall back to the built-ins.
            std::cerr << "simox: warning: mesh loader plugins not available: " << e.what() << '\n';
        }
        return s;
    }();
    return settings;
}
} // namespace

const simox::geometry::MeshLoaderSet& defaultMeshLoaders() { return defaultLoadSettings().loaders; }

bool defaultStrictMeshLoading() { return defaultLoadSettings().strict; }

simox::io::RobotDescription toEngine(RobotIO::RobotDescription description)
{
    switch (description)
    {
    case RobotIO::eCollisionModel:
        return simox::io::RobotDescription::CollisionModel;
    case RobotIO::eStructure:
        return simox::io::RobotDescription::Structure;
    case RobotIO::eFull:
        break;
    }
    return simox::io::RobotDescription::Full;
}

simox::io::LoadOptions engineLoadOptions(bool strict, const simox::WarningSink& warnings,
                                         const simox::geometry::MeshLoaderSet* meshLoaders,
                                         bool loadsMeshes)
{
    simox::io::LoadOptions options;
    for (const std::string& path : RuntimeEnvironment::getDataPaths())
        options.dataPaths.emplace_back(path);
    options.strict = strict;
    options.warnings = warnings ? warnings : simox::stderrWarningSink();
    options.meshLoaders = meshLoaders ? meshLoaders : loadsMeshes ? &defaultMeshLoaders() : nullptr;
    for (const auto& [name, folder] : RuntimeEnvironment::getPackagePaths())
        options.packages.emplace_back(name, folder);
    // ROS_PACKAGE_PATH: folders holding packages, separated by ':'.
    if (const char* ros = std::getenv("ROS_PACKAGE_PATH"))
    {
        std::string list = ros;
        for (std::size_t start = 0; start <= list.size();)
        {
            const std::size_t end = std::min(list.find(':', start), list.size());
            if (end > start)
                options.packageSearchPaths.emplace_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    return options;
}

} // namespace VirtualRobot::xmlio
