#include <simox/core/exception.hpp>
#include <simox/core/input_file.hpp>
#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <sstream>
#include <toml++/toml.h>

namespace simox::plugin
{

namespace
{

const char* typeName(const toml::node& node)
{
    switch (node.type())
    {
    case toml::node_type::table:
        return "table";
    case toml::node_type::array:
        return "array";
    case toml::node_type::string:
        return "string";
    case toml::node_type::integer:
        return "integer";
    case toml::node_type::floating_point:
        return "float";
    case toml::node_type::boolean:
        return "boolean";
    case toml::node_type::date:
        return "date";
    case toml::node_type::time:
        return "time";
    case toml::node_type::date_time:
        return "date-time";
    default:
        return "nothing";
    }
}

ConfigOrigin originOf(const toml::node& node, const std::string& sourceName)
{
    return ConfigOrigin{sourceName, static_cast<int>(node.source().begin.line)};
}

[[noreturn]] void fail(const ConfigOrigin& origin, const std::string& message)
{
    throw simox::Exception(origin.file, origin.line, message);
}

std::string joined(const std::vector<std::string>& names)
{
    std::string text;
    for (const std::string& name : names)
        text += (text.empty() ? "" : ", ") + name;
    return text.empty() ? "(none)" : text;
}

/// The option value of a TOML scalar, or false when the node is no scalar Simox supports.
bool toOptionValue(const toml::node& node, OptionValue& value)
{
    if (const auto* text = node.as_string())
        value = text->get();
    else if (const auto* integer = node.as_integer())
        value = integer->get();
    else if (const auto* number = node.as_floating_point())
        value = number->get();
    else if (const auto* flag = node.as_boolean())
        value = flag->get();
    else
        return false;
    return true;
}

} // namespace

Config::Config()
{
    // Only implementations built into the core are named here, so that every default runs
    // with no optional plugin installed (tests/plugins: BuiltinDefaults). Visualization defaults
    // to none (headless); mesh loaders are chosen per file type, not by one backend. The planner
    // (saba) default is added with its built-in.
    const ConfigOrigin builtIn;
    entries_["collision.backend"] = {std::string("pqp"), builtIn};
    entries_["ik-solver.backend"] = {std::string("jacobian"), builtIn};
    entries_["grasp-quality.backend"] = {std::string("wrench-space"), builtIn};
}

const std::vector<std::string>& Config::standardKinds()
{
    static const std::vector<std::string> kinds{"collision", "mesh-loader",   "visualization",
                                                "ik-solver", "planner",       "grasp-quality",
                                                "physics"};
    return kinds;
}

void Config::mergeFile(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in)
        throw simox::Exception("cannot read config file " + file.string());
    std::stringstream text;
    text << in.rdbuf();
    mergeText(text.str(), file.string());
}

void Config::mergeText(const std::string& text, const std::string& sourceName)
{
    toml::table root;
    try
    {
        root = toml::parse(text, sourceName);
    }
    catch (const toml::parse_error& error)
    {
        fail({sourceName, static_cast<int>(error.source().begin.line)},
             "syntax error: " + std::string(error.description()));
    }

    // Parse into copies first, so that a file with an error changes nothing.
    std::map<std::string, ConfigEntry> entries = entries_;
    std::map<std::string, ConfigOrigin> kindSections = kindSections_;
    std::vector<PluginPathEntry> newPaths;
    const std::filesystem::path baseDirectory = std::filesystem::absolute(sourceName).parent_path();

    for (const auto& [key, node] : root)
    {
        const std::string name(key.str());
        const ConfigOrigin origin = originOf(node, sourceName);
        if (name == "plugin_paths")
        {
            const toml::array* paths = node.as_array();
            if (paths == nullptr)
                fail(origin, "plugin_paths: expected an array of strings, got " +
                                 std::string(typeName(node)));
            for (const toml::node& item : *paths)
            {
                const auto* path = item.as_string();
                if (path == nullptr)
                    fail(originOf(item, sourceName),
                         "plugin_paths: expected a string, got " + std::string(typeName(item)));
                std::filesystem::path directory(path->get());
                if (directory.is_relative())
                    directory = baseDirectory / directory;
                newPaths.push_back({directory.lexically_normal(), originOf(item, sourceName)});
            }
            continue;
        }
        const toml::table* section = node.as_table();
        if (section == nullptr)
            fail(origin, "unknown key '" + name +
                             "': expected plugin_paths or a [kind] table (e.g. [collision])");
        kindSections[name] = origin;
        for (const auto& [optionKey, optionNode] : *section)
        {
            const std::string option(optionKey.str());
            const ConfigOrigin optionOrigin = originOf(optionNode, sourceName);
            if (option == "backend")
            {
                const auto* backend = optionNode.as_string();
                if (backend == nullptr)
                    fail(optionOrigin, name + ".backend: expected a string, got " +
                                           std::string(typeName(optionNode)));
                entries[name + ".backend"] = {backend->get(), optionOrigin};
                continue;
            }
            if (name == "mesh-loader" && option == "strict")
            {
                // A mesh that cannot be loaded fails the robot/object load instead of warning.
                const auto* strict = optionNode.as_boolean();
                if (strict == nullptr)
                    fail(optionOrigin, "mesh-loader.strict: expected a boolean, got " +
                                           std::string(typeName(optionNode)));
                entries["mesh-loader.strict"] = {OptionValue(strict->get()), optionOrigin};
                continue;
            }
            const toml::table* backendOptions = optionNode.as_table();
            if (backendOptions == nullptr)
                fail(optionOrigin, name + "." + option + ": expected 'backend' or a [" + name +
                                       "." + option + "] table of options, got a " +
                                       typeName(optionNode));
            for (const auto& [valueKey, valueNode] : *backendOptions)
            {
                const std::string fullKey = name + "." + option + "." + std::string(valueKey.str());
                OptionValue value;
                if (!toOptionValue(valueNode, value))
                    fail(originOf(valueNode, sourceName),
                         fullKey + ": expected a boolean, integer, float or string, got " +
                             typeName(valueNode));
                entries[fullKey] = {std::move(value), originOf(valueNode, sourceName)};
            }
        }
    }

    entries_ = std::move(entries);
    kindSections_ = std::move(kindSections);
    // A later (higher-precedence) file's folders are searched first.
    pluginPaths_.insert(pluginPaths_.begin(), newPaths.begin(), newPaths.end());
    files_.push_back(sourceName);
}

