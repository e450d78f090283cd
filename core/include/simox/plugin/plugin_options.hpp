#pragma once
// Options reach plugins: the [KIND.NAME] table of a config applied to a created plugin object.

#include <memory>
#include <simox/core/exception.hpp>
#include <simox/core/export.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/parameters.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace simox::plugin
{

namespace detail
{
/// Whether T has declared parameters (derives from Parameterized<its interface>).
template <class T, class = void> struct HasParameters : std::false_type
{
};
template <class T>
struct HasParameters<T,
                     std::void_t<decltype(std::declval<T&>().setParam(
                         std::declval<const std::string&>(), std::declval<const OptionValue&>()))>>
    : std::true_type
{
};
} // namespace detail

/// Sets every value of the config's [KIND.NAME] table (KIND = Interface::kPluginKind, NAME =
/// `name`) on `object` through its declared parameters. An unknown key or a value of the wrong
/// type throws simox::Exception `FILE:LINE: KIND 'NAME' has no parameter 'KEY'; it has: ...`
/// (or `... parameter 'KEY': expected X, got Y`). Values are set in key order; on an error the
/// earlier ones stay set, so callers discard the object.
template <class Interface>
void applyOptions(Interface& object, const Config& config, const std::string& name)
{
    for (const auto& [key, entry] : config.optionEntries(Interface::kPluginKind, name))
    {
        if constexpr (detail::HasParameters<Interface>::value)
        {
            try
            {
                object.setParam(key, entry.value);
            }
            catch (const simox::Exception& e)
            {
                if (entry.origin.builtInDefault())
                    throw;
                throw simox::Exception(entry.origin.file, entry.origin.line, e.message());
            }
        }
        else
        {
            const std::string message = std::string(Interface::kPluginKind) + " '" + name +
                                        "' has no parameter '" + key +
                                        "'; plugins of this kind take no parameters";
            if (entry.origin.builtInDefault())
                throw simox::Exception(message);
            throw simox::Exception(entry.origin.file, entry.origin.line, message);
        }
    }
}

/// applyOptions() under the object's own name().
template <class Interface> void applyOptions(Interface& object, const Config& config)
{
    applyOptions(object, config, object.name());
}

/// A new object of the plugin `name` of Interface's kind with the config's [KIND.NAME] options
/// applied: how every place that creates a configured plugin should create it.
template <class Interface>
std::shared_ptr<Interface> createConfigured(PluginRegistry& registry, const Config& config,
                                            const std::string& name)
{
    std::shared_ptr<Interface> object = registry.create<Interface>(name);
    applyOptions(*object, config, name);
    return object;
}

/// One parameter of one plugin as `simox config` lists it.
struct PluginParameter
{
    ParameterInfo info;
    /// Where the current value comes from: the config entry, or a built-in default.
    ConfigOrigin origin;
};

/// The declared parameters of one available plugin, with the config applied.
struct PluginParameters
{
    std::string kind;
    std::string name;
    /// Declared parameters; for an unavailable plugin, the unchecked values its table sets.
    std::vector<PluginParameter> parameters;
    /// False when no such plugin was found or its factory threw (`error` says which).
    bool available = true;
    std::string error;
};

/// For every loaded plugin of the standard kinds (Config::standardKinds), a fresh object with
/// the config's options applied and its parameters listed. Throws simox::Exception `FILE:LINE:`
/// for the first unknown or wrongly typed option. A [KIND.NAME] table of a standard kind for a
/// plugin that was not found is listed as unavailable (with the refusals that may explain it),
/// its values unchecked: a config may serve machines with other plugins. Tables of other
/// (third-party) kinds are not listed: the core cannot make objects of kinds it does not know.
SIMOX_CORE_EXPORT std::vector<PluginParameters> describePluginParameters(PluginRegistry& registry,
                                                                         const Config& config);

} // namespace simox::plugin
