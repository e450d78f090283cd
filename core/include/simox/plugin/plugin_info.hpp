#pragma once

#include <string>

namespace simox::plugin
{

enum class PluginStatus
{
    Loaded,  ///< usable: create() may be called
    Refused, ///< found but not usable; `reason` says why
};

/// What the registry knows about one plugin it found (or one file it could not use).
struct PluginInfo
{
    /// Empty when the file was refused before its descriptor could be read.
    std::string name;
    std::string kind;
    std::string description;
    /// The library file, or "" for a built-in implementation.
    std::string file;
    /// "3.0.0": the core version the plugin was built against ("" if unknown).
    std::string coreVersion;
    PluginStatus status = PluginStatus::Loaded;
    /// Why it was refused; "" when loaded.
    std::string reason;

    bool builtIn() const { return file.empty(); }
    bool loaded() const { return status == PluginStatus::Loaded; }
};

inline const char* toString(PluginStatus status)
{
    return status == PluginStatus::Loaded ? "loaded" : "refused";
}

} // namespace simox::plugin
