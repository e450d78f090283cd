#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <simox/core/export.hpp>
#include <simox/plugin/plugin_descriptor.hpp>
#include <simox/plugin/plugin_info.hpp>
#include <string>
#include <vector>

namespace simox::plugin
{

/// The plugins a program can use: built-in implementations and shared libraries found on disk.
///
/// The registry is an object its caller owns; there is no global instance (see docs/plugins.md).
/// Loading never throws for a bad plugin: the file is recorded as refused, with the reason, and
/// every other plugin stays usable. Objects made by create() keep their library loaded, so they
/// may outlive the registry. Member functions may be called from several threads.
class SIMOX_CORE_EXPORT PluginRegistry
{
  public:
    PluginRegistry();
    ~PluginRegistry();
    PluginRegistry(PluginRegistry&&) noexcept;
    PluginRegistry& operator=(PluginRegistry&&) noexcept;
    PluginRegistry(const PluginRegistry&) = delete;
    PluginRegistry& operator=(const PluginRegistry&) = delete;

    /// Registers an implementation linked into the program (see makeDescriptor). The descriptor
    /// and its strings must outlive the registry and its objects (a static is the usual choice).
    void addBuiltin(const PluginDescriptor& descriptor);

    /// Loads one library and records it as loaded or refused. A file already seen (same
    /// canonical path) is skipped. Returns the record.
    PluginInfo loadLibrary(const std::filesystem::path& file);

    /// Loads every shared library (by the platform suffix, ".so") directly in `directory`, in
    /// name order. A missing directory is not an error: nothing is loaded.
    void loadDirectory(const std::filesystem::path& directory);

    /// Everything found, in the order found; refused files included.
    std::vector<PluginInfo> plugins() const;

    /// Names of the loaded plugins of `kind`, in the order found.
    std::vector<std::string> names(const std::string& kind) const;

    bool contains(const std::string& kind, const std::string& name) const;

    /// The refusals that may explain why `kind`/`name` is missing, for error messages: each
    /// refused file that declared that kind and name, and each refused before its descriptor
    /// could be read whose file name contains `name`, as "; FILE was refused: REASON" (or "").
    std::string refusalsFor(const std::string& kind, const std::string& name) const;

    /// A new object from the loaded plugin `name` of Interface's kind. Throws a
    /// simox::Exception naming the plugin, its file and the reason when there is no such
    /// plugin or its factory fails (the plugin is then recorded as refused).
    template <class Interface> std::shared_ptr<Interface> create(const std::string& name)
    {
        Instance instance = createInstance(Interface::kPluginKind, name);
        // Built here, from the typed pointer, so std::enable_shared_from_this works.
        return std::shared_ptr<Interface>(static_cast<Interface*>(instance.object),
                                          [destroy = std::move(instance.destroy)](Interface* object)
                                          { destroy(object); });
    }

    /// A type-erased object and the function that destroys it (which holds the library).
    struct Instance
    {
        void* object = nullptr;
        std::function<void(void*)> destroy;
    };

    /// create() without the type: `object` is the plugin's `Interface*` as void*.
    Instance createInstance(const std::string& kind, const std::string& name);

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace simox::plugin
