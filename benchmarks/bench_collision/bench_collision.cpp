// bench_collision [--problem DIR] [--backend NAME] [--json] [--distance-stride N]
//
// The shared collision problem (../shared/bench/collision): mesh A at identity, mesh B at each
// of 10,000 poses. Per backend: median ns per collision query (all poses) and per distance
// query (every N-th pose), BVH build time, colliding poses. Besides the backends found
// (pqp, fcl, bullet) it measures FCL called directly (`fcl-raw`, no Simox layer) and the
// manual's facade over the fcl backend (`fcl-facade`: VirtualRobot::CollisionChecker), so that
// the cost of each layer is a measured ratio. Time per query includes the pose update.

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include "bench_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <simox/collision/collision_backend.hpp>
#include <simox/geometry/stl_loader.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>
#include <sstream>
#include <string>
#include <vector>

#ifdef SIMOX_BENCH_RAW_FCL
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#endif

namespace
{

using simox::bench::Clock;
using simox::bench::median;
using simox::bench::nsSince;

struct Row
{
    std::string backend;
    double collisionNsMedian = 0.0;
    double distanceNsMedian = 0.0;
    // The same split by answer: overlapping poses (distance 0) and separated ones, whose
    // searches differ in kind, so that a change to one is not hidden in the overall median.
    double distanceNsMedianOverlapping = 0.0;
    double distanceNsMedianSeparated = 0.0;
    int collisions = 0;
    double buildMs = 0.0;
};

std::vector<Eigen::Isometry3d> readPoses(const std::string& file)
{
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error("cannot read " + file);
    std::string line;
    std::getline(in, line);
    std::vector<Eigen::Isometry3d> poses;
    while (std::getline(in, line))
    {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::stringstream cells(line);
        double x, y, z, qw, qx, qy, qz;
        cells >> x >> y >> z >> qw >> qx >> qy >> qz;
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
        pose.translation() = Eigen::Vector3d(x, y, z);
        poses.push_back(pose);
    }
    return poses;
}

/// Runs `collide(i)` on every pose and `distance(i)` on every stride-th; fills the row.
template <class Collide, class Distance>
void measure(Row& row, std::size_t poses, std::size_t stride, Collide&& collide,
             Distance&& distance)
{
    std::vector<double> times;
    times.reserve(poses);
    for (std::size_t i = 0; i < poses; ++i)
    {
        const Clock::time_point start = Clock::now();
        const bool hit = collide(i);
        times.push_back(nsSince(start));
        row.collisions += hit ? 1 : 0;
    }
    row.collisionNsMedian = median(times);
    times.clear();
    std::vector<double> overlapping, separated;
    for (std::size_t i = 0; i < poses; i += stride)
    {
        const Clock::time_point start = Clock::now();
        const double d = distance(i);
        times.push_back(nsSince(start));
        (d > 0.0 ? separated : overlapping).push_back(times.back());
    }
    row.distanceNsMedian = median(times);
    row.distanceNsMedianOverlapping = median(overlapping);
    row.distanceNsMedianSeparated = median(separated);
}

} // namespace

