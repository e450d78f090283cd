// simox config [--json] [--config FILE]: the effective configuration and where each value came
// from.
#include "command_line.hpp"
#include "commands.hpp"

#include <iomanip>
#include <iostream>
#include "json_output.hpp"

#include <nlohmann/json.hpp>
#include <simox/plugin/plugin_discovery.hpp>

namespace simox::tool
{

namespace
{

constexpr const char* kHelp = R"(usage: simox config [--json] [--config FILE]

Prints the effective configuration: the built-in defaults, overridden in turn by
$XDG_CONFIG_HOME/simox/simox.toml (or ~/.config/...), ./simox.toml, $SIMOX_CONFIG and
--config FILE, with the origin (FILE:LINE or built-in default) of every value, then checks
the selected backends against the plugins found and lists the parameters of every available
plugin with its current value and origin (a [KIND.NAME] table sets them).
Exit status: 0, or 2 for a bad configuration (reported as FILE:LINE: message), including an
unknown or wrongly typed plugin parameter and a [KIND.NAME] table for no plugin found.
)";

nlohmann::json toJson(const plugin::OptionValue& value)
{
    return std::visit([](const auto& v) { return nlohmann::json(v); }, value);
}

nlohmann::json originJson(const plugin::ConfigOrigin& origin)
{
    return {{"origin", origin.toString()},
            {"file", origin.builtInDefault() ? nlohmann::json() : nlohmann::json(origin.file)},
            {"line", origin.line}};
}

} // namespace

int runConfig(int argc, char** argv)
{
    const CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    rejectExtraArguments(options, "config");
    const plugin::Config config = loadToolConfig(options);
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    config.validate(registry);
    // Makes one object of every available plugin and applies its [KIND.NAME] table: throws
    // FILE:LINE for an unknown key or a wrong type (exit status 2).
    const std::vector<plugin::PluginParameters> parameters =
        plugin::describePluginParameters(registry, config);

    if (options.json)
    {
        nlohmann::json result;
        result["files"] = config.files();
        result["values"] = nlohmann::json::object();
        for (const auto& [key, entry] : config.entries())
        {
            nlohmann::json value = originJson(entry.origin);
            value["value"] = toJson(entry.value);
            result["values"][key] = value;
        }
        result["plugin_paths"] = nlohmann::json::array();
        for (const plugin::PluginPathEntry& path : config.pluginPaths())
        {
            nlohmann::json value = originJson(path.origin);
            value["path"] = path.path.string();
            result["plugin_paths"].push_back(value);
        }
        result["plugin_parameters"] = nlohmann::json::array();
        for (const plugin::PluginParameters& plugin : parameters)
        {
            nlohmann::json entry;
            entry["kind"] = plugin.kind;
            entry["name"] = plugin.name;
            entry["available"] = plugin.available;
            entry["error"] = plugin.error.empty() ? nlohmann::json() : nlohmann::json(plugin.error);
            entry["parameters"] = nlohmann::json::array();
            for (const plugin::PluginParameter& parameter : plugin.parameters)
            {
                nlohmann::json value = originJson(parameter.origin);
                value["name"] = parameter.info.name;
                value["value"] = toJson(parameter.info.value);
                value["default"] = toJson(parameter.info.defaultValue);
                value["description"] = parameter.info.description;
                entry["parameters"].push_back(value);
            }
            result["plugin_parameters"].push_back(entry);
        }
        std::cout << jsonText(result) << '\n';
        return 0;
    }

    std::cout << "files read (later ones take precedence):\n";
    if (config.files().empty())
        std::cout << "  (none: built-in defaults only)\n";
    for (const std::string& file : config.files())
        std::cout << "  " << file << '\n';
    std::cout << "\nvalues:\n";
    for (const auto& [key, entry] : config.entries())
        std::cout << "  " << std::left << std::setw(36)
                  << (key + " = " + plugin::optionToString(entry.value)) << "  # "
                  << entry.origin.toString() << '\n';
    std::cout << "\nplugin_paths:\n";
    if (config.pluginPaths().empty())
        std::cout << "  (none)\n";
    for (const plugin::PluginPathEntry& path : config.pluginPaths())
        std::cout << "  " << path.path.string() << "  # " << path.origin.toString() << '\n';
    std::cout << "\nplugin parameters ([KIND.NAME] tables):\n";
    for (const plugin::PluginParameters& plugin : parameters)
    {
        std::cout << "  [" << plugin.kind << "." << plugin.name << "]";
        if (!plugin.error.empty())
            std::cout << "  (not available: " << plugin.error << ")";
        else if (plugin.parameters.empty())
            std::cout << "  (no parameters)";
        std::cout << '\n';
        for (const plugin::PluginParameter& parameter : plugin.parameters)
            std::cout << "    " << std::left << std::setw(34)
                      << (parameter.info.name + " = " +
                          plugin::optionToString(parameter.info.value))
                      << "  # " << parameter.origin.toString() << ": " << parameter.info.description
                      << '\n';
    }
    return 0;
}

} // namespace simox::tool
