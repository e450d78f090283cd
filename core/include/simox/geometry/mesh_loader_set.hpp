#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/mesh_loader.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::plugin
{
class PluginRegistry;
class Config;
} // namespace simox::plugin

namespace simox::geometry
{

/// An ordered list of mesh loaders; a file goes to the first one whose canRead() accepts it.
///
/// Constructed with the built-in STL and OBJ loaders, so robots get collision meshes with no
/// plugin at all. Plugins (coin, assimp) are added after them, or in front with prepend() when a
/// config prefers a plugin for a format the built-ins also read.
class SIMOX_CORE_EXPORT MeshLoaderSet
{
public:
    /// The built-in loaders: STL, then OBJ.
    MeshLoaderSet();
    /// Exactly the given loaders, in that order (no built-ins).
    explicit MeshLoaderSet(std::vector<std::shared_ptr<const MeshLoader>> loaders);

    /// The built-ins followed by one instance of every mesh-loader plugin the registry has
    /// loaded, in discovery order (a plugin named like a loader already present is skipped).
    /// A plugin whose factory fails is left out; the registry records why.
    static MeshLoaderSet withPlugins(plugin::PluginRegistry& registry);

    /// withPlugins(registry) with each loader's [mesh-loader.NAME] options from `config` applied
    /// (built-ins included). An unknown or wrongly typed option throws simox::Exception
    /// `FILE:LINE: mesh-loader 'NAME' ...`; a plugin whose factory fails is still left out.
    static MeshLoaderSet withPlugins(plugin::PluginRegistry& registry, const plugin::Config& config);

    void add(std::shared_ptr<const MeshLoader> loader);
    void prepend(std::shared_ptr<const MeshLoader> loader);

    const std::vector<std::shared_ptr<const MeshLoader>>& loaders() const { return loaders_; }
    /// The loader named `name`, or nullptr.
    const MeshLoader* find(const std::string& name) const;
    /// The first loader that accepts the file, or nullptr.
    const MeshLoader* loaderFor(const MeshFileHeader& header) const;

    /// Reads the file with the first loader that accepts it. Throws simox::Exception naming
    /// the file when it is missing, empty or of a format no loader reads (listing the loaders).
    MeshLoadResult load(const std::filesystem::path& path, const MeshLoadOptions& options = {}) const;

private:
    std::vector<std::shared_ptr<const MeshLoader>> loaders_;
};

} // namespace simox::geometry
