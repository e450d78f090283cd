#include <simox/plugin/plugin_discovery.hpp>

namespace simox::plugin
{

// The implementations linked into libsimox-core, registered explicitly (no static-initialisation
// registry). A module that adds a built-in implementation adds one line here:
//     static constexpr PluginDescriptor kPqp = makeDescriptor<collision::CollisionBackend,
//                                                            collision::PqpBackend>("pqp", "...");
//     registry.addBuiltin(kPqp);
void registerBuiltinPlugins(PluginRegistry& registry)
{
    static_cast<void>(registry);
}

} // namespace simox::plugin
