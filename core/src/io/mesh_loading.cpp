#include "mesh_loading.hpp"

#include <simox/core/exception.hpp>
#include <simox/geometry/load_geometry.hpp>
#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/primitives.hpp>

namespace simox::io::detail
{

std::shared_ptr<const simox::geometry::TriMesh> MeshCache::find(const std::string& key) const
{
    for (const auto& [k, mesh] : entries_)
        if (k == key)
            return mesh;
    return nullptr;
}

void MeshCache::put(const std::string& key, std::shared_ptr<const simox::geometry::TriMesh> mesh)
{
    entries_.emplace_back(key, std::move(mesh));
}

const simox::geometry::MeshLoaderSet& meshLoadersOr(const simox::geometry::MeshLoaderSet* loaders)
{
    // Stateless once built, so one instance serves every thread.
    static const simox::geometry::MeshLoaderSet builtIn;
    return loaders ? *loaders : builtIn;
}

void loadGeometrySpec(simox::model::GeometrySpec& spec, const simox::geometry::MeshLoaderSet& loaders,
                      MeshCache* cache, const std::function<void(const std::string&)>& onError,
                      const simox::WarningSink& warnings)
{
    if (!spec.present)
        return;
    if (!spec.primitives.empty())
    {
        spec.mesh = std::make_shared<const simox::geometry::TriMesh>(simox::geometry::tessellate(spec.primitives));
        return;
    }
    if (spec.files.empty())
        return;
    auto merged = std::make_shared<simox::geometry::TriMesh>();
    for (const simox::model::MeshFileRef& f : spec.files)
    {
        const std::string key = f.path + (f.boundingBox ? "#bbox" : "");
        std::shared_ptr<const simox::geometry::TriMesh> mesh = cache ? cache->find(key) : nullptr;
        if (!mesh)
        {
            try
            {
                simox::geometry::Geometry g = simox::geometry::loadGeometry(
                    {simox::geometry::GeometryFile{f.path, f.boundingBox}}, loaders, 1.0f, warnings);
                mesh = std::make_shared<const simox::geometry::TriMesh>(std::move(g.mesh));
            }
            catch (const simox::Exception& ex)
            {
                onError("cannot load mesh '" + f.path + "': " + ex.what());
                continue;
            }
            if (cache)
                cache->put(key, mesh);
        }
        if (spec.files.size() == 1)
        {
            spec.mesh = mesh;
            return;
        }
        simox::geometry::append(*merged, *mesh);
    }
    if (!merged->empty())
        spec.mesh = std::move(merged);
}

} // namespace simox::io::detail
