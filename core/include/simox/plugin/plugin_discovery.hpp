#pragma once

#include <simox/core/exception.hpp>
#include <filesystem>
#include <memory>
#include <simox/core/export.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <string>
#include <vector>

namespace simox::plugin
{

struct PluginSearchPath
{
    std::filesystem::path directory;
    /// Why it is searched: "SIMOX_PLUGIN_PATH", "FILE:LINE" of a config, "build tree", "install".
    std::string origin;
};

/// The folders to search, in order (the first plugin of a name wins): $SIMOX_PLUGIN_PATH as
/// given in `environmentPluginPath` (':'-separated), the config's plugin_paths, then the build
/// tree's plugin folder when this libsimox-core is the build tree's, else the install's
/// lib/simox/plugins beside this libsimox-core.
SIMOX_CORE_EXPORT std::vector<PluginSearchPath>
pluginSearchPaths(const Config& config, const std::string& environmentPluginPath);

/// pluginSearchPaths() with $SIMOX_PLUGIN_PATH read from the process environment.
SIMOX_CORE_EXPORT std::vector<PluginSearchPath> pluginSearchPaths(const Config& config);

/// Adds the implementations linked into libsimox-core (the defaults that need no plugin).
SIMOX_CORE_EXPORT void registerBuiltinPlugins(PluginRegistry& registry);

/// A registry with the built-in implementations and every plugin in pluginSearchPaths(config).
/// Does not validate the config against it; call config.validate(registry) for that.
SIMOX_CORE_EXPORT PluginRegistry discoverPlugins(const Config& config);

/// A new object of the backend the config selects for Interface's kind, with the config's
/// [KIND.NAME] options applied (createConfigured). Throws a simox::Exception when no
/// backend is selected, it cannot be created or an option is unknown or of the wrong type.
template <class Interface>
std::shared_ptr<Interface> createSelected(PluginRegistry& registry, const Config& config)
{
    const std::string backend = config.backend(Interface::kPluginKind);
    if (backend.empty())
        throw simox::Exception(std::string("no ") + Interface::kPluginKind +
                                                  " backend is selected; set [" +
                                                  Interface::kPluginKind + "] backend = \"...\"");
    return createConfigured<Interface>(registry, config, backend);
}

} // namespace simox::plugin
