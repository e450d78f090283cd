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

namespace
{
/// The file's mesh scaled along its axes, then placed (MeshFileRef::pose/scale). A mirroring
/// scale (an odd number of negative factors) reverses the triangles so they face out again.
std::shared_ptr<const simox::geometry::TriMesh> placed(const simox::geometry::TriMesh& mesh,
                                                       const simox::model::MeshFileRef& f)
{
    simox::geometry::TriMesh m = mesh;
    const Eigen::Vector3f s = f.scale.cast<float>();
    for (Eigen::Vector3f& v : m.vertices)
        v = f.pose.cast<float>() * Eigen::Vector3f(v.cwiseProduct(s));
    if (s.x() * s.y() * s.z() < 0.0f)
        for (auto& t : m.triangles)
            std::swap(t[1], t[2]);
    if (!m.normals.empty())
        simox::geometry::computeFaceNormals(m);
    return std::make_shared<const simox::geometry::TriMesh>(std::move(m));
}

void applyColor(simox::geometry::TriMesh& mesh, const simox::model::GeometrySpec& spec)
{
    if (!spec.color || !mesh.materials.empty())
        return;
    simox::geometry::Material material;
    material.diffuse = *spec.color;
    material.transparency = 1.0f - spec.color->a;
    mesh.materials.push_back(material);
    mesh.triangleMaterial.clear();
}
} // namespace

void loadGeometrySpec(simox::model::GeometrySpec& spec, const simox::geometry::MeshLoaderSet& loaders,
                      MeshCache* cache, const std::function<void(const std::string&)>& onError,
                      const simox::WarningSink& warnings)
{
    if (!spec.present)
        return;
    // Simox XML never has both (its reader refuses that); URDF and MJCF links mix shapes and meshes.
    auto merged = std::make_shared<simox::geometry::TriMesh>();
    if (!spec.primitives.empty())
    {
        *merged = simox::geometry::tessellate(spec.primitives);
        applyColor(*merged, spec);
        if (spec.files.empty())
        {
            spec.mesh = std::move(merged);
            return;
        }
    }
    if (spec.files.empty())
        return;
    const bool single = spec.files.size() == 1 && spec.primitives.empty();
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
        if (f.isPlaced())
            mesh = placed(*mesh, f);
        if (spec.color && mesh->materials.empty())
        {
            auto colored = std::make_shared<simox::geometry::TriMesh>(*mesh);
            applyColor(*colored, spec);
            mesh = std::move(colored);
        }
        if (single)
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

#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mass_properties.hpp>
#include <simox/io/load_options.hpp>
#include <simox/model/robot_model.hpp>

namespace simox::io::detail
{

void loadNodeGeometry(simox::model::RobotModelBuilder& builder, const LoadOptions& options, MeshCache& cache,
                      std::string_view nodeLabel)
{
    using simox::model::Node;
    const simox::geometry::MeshLoaderSet& loaders = meshLoadersOr(options.meshLoaders);
    const simox::WarningSink& warnings = options.warnings;
    for (simox::model::RobotModelBuilder::NodeEntry& entry : builder.nodes())
    {
        Node& node = entry.node;
        auto onError = [&](const std::string& message) {
            const std::string text = std::string(nodeLabel) + " <" + node.name + ">: " + message;
            if (options.strict)
                throw simox::Exception(node.sourceFile, node.sourceLine, text);
            if (warnings)
                warnings(simox::Warning{node.sourceFile, node.sourceLine, text});
        };
        // A visual that is also the collision model is needed in CollisionModel mode too.
        if (options.robotDescription == RobotDescription::Full || node.visualization.useAsCollisionModel)
            loadGeometrySpec(node.visualization, loaders, &cache, onError, warnings);
        if (node.visualization.useAsCollisionModel)
            node.collision = node.visualization;
        else
            loadGeometrySpec(node.collision, loaders, &cache, onError, warnings);
        if (options.robotDescription == RobotDescription::CollisionModel)
            node.visualization = node.collision;

        const simox::geometry::TriMesh* mesh = node.collision.hasMesh()       ? node.collision.mesh.get()
                                               : node.visualization.hasMesh() ? node.visualization.mesh.get()
                                                                              : nullptr;
        simox::model::Physics& p = node.physics;
        if (p.comLocation == simox::model::Physics::CoMLocation::VisualizationBBoxCenter)
            p.localCoM = mesh ? Eigen::Vector3d(simox::geometry::boundingBoxCenter(*mesh).cast<double>())
                             : Eigen::Vector3d::Zero();
        if (!p.inertiaGiven)
            p.inertia = simox::geometry::defaultInertia(static_cast<float>(p.massKg), mesh).cast<double>();
    }
    for (simox::model::RobotModelBuilder::SensorEntry& s : builder.sensors())
        loadGeometrySpec(s.sensor.visualization, loaders, &cache, [](const std::string&) {}, warnings);
}

} // namespace simox::io::detail
