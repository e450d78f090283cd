#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <simox/plugin/plugin_discovery.hpp>
#include <sstream>

namespace simox::plugin
{

namespace
{

std::filesystem::path canonicalOrSelf(const std::filesystem::path& path)
{
    std::error_code error;
    std::filesystem::path canonical = std::filesystem::weakly_canonical(path, error);
    return error ? path : canonical;
}

/// The folder holding this libsimox-core.
std::filesystem::path coreLibraryDirectory()
{
    boost::system::error_code error;
    const auto location = boost::dll::this_line_location(error);
    if (error)
        return {};
    return canonicalOrSelf(std::filesystem::path(location.string()).parent_path());
}

} // namespace

std::vector<PluginSearchPath> pluginSearchPaths(const Config& config,
                                                const std::string& environmentPluginPath)
{
    std::vector<PluginSearchPath> paths;
    auto add = [&paths](const std::filesystem::path& directory, const std::string& origin)
    {
        if (directory.empty())
            return;
        const std::filesystem::path canonical = canonicalOrSelf(directory);
        for (const PluginSearchPath& known : paths)
            if (known.directory == canonical)
                return;
        paths.push_back({canonical, origin});
    };

    std::stringstream list(environmentPluginPath);
    for (std::string item; std::getline(list, item, ':');)
        add(item, "SIMOX_PLUGIN_PATH");
    for (const PluginPathEntry& entry : config.pluginPaths())
        add(entry.path, entry.origin.toString());

    // A build tree's core loads the build tree's plugins; an installed core the install's, found
    // beside the library so that a relocated install (cmake --install --prefix) still works.
    const std::filesystem::path libraryDirectory = coreLibraryDirectory();
    if (!libraryDirectory.empty() && libraryDirectory == canonicalOrSelf(SIMOX_BUILD_LIBRARY_DIR))
    {
        add(SIMOX_BUILD_PLUGIN_DIR, "build tree");
    }
    else
    {
        if (!libraryDirectory.empty())
            add(libraryDirectory / "simox" / "plugins", "install");
        add(SIMOX_INSTALL_PLUGIN_DIR, "install");
    }
    return paths;
}

std::vector<PluginSearchPath> pluginSearchPaths(const Config& config)
{
    const char* environment = std::getenv("SIMOX_PLUGIN_PATH");
    return pluginSearchPaths(config, environment != nullptr ? environment : "");
}

PluginRegistry discoverPlugins(const Config& config)
{
    PluginRegistry registry;
    registerBuiltinPlugins(registry);
    for (const PluginSearchPath& path : pluginSearchPaths(config))
        registry.loadDirectory(path.directory);
    return registry;
}

} // namespace simox::plugin