int main(int argc, char** argv)
{
    std::string problem = std::string(SIMOX_SHARED_DIR) + "/bench/collision";
    std::string only;
    bool json = false;
    std::size_t stride = 5;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "--problem" && i + 1 < argc)
            problem = argv[++i];
        else if (arg == "--backend" && i + 1 < argc)
            only = argv[++i];
        else if (arg == "--json")
            json = true;
        else if (arg == "--distance-stride" && i + 1 < argc)
            stride = std::max(1, std::stoi(argv[++i]));
        else
        {
            std::cerr << "usage: bench_collision [--problem DIR] [--backend NAME] [--json] "
                         "[--distance-stride N]\n";
            return 2;
        }
    }
    try
    {
        // problem.json names ../meshes/Piggy6.stl for both meshes; it is in mm.
        simox::geometry::TriMesh mesh =
            simox::geometry::StlLoader().load(problem + "/../meshes/Piggy6.stl", {}).mesh;
        for (Eigen::Vector3f& v : mesh.vertices)
            v /= static_cast<float>(simox::geometry::StlLoader::kUnitScale);
        const std::vector<Eigen::Isometry3d> poses = readPoses(problem + "/poses.csv");
        const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
        std::vector<Row> rows;
        auto wanted = [&](const std::string& name) { return only.empty() || only == name; };

        simox::plugin::PluginRegistry registry =
            simox::plugin::discoverPlugins(simox::plugin::Config());
        std::shared_ptr<simox::collision::CollisionBackend> fclBackend;
        for (const std::string& name : registry.names("collision"))
        {
            auto backend = registry.create<simox::collision::CollisionBackend>(name);
            if (name == "fcl")
                fclBackend = backend;
            if (!wanted(name))
                continue;
            Row row;
            row.backend = name;
            const Clock::time_point start = Clock::now();
            const auto model = backend->createModel(mesh);
            row.buildMs = nsSince(start) / 1e6;
            const simox::collision::CollisionRequest collisionRequest;
            const simox::collision::DistanceRequest distanceRequest;
            measure(
                row, poses.size(), stride,
                [&](std::size_t i) {
                    return backend->collide(*model, identity, *model, poses[i], collisionRequest)
                        .collision;
                },
                [&](std::size_t i) {
                    return backend->distance(*model, identity, *model, poses[i], distanceRequest)
                        .distance;
                });
            rows.push_back(row);
        }

        if (fclBackend && wanted("fcl-facade"))
        {
            // The manual's calls: models follow a pose, the checker caches the backend model.
            Row row;
            row.backend = "fcl-facade";
            VirtualRobot::CollisionChecker checker(fclBackend);
            const auto shared = std::make_shared<const simox::geometry::TriMesh>(mesh);
            auto a = std::make_shared<VirtualRobot::CollisionModel>(shared, "a");
            auto b = std::make_shared<VirtualRobot::CollisionModel>(shared, "b");
            const Clock::time_point start = Clock::now();
            checker.getBackendModel(a);
            row.buildMs = nsSince(start) / 1e6;
            std::vector<Eigen::Matrix4f> posesF;
            for (const Eigen::Isometry3d& pose : poses)
                posesF.push_back(pose.matrix().cast<float>());
            measure(
                row, poses.size(), stride,
                [&](std::size_t i)
                {
                    b->setGlobalPose(posesF[i]);
                    return checker.checkCollision(a, b);
                },
                [&](std::size_t i)
                {
                    b->setGlobalPose(posesF[i]);
                    return static_cast<double>(checker.calculateDistance(a, b));
                });
            rows.push_back(row);
        }

#ifdef SIMOX_BENCH_RAW_FCL
        if (wanted("fcl-raw"))
        {
            Row row;
            row.backend = "fcl-raw";
            const Clock::time_point start = Clock::now();
            auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<Eigen::Vector3d> vertices;
            for (const Eigen::Vector3f& v : mesh.vertices)
                vertices.push_back(v.cast<double>());
            std::vector<fcl::Triangle> triangles;
            for (const auto& t : mesh.triangles)
                triangles.emplace_back(t[0], t[1], t[2]);
            bvh->beginModel();
            bvh->addSubModel(vertices, triangles);
            bvh->endModel();
            row.buildMs = nsSince(start) / 1e6;
            const fcl::CollisionRequestd collisionRequest;
            const fcl::DistanceRequestd distanceRequest(true);
            measure(
                row, poses.size(), stride,
                [&](std::size_t i)
                {
                    fcl::CollisionResultd result;
                    fcl::collide(bvh.get(), identity, bvh.get(), poses[i], collisionRequest,
                                 result);
                    return result.isCollision();
                },
                [&](std::size_t i)
                {
                    fcl::DistanceResultd result;
                    fcl::distance(bvh.get(), identity, bvh.get(), poses[i], distanceRequest,
                                  result);
                    return result.min_distance;
                });
            rows.push_back(row);
        }
#endif
        if (rows.empty())
        {
            std::cerr << "bench_collision: no backend named '" << only << "'\n";
            return 1;
        }

        const Row* raw = nullptr;
        for (const Row& row : rows)
            if (row.backend == "fcl-raw")
                raw = &row;
        std::ostream& table = json ? std::cerr : std::cout;
        table << "poses " << poses.size() << ", distance on every " << stride << "th pose ("
              << (poses.size() + stride - 1) / stride << " queries)\n";
        table << "backend       collision ns   distance ns   collisions   build ms"
              << (raw ? "   coll/raw   dist/raw   (overlapping   separated)" : "") << "\n";
        for (const Row& row : rows)
        {
            char line[200];
            std::snprintf(line, sizeof line, "%-12s %13.0f %13.0f %12d %10.2f", row.backend.c_str(),
                          row.collisionNsMedian, row.distanceNsMedian, row.collisions, row.buildMs);
            table << line;
            if (raw)
            {
                std::snprintf(line, sizeof line, "   %8.3f   %8.3f   (%11.3f %11.3f)",
                              row.collisionNsMedian / raw->collisionNsMedian,
                              row.distanceNsMedian / raw->distanceNsMedian,
                              row.distanceNsMedianOverlapping / raw->distanceNsMedianOverlapping,
                              row.distanceNsMedianSeparated / raw->distanceNsMedianSeparated);
                table << line;
            }
            table << "\n";
        }
        if (json)
        {
            std::cout << "[\n";
            for (std::size_t i = 0; i < rows.size(); ++i)
            {
                const Row& row = rows[i];
                std::cout << "  {\"backend\": \"" << row.backend
                          << "\", \"collision_ns_median\": " << row.collisionNsMedian
                          << ", \"distance_ns_median\": " << row.distanceNsMedian
                          << ", \"distance_ns_median_overlapping\": "
                          << row.distanceNsMedianOverlapping
                          << ", \"distance_ns_median_separated\": " << row.distanceNsMedianSeparated
                          << ", \"collisions\": " << row.collisions
                          << ", \"build_ms\": " << row.buildMs << ", \"poses\": " << poses.size()
                          << ", \"distance_queries\": " << (poses.size() + stride - 1) / stride
                          << "}" << (i + 1 < rows.size() ? "," : "") << "\n";
            }
            std::cout << "]\n";
        }
    }
    catch (const std::exception& e)
    {
        std::cerr << "bench_collision: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
