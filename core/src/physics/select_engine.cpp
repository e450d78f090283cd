#include <simox/core/exception.hpp>
#include <simox/physics/select_engine.hpp>
#include <simox/plugin/plugin_options.hpp>

namespace simox::physics
{

std::string selectEngineName(const plugin::PluginRegistry& registry, const plugin::Config& config,
                             const std::string& requested)
{
    const std::string kind = PhysicsEngine::kPluginKind;
    const std::vector<std::string> found = registry.names(kind);
    std::string list;
    for (const std::string& name : found)
        list += (list.empty() ? "" : ", ") + name;
    if (list.empty())
        list = "none (build the bullet or ode plugin: libbullet-dev, libode-dev)";
    auto missing = [&](const std::string& name)
    {
        return "unknown physics backend \"" + name + "\"; backends found for physics: " + list +
               registry.refusalsFor(kind, name);
    };
    if (!requested.empty())
    {
        if (!registry.contains(kind, requested))
            throw simox::Exception(missing(requested));
        return requested;
    }
    const std::string configured = config.backend(kind);
    if (!configured.empty())
    {
        if (registry.contains(kind, configured))
            return configured;
        const plugin::ConfigEntry* entry = config.find(kind + ".backend");
        if (entry && !entry->origin.builtInDefault())
            throw simox::Exception(entry->origin.file, entry->origin.line, missing(configured));
        throw simox::Exception(missing(configured));
    }
    for (const char* preferred : {"bullet", "ode"})
        if (registry.contains(kind, preferred))
            return preferred;
    if (found.empty())
        throw simox::Exception("no physics engine: backends found for physics: " + list);
    return found.front();
}

std::shared_ptr<PhysicsEngine> createEngine(plugin::PluginRegistry& registry,
                                            const plugin::Config& config,
                                            const std::string& requested)
{
    return plugin::createConfigured<PhysicsEngine>(registry, config,
                                                   selectEngineName(registry, config, requested));
}

} // namespace simox::physics
