#pragma once
// Loading the meshes a GeometrySpec declares, with a per-load cache. Internal to simox::io.

#include <simox/core/diagnostics.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/model/geometry_spec.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace simox::io::detail
{

/// A cache of loaded mesh files for one load (ArmarIII references some files several times).
class MeshCache
{
public:
    std::shared_ptr<const simox::geometry::TriMesh> find(const std::string& key) const;
    void put(const std::string& key, std::shared_ptr<const simox::geometry::TriMesh> mesh);

private:
    std::vector<std::pair<std::string, std::shared_ptr<const simox::geometry::TriMesh>>> entries_;
};

/// The loaders of a load: the given set, or the built-in STL/OBJ loaders when null.
const simox::geometry::MeshLoaderSet& meshLoadersOr(const simox::geometry::MeshLoaderSet* loaders);

/// Loads the mesh of a GeometrySpec (files or primitives); errors go to `onError`.
void loadGeometrySpec(simox::model::GeometrySpec& spec, const simox::geometry::MeshLoaderSet& loaders,
                      MeshCache* cache, const std::function<void(const std::string&)>& onError,
                      const simox::WarningSink& warnings);

} // namespace simox::io::detail

namespace simox::model
{
class RobotModelBuilder;
}
namespace simox::io
{
struct LoadOptions;
}

namespace simox::io::detail
{
/// Loads the meshes of every node and sensor of `builder` as options.robotDescription says
/// (collision models become the visuals in CollisionModel mode), and fills in the physics
/// defaults that need a mesh (spec 3.10). A mesh that cannot be loaded is a warning at the
/// node's FILE:LINE ("<nodeLabel> <name>: ..."), an error when options.strict.
void loadNodeGeometry(simox::model::RobotModelBuilder& builder, const LoadOptions& options, MeshCache& cache,
                      std::string_view nodeLabel = "node");
} // namespace simox::io::detail
