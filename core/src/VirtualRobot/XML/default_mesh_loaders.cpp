#include "robot_reader.hpp"

#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <VirtualRobot/VirtualRobotException.h>

#include <iostream>

namespace VirtualRobot::xmlio
{

const simox::geometry::MeshLoaderSet& defaultMeshLoaders()
{
    // Built once, then only read: the manual's one-argument loadRobot() needs some default, and
    // the loaders are stateless. Callers that want control pass LoadOptions::meshLoaders.
    static const simox::geometry::MeshLoaderSet loaders = [] {
        try
        {
            const simox::plugin::Config config =
                simox::plugin::loadConfig(simox::plugin::ConfigSearch::fromEnvironment());
            simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(config);
            return simox::geometry::MeshLoaderSet::withPlugins(registry);
        }
        catch (const VirtualRobotException& e)
        {
            // A broken config must not make robots unloadable: fall back to the built-ins.
            std::cerr << "simox: warning: mesh loader plugins not available: " << e.what() << '\n';
            return simox::geometry::MeshLoaderSet();
        }
    }();
    return loaders;
}

} // namespace VirtualRobot::xmlio
