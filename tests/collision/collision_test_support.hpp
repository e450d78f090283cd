#pragma once
// Shared by the collision tests: the bench problem's mesh and poses, and the backends found.

#include "shared_data.hpp"

#include <Eigen/Geometry>
#include <fstream>
#include <simox/collision/collision_backend.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/geometry/stl_loader.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace simox::test
{

/// Piggy6.stl in mm (the STL loader reads metres; this mesh is in mm, see problem.json).
inline geometry::TriMesh loadBenchMesh()
{
    geometry::TriMesh mesh =
        geometry::StlLoader().load(sharedPath("bench/meshes/Piggy6.stl"), {}).mesh;
    for (Eigen::Vector3f& v : mesh.vertices)
        v /= static_cast<float>(geometry::StlLoader::kUnitScale);
    return mesh;
}

/// Rows x,y,z,qw,qx,qy,qz as poses of B in A's frame.
inline std::vector<Eigen::Isometry3d> readPoses(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::string line;
    std::getline(in, line); // header
    std::vector<Eigen::Isometry3d> poses;
    while (std::getline(in, line))
    {
        std::stringstream cells(line);
        double v[7];
        char comma;
        cells >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >> v[4] >>
            comma >> v[5] >> comma >> v[6];
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
        poses.push_back(pose);
    }
    return poses;
}

struct ExpectedAnswer
{
    bool collide = false;
    double distance = 0.0;
};

inline std::vector<ExpectedAnswer> readExpected(const std::filesystem::path& file)
{
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    std::vector<ExpectedAnswer> rows;
    while (std::getline(in, line))
    {
        std::stringstream cells(line);
        int collide = 0;
        char comma;
        ExpectedAnswer row;
        cells >> collide >> comma >> row.distance;
        row.collide = collide != 0;
        rows.push_back(row);
    }
    return rows;
}

/// Every collision backend found: the built-in `pqp` and the plugins of the build tree.
struct Backends
{
    plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    /// Every collision backend found. A collision plugin that the build includes and that does not
    /// load fails the calling test (tests/support/skip_policy.hpp): the backend-agreement tests
    /// compare every backend the build has, not the ones that happen to load.
    std::vector<std::shared_ptr<collision::CollisionBackend>> all()
    {
        const std::string missing = builtPluginsMissing(registry, collision::CollisionBackend::kPluginKind);
        if (!missing.empty())
            ADD_FAILURE() << "collision plugins built but not loaded: " << missing;
        std::vector<std::shared_ptr<collision::CollisionBackend>> result;
        for (const std::string& name : registry.names(collision::CollisionBackend::kPluginKind))
            result.push_back(registry.create<collision::CollisionBackend>(name));
        return result;
    }
};

} // namespace simox::test