std::string Config::backend(const std::string& kind) const
{
    const ConfigEntry* entry = find(kind + ".backend");
    const std::string* name = entry != nullptr ? std::get_if<std::string>(&entry->value) : nullptr;
    return name != nullptr ? *name : std::string();
}

std::map<std::string, ConfigEntry> Config::optionEntries(const std::string& kind,
                                                         const std::string& backend) const
{
    const std::string prefix = kind + "." + backend + ".";
    std::map<std::string, ConfigEntry> result;
    for (auto it = entries_.lower_bound(prefix);
         it != entries_.end() && it->first.rfind(prefix, 0) == 0; ++it)
        result[it->first.substr(prefix.size())] = it->second;
    return result;
}

std::map<std::string, OptionValue> Config::options(const std::string& kind,
                                                   const std::string& backend) const
{
    const std::string prefix = kind + "." + backend + ".";
    std::map<std::string, OptionValue> result;
    for (auto it = entries_.lower_bound(prefix);
         it != entries_.end() && it->first.rfind(prefix, 0) == 0; ++it)
        result[it->first.substr(prefix.size())] = it->second.value;
    return result;
}

const ConfigEntry* Config::find(const std::string& key) const
{
    auto found = entries_.find(key);
    return found != entries_.end() ? &found->second : nullptr;
}

void Config::validate(const PluginRegistry& registry) const
{
    std::vector<std::string> knownKinds = standardKinds();
    for (const PluginInfo& info : registry.plugins())
        if (info.loaded() &&
            std::find(knownKinds.begin(), knownKinds.end(), info.kind) == knownKinds.end())
            knownKinds.push_back(info.kind);

    for (const auto& [kind, origin] : kindSections_)
        if (std::find(knownKinds.begin(), knownKinds.end(), kind) == knownKinds.end())
            fail(origin, "unknown plugin kind [" + kind + "]; known kinds: " + joined(knownKinds));

    for (const auto& [key, entry] : entries_)
    {
        const std::string suffix = ".backend";
        if (entry.origin.builtInDefault() || key.size() <= suffix.size() ||
            key.compare(key.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        const std::string kind = key.substr(0, key.size() - suffix.size());
        // A selection is KIND.backend (a string); KIND.NAME.backend is an option named "backend"
        // of plugin NAME ([mesh-loader] x.backend = false), checked by the plugin, not here.
        const std::string* selected = std::get_if<std::string>(&entry.value);
        if (kind.find('.') != std::string::npos || selected == nullptr)
            continue;
        const std::string& backend = *selected;
        if (registry.contains(kind, backend))
            continue;
        fail(entry.origin, "unknown " + kind + " backend \"" + backend + "\"; backends found for " +
                               kind + ": " + joined(registry.names(kind)) +
                               registry.refusalsFor(kind, backend));
    }
}

namespace
{
std::mutex processConfigMutex;
std::filesystem::path processConfig;
} // namespace

void ConfigSearch::setProcessConfigFile(const std::filesystem::path& file)
{
    std::lock_guard lock(processConfigMutex);
    processConfig = file;
}

std::filesystem::path ConfigSearch::processConfigFile()
{
    std::lock_guard lock(processConfigMutex);
    return processConfig;
}

ConfigSearch ConfigSearch::fromEnvironment(const std::filesystem::path& commandLineFile)
{
    ConfigSearch search;
    search.commandLineFile = commandLineFile.empty() ? processConfigFile() : commandLineFile;
    if (const char* file = std::getenv("SIMOX_CONFIG"); file != nullptr && file[0] != '\0')
        search.environmentFile = file;
    std::error_code error;
    search.workingDirectory = std::filesystem::current_path(error);
    if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && xdg[0] != '\0')
        search.userConfigHome = xdg;
    else if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0')
        search.userConfigHome = std::filesystem::path(home) / ".config";
    return search;
}

Config loadConfig(const ConfigSearch& search)
{
    Config config;
    std::vector<std::filesystem::path> read;
    auto merge = [&](const std::filesystem::path& file, bool required, const std::string& what)
    {
        if (const std::string why = whyNotARegularFile(file); !why.empty())
        {
            if (required)
                throw simox::Exception(what + " names " + file.string() + ": " + why);
            return;
        }
        std::error_code error;
        const std::filesystem::path canonical = std::filesystem::weakly_canonical(file, error);
        if (std::find(read.begin(), read.end(), canonical) != read.end())
            return;
        read.push_back(canonical);
        config.mergeFile(file);
    };
    if (!search.userConfigHome.empty())
        merge(search.userConfigHome / "simox" / "simox.toml", false, "");
    if (!search.workingDirectory.empty())
        merge(search.workingDirectory / "simox.toml", false, "");
    if (!search.environmentFile.empty())
        merge(search.environmentFile, true, "SIMOX_CONFIG");
    if (!search.commandLineFile.empty())
        merge(search.commandLineFile, true, "--config");
    return config;
}

} // namespace simox::plugin
