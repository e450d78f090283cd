#include "object_geometry_sources.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

namespace VirtualRobot::xmlio
{

namespace
{
struct Entry
{
    const simox::geometry::TriMesh* key = nullptr;
    std::weak_ptr<const simox::geometry::TriMesh> mesh;
    simox::model::GeometrySpec spec; ///< without the mesh, so the entry does not keep it alive
};

struct Registry
{
    std::mutex mutex;
    std::vector<Entry> entries;

    void dropExpired()
    {
        entries.erase(std::remove_if(entries.begin(), entries.end(),
                                     [](const Entry& e) { return e.mesh.expired(); }),
                      entries.end());
    }
};

Registry& registry()
{
    static Registry instance;
    return instance;
}
} // namespace

void rememberGeometrySource(const simox::model::GeometrySpec& spec)
{
    if (!spec.mesh)
        return;
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    r.dropExpired();
    Entry entry{spec.mesh.get(), spec.mesh, spec};
    entry.spec.mesh.reset();
    const auto same = std::find_if(r.entries.begin(), r.entries.end(),
                                   [&](const Entry& e) { return e.key == entry.key; });
    if (same != r.entries.end())
        *same = std::move(entry);
    else
        r.entries.push_back(std::move(entry));
}

std::optional<simox::model::GeometrySpec>
geometrySourceOf(const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
{
    if (!mesh)
        return std::nullopt;
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    for (const Entry& e : r.entries)
        if (e.key == mesh.get() && !e.mesh.expired())
        {
            simox::model::GeometrySpec spec = e.spec;
            spec.mesh = mesh;
            return spec;
        }
    return std::nullopt;
}

} // namespace VirtualRobot::xmlio
