// Fuzz harness: the TOML configuration (simox::plugin::Config::mergeText), then what every
// command does with a config: check its selections against a registry (an empty one: the harness
// links no plugin, and must not dlopen folders an input names) and give each built-in mesh loader
// its [mesh-loader.NAME] options.

#include "fuzz_support.hpp"

#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_registry.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static simox::plugin::PluginRegistry registry;
    const std::string text = simox::fuzz::asString(data, size);
    const std::string source = "fuzz.toml";
    simox::fuzz::runGuarded("fuzz_config_toml", source, [&] {
        simox::plugin::Config config;
        config.mergeText(text, source);
        // Layered twice: a second file over the first must also hold.
        config.mergeText(text, source);
        for (const auto& [key, entry] : config.entries())
            (void)entry.origin.toString();
        for (const simox::plugin::PluginPathEntry& path : config.pluginPaths())
            (void)path.origin.toString();
        config.validate(registry);
        (void)simox::geometry::MeshLoaderSet::withPlugins(registry, config);
    });
    return 0;
}
