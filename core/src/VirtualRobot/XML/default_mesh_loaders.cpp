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
        simox::geometry::MeshLoaderSet set;
        try
        {
            const simox::plugin::Config config = simox::plugin::loadConfig(simox::plugin::ConfigSearch::fromEnvironment());
            simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(config);
            for (const std::string& name : registry.names(simox::geometry::MeshLoader::kPluginKind))
            {
                if (set.find(name))
                    continue;
                try
                {
                    set.add(registry.create<simox::geometry::MeshLoader>(name));
                }
                catch (const VirtualRobotException& e)
                {
                    std::cerr << "simox: warning: mesh loader plugin '" << name << "' unusable: " << e.what() << '\n';
                }
            }
        }
        catch (const VirtualRobotException& e)
        {
            std::cerr << "simox: warning: mesh loader plugins not available: " << e.what() << '\n';
        }
        return set;
    }();
    return loaders;
}

} // namespace VirtualRobot::xmlio
