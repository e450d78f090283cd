// simox plugins [--json] [--config FILE]: what was found, loaded, refused (and why), and which
// backend each kind uses.
#include "command_line.hpp"
#include "commands.hpp"

#include <simox/core/exception.hpp>
#include <algorithm>
#include <iomanip>
#include <iostream>
#include "json_output.hpp"

#include <nlohmann/json.hpp>
#include <simox/plugin/plugin_discovery.hpp>

namespace simox::tool
{

namespace
{

constexpr const char* kHelp = R"(usage: simox plugins [--json] [--config FILE]

Searches the plugin folders (SIMOX_PLUGIN_PATH, the config's plugin_paths, the build tree's or
the install's lib/simox/plugins), lists every plugin found with its status, the reason for each
refusal, and the backend the configuration selects for each kind.
Exit status: 0, or 2 when the configuration selects a backend that was not found.
)";

std::vector<std::string> kindsToShow(const plugin::PluginRegistry& registry)
{
    std::vector<std::string> kinds = plugin::Config::standardKinds();
    for (const plugin::PluginInfo& info : registry.plugins())
        if (info.loaded() && std::find(kinds.begin(), kinds.end(), info.kind) == kinds.end())
            kinds.push_back(info.kind);
    return kinds;
}

nlohmann::json toJson(const std::vector<plugin::PluginSearchPath>& paths,
                      const plugin::PluginRegistry& registry, const plugin::Config& config)
{
    nlohmann::json result;
    result["plugins"] = nlohmann::json::array();
    for (const plugin::PluginInfo& info : registry.plugins())
    {
        nlohmann::json entry;
        entry["name"] = info.name.empty() ? nlohmann::json() : nlohmann::json(info.name);
        entry["kind"] = info.kind.empty() ? nlohmann::json() : nlohmann::json(info.kind);
        entry["file"] = info.builtIn() ? nlohmann::json() : nlohmann::json(info.file);
        entry["builtin"] = info.builtIn();
        entry["status"] = plugin::toString(info.status);
        entry["reason"] = info.loaded() ? nlohmann::json() : nlohmann::json(info.reason);
        entry["description"] = info.description;
        entry["core_version"] = info.coreVersion;
        result["plugins"].push_back(entry);
    }
    result["selected"] = nlohmann::json::object();
    for (const std::string& kind : kindsToShow(registry))
    {
        const std::string backend = config.backend(kind);
        result["selected"][kind] = backend.empty() ? nlohmann::json() : nlohmann::json(backend);
    }
    result["search_paths"] = nlohmann::json::array();
    for (const plugin::PluginSearchPath& path : paths)
        result["search_paths"].push_back(
            {{"directory", path.directory.string()}, {"origin", path.origin}});
    return result;
}

void printText(const std::vector<plugin::PluginSearchPath>& paths,
               const plugin::PluginRegistry& registry, const plugin::Config& config,
               std::ostream& out)
{
    out << "search path:\n";
    for (const plugin::PluginSearchPath& path : paths)
        out << "  " << path.directory.string() << "  (" << path.origin << ")\n";
    out << "\nplugins:\n";
    const auto plugins = registry.plugins();
    if (plugins.empty())
        out << "  (none)\n";
    for (const plugin::PluginInfo& info : plugins)
    {
        out << "  " << std::left << std::setw(8) << plugin::toString(info.status) << ' '
            << std::setw(14) << (info.kind.empty() ? "?" : info.kind) << ' ' << std::setw(14)
            << (info.name.empty() ? "?" : info.name) << ' '
            << (info.builtIn() ? "(built-in)" : info.file) << '\n';
        if (!info.loaded())
            out << "           reason: " << info.reason << '\n';
        else if (!info.description.empty())
            out << "           " << info.description << '\n';
    }
    out << "\nselected:\n";
    for (const std::string& kind : kindsToShow(registry))
    {
        const std::string backend = config.backend(kind);
        out << "  " << std::left << std::setw(14) << kind << ' ';
        if (backend.empty())
        {
            out << "(none)\n";
            continue;
        }
        const plugin::ConfigEntry* entry = config.find(kind + ".backend");
        out << backend << "  (" << entry->origin.toString() << ")"
            << (registry.contains(kind, backend) ? "" : "  NOT AVAILABLE") << '\n';
    }
}

} // namespace

int runPlugins(int argc, char** argv)
{
    const CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    rejectExtraArguments(options, "plugins");
    const plugin::Config config = loadToolConfig(options);
    const auto paths = plugin::pluginSearchPaths(config);
    const plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    if (options.json)
        std::cout << jsonText(toJson(paths, registry, config)) << '\n';
    else
        printText(paths, registry, config, std::cout);
    // The listing is printed first: it is what one needs to understand the error.
    config.validate(registry);
    return 0;
}

} // namespace simox::tool
