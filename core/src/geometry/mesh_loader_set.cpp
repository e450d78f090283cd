#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/geometry/obj_loader.hpp>
#include <simox/geometry/stl_loader.hpp>

#include <simox/plugin/plugin_options.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <simox/core/exception.hpp>

#include <cctype>

namespace simox::geometry
{
namespace
{

/// The first bytes of a file, printable, for "unknown format" messages.
std::string describeHead(const std::string& head)
{
    std::string out;
    for (std::size_t i = 0; i < head.size() && out.size() < 24; ++i)
    {
        const auto c = static_cast<unsigned char>(head[i]);
        if (c == '\n' || c == '\r')
            break;
        out += std::isprint(c) ? static_cast<char>(c) : '?';
    }
    return out;
}

} // namespace

MeshLoaderSet::MeshLoaderSet()
    : loaders_{std::make_shared<StlLoader>(), std::make_shared<ObjLoader>()}
{
}

MeshLoaderSet::MeshLoaderSet(std::vector<std::shared_ptr<const MeshLoader>> loaders)
    : loaders_(std::move(loaders))
{
}

MeshLoaderSet MeshLoaderSet::withPlugins(plugin::PluginRegistry& registry)
{
    return withPlugins(registry, plugin::Config());
}

MeshLoaderSet MeshLoaderSet::withPlugins(plugin::PluginRegistry& registry,
                                         const plugin::Config& config)
{
    auto stl = std::make_shared<StlLoader>();
    auto obj = std::make_shared<ObjLoader>();
    plugin::applyOptions(*stl, config);
    plugin::applyOptions(*obj, config);
    MeshLoaderSet set(std::vector<std::shared_ptr<const MeshLoader>>{stl, obj});
    for (const std::string& name : registry.names(MeshLoader::kPluginKind))
    {
        if (set.find(name) != nullptr)
            continue;
        std::shared_ptr<MeshLoader> loader;
        try
        {
            loader = registry.create<MeshLoader>(name);
        }
        catch (const simox::Exception&)
        {
            // Recorded as refused by the registry; the other loaders still work.
            continue;
        }
        plugin::applyOptions(*loader, config, name);
        set.add(std::move(loader));
    }
    return set;
}

void MeshLoaderSet::add(std::shared_ptr<const MeshLoader> loader)
{
    if (loader)
        loaders_.push_back(std::move(loader));
}

void MeshLoaderSet::prepend(std::shared_ptr<const MeshLoader> loader)
{
    if (loader)
        loaders_.insert(loaders_.begin(), std::move(loader));
}

const MeshLoader* MeshLoaderSet::find(const std::string& name) const
{
    for (const auto& loader : loaders_)
        if (loader->name() == name)
            return loader.get();
    return nullptr;
}

const MeshLoader* MeshLoaderSet::loaderFor(const MeshFileHeader& header) const
{
    for (const auto& loader : loaders_)
        if (loader->canRead(header))
            return loader.get();
    return nullptr;
}

MeshLoadResult MeshLoaderSet::load(const std::filesystem::path& path,
                                   const MeshLoadOptions& options) const
{
    const MeshFileHeader header = MeshFileHeader::read(path);
    if (header.fileSize == 0)
        throw simox::Exception(path.string() + ": mesh file is empty");
    const MeshLoader* loader = loaderFor(header);
    if (loader == nullptr)
    {
        std::string names;
        for (const auto& l : loaders_)
            names += (names.empty() ? "" : ", ") + l->name();
        throw simox::Exception(
            path.string() + ": unknown mesh format (file begins with \"" +
            describeHead(header.head) + "\"); loaders tried: " + (names.empty() ? "none" : names));
    }
    MeshLoadResult result = loader->load(path, options);
    result.loader = loader->name();
    return result;
}

} // namespace simox::geometry
