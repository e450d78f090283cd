#pragma once

#include <filesystem>
#include <map>
#include <simox/core/export.hpp>
#include <simox/plugin/option_value.hpp>
#include <string>
#include <vector>

namespace simox::plugin
{

class PluginRegistry;

/// Where a configuration value came from.
struct ConfigOrigin
{
    /// The config file, or "" for a built-in default.
    std::string file;
    int line = 0;

    bool builtInDefault() const { return file.empty(); }
    /// "FILE:LINE" or "built-in default".
    std::string toString() const
    {
        return file.empty() ? "built-in default" : file + ":" + std::to_string(line);
    }
};

struct ConfigEntry
{
    OptionValue value;
    ConfigOrigin origin;
};

struct PluginPathEntry
{
    /// Absolute; a relative path in a file is taken relative to that file's folder.
    std::filesystem::path path;
    ConfigOrigin origin;
};

/// The places loadConfig() reads, given explicitly so tests and tools need not touch the
/// process environment. Each is optional ("" / empty path = skip).
struct SIMOX_CORE_EXPORT ConfigSearch
{
    std::filesystem::path commandLineFile;  ///< --config FILE (must exist if given)
    std::filesystem::path environmentFile;  ///< $SIMOX_CONFIG (must exist if set)
    std::filesystem::path workingDirectory; ///< looks for ./simox.toml
    std::filesystem::path userConfigHome;   ///< looks for <dir>/simox/simox.toml

    /// From the process: the given --config file (else the process's, setProcessConfigFile),
    /// SIMOX_CONFIG, the current directory and $XDG_CONFIG_HOME (or ~/.config).
    static ConfigSearch fromEnvironment(const std::filesystem::path& commandLineFile = {});

    /// The --config FILE of this process's command line: fromEnvironment() reads it when it is
    /// given no file, so library code that loads the configuration by itself (the facade's
    /// default mesh loaders and its strict mode) reads the same files as the command that the
    /// user gave --config. Empty: none. Set it once, before other threads load configurations.
    static void setProcessConfigFile(const std::filesystem::path& file);
    static std::filesystem::path processConfigFile();
};

/// The effective configuration: which backend serves each kind, per-backend options and extra
/// plugin folders, each value with its origin.
///
///     plugin_paths = ["/opt/my-plugins"]
///     [collision]
///     backend = "fcl"
///     [planner.saba]
///     sampling_size = 0.05
///
/// Values are stored under dotted keys ("collision.backend", "planner.saba.sampling_size").
/// Files are layered: a value from a file of higher precedence replaces the same key of a
/// lower one; every other value stays.
class SIMOX_CORE_EXPORT Config
{
  public:
    /// The built-in defaults, which name only built-in implementations.
    Config();

    /// Layers `file` over the values so far. Throws simox::Exception `FILE:LINE: message`
    /// for a syntax error, a value of the wrong type or an unknown key.
    void mergeFile(const std::filesystem::path& file);

    /// mergeFile() for text in memory; `sourceName` stands in for the file name in messages.
    void mergeText(const std::string& text, const std::string& sourceName);

    /// The backend selected for `kind`, or "" when none is.
    std::string backend(const std::string& kind) const;

    /// The options given for one backend ("planner", "saba" -> {"sampling_size": 0.05}).
    std::map<std::string, OptionValue> options(const std::string& kind,
                                               const std::string& backend) const;

    /// options() with the origin of each value, for messages that name FILE:LINE.
    std::map<std::string, ConfigEntry> optionEntries(const std::string& kind,
                                                     const std::string& backend) const;

    /// The entry for a dotted key, or nullptr.
    const ConfigEntry* find(const std::string& key) const;

    const std::map<std::string, ConfigEntry>& entries() const { return entries_; }

    /// Extra plugin folders, highest precedence first.
    const std::vector<PluginPathEntry>& pluginPaths() const { return pluginPaths_; }

    /// The files read, lowest precedence first.
    const std::vector<std::string>& files() const { return files_; }

    /// Checks the selection against what `registry` found. Throws simox::Exception
    /// `FILE:LINE: message` for a section of an unknown kind or a backend no plugin provides,
    /// listing the backends found for that kind. Built-in defaults are not checked: a default
    /// whose implementation is missing fails when it is created.
    void validate(const PluginRegistry& registry) const;

    /// The kinds the core defines interfaces for.
    static const std::vector<std::string>& standardKinds();

  private:
    std::map<std::string, ConfigEntry> entries_;
    std::vector<PluginPathEntry> pluginPaths_;
    std::vector<std::string> files_;
    /// Where each [kind] section was opened, for validate().
    std::map<std::string, ConfigOrigin> kindSections_;
};

/// Reads the defaults, then the files of `search` from lowest to highest precedence: the
/// user's config folder, ./simox.toml, $SIMOX_CONFIG, --config.
SIMOX_CORE_EXPORT Config loadConfig(const ConfigSearch& search);

} // namespace simox::plugin
