// bench_collision_world [--json] [--queries N] [--backend NAME] [--case NAME]
//
// The collision world on three problems, each at 1 and 2 threads:
//   armar_self          ArmarIII, every checked self pair (the matrix from the model applied)
//   armar_self_sampled  the same, less the pairs that never or always collided in 2,000 samples
//   armar_arm_vs_torso  ArmarIII's right arm + hand against its torso + head
//   panda_shelf         the Panda's 9 boxes against the 5 shelf boards (../shared/bench/planning)
// Per query: first-hit collision and minimum distance, pose update (forward kinematics not
// included: both sides get the same poses). Beside it, in the same run, FCL's
// DynamicAABBTreeCollisionManager fed the same meshes, poses and pair filter. Prints a table,
// or with --json a list of rows (case, threads, collision_ns_median, distance_ns_median,
// fcl_manager_collision_ns_median, fcl_manager_distance_ns_median, ...).

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>
#include <simox/collision/collision_world.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/collision/sample_allowed_pairs.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/random_configuration.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include "bench_timing.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifdef SIMOX_BENCH_RAW_FCL
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#endif

namespace
{

using namespace simox;
using simox::bench::Clock;
using simox::bench::median;
using simox::bench::nsSince;

/// One problem: a world, the pairs to check, and the configurations to check them at.
struct Problem
{
    std::string name;
    collision::CollisionWorldPtr world;
    collision::PairSet pairs;
    std::vector<model::RobotData> configurations;
};

struct Row
{
    std::string name;
    int threads = 1;
    double collisionNs = 0, distanceNs = 0;
    double collisionPerSecond = 0, distancePerSecond = 0;
    double fclCollisionNs = 0, fclDistanceNs = 0;
    std::size_t colliding = 0, fclColliding = 0;
    std::size_t pairs = 0, bodies = 0;
    double collisionTests = 0, distanceTests = 0; ///< narrowphase calls per query (1 thread)
};

#ifdef SIMOX_BENCH_RAW_FCL
/// FCL's dynamic AABB tree over the same bodies: one manager per group (one in all for a
/// self-collision problem), the pair filter in the callbacks.
class FclManagers
{
  public:
    FclManagers(const Problem& problem,
                const std::vector<std::shared_ptr<fcl::CollisionGeometryd>>& geometry)
        : problem_(problem)
    {
        const collision::CollisionWorld& world = *problem.world;
        // Two groups when every pair joins a body of one side to one of the other.
        std::vector<int> side(world.numberOfBodies(), -1);
        bisected_ = true;
        for (const collision::BodyPair& pair : problem.pairs.pairs())
        {
            if (side[pair.first] == -1 && side[pair.second] == -1)
            {
                side[pair.first] = 0;
                side[pair.second] = 1;
            }
            else if (side[pair.first] == -1)
                side[pair.first] = 1 - side[pair.second];
            else if (side[pair.second] == -1)
                side[pair.second] = 1 - side[pair.first];
            if (side[pair.first] == side[pair.second])
                bisected_ = false;
        }
        for (collision::BodyIndex body : problem.pairs.bodies())
        {
            auto* object = new fcl::CollisionObjectd(geometry[body]);
            object->setUserData(reinterpret_cast<void*>(static_cast<std::uintptr_t>(body)));
            objects_.push_back({body, object});
            (bisected_ && side[body] == 1 ? b_ : a_).registerObject(object);
        }
        a_.setup();
        b_.setup();
    }
    ~FclManagers()
    {
        for (auto& entry : objects_)
            delete entry.second;
    }
    FclManagers(const FclManagers&) = delete;
    FclManagers& operator=(const FclManagers&) = delete;

    void place(const model::RobotData& data)
    {
        for (auto& [body, object] : objects_)
        {
            object->setTransform(problem_.world->bodyPose(body, data));
            object->computeAABB();
        }
        a_.update();
        if (bisected_)
            b_.update();
    }

    bool collide()
    {
        Search search{this, false, std::numeric_limits<double>::infinity()};
        if (bisected_)
            a_.collide(&b_, &search, collideCallback);
        else
            a_.collide(&search, collideCallback);
        return search.hit;
    }

    double distance()
    {
        Search search{this, false, std::numeric_limits<double>::infinity()};
        if (bisected_)
            a_.distance(&b_, &search, distanceCallback);
        else
            a_.distance(&search, distanceCallback);
        return search.best;
    }

  private:
    struct Search
    {
        FclManagers* self;
        bool hit;
        double best;
    };
    static collision::BodyIndex bodyOf(fcl::CollisionObjectd* o)
    {
        return static_cast<collision::BodyIndex>(
            reinterpret_cast<std::uintptr_t>(o->getUserData()));
    }
    static bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data)
    {
        auto* search = static_cast<Search*>(data);
        if (!search->self->problem_.pairs.contains(bodyOf(o1), bodyOf(o2)))
            return false;
        fcl::CollisionRequestd request;
        fcl::CollisionResultd result;
        fcl::collide(o1, o2, request, result);
        search->hit = result.isCollision();
        return search->hit; // true stops the traversal
    }
    static bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                                 double& dist)
    {
        auto* search = static_cast<Search*>(data);
        if (!search->self->problem_.pairs.contains(bodyOf(o1), bodyOf(o2)))
            return false;
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        fcl::distance(o1, o2, request, result);
        search->best = std::min(search->best, std::max(0.0, result.min_distance));
        dist = search->best;
        return dist <= 0.0;
    }

    const Problem& problem_;
    bool bisected_ = false;
    fcl::DynamicAABBTreeCollisionManagerd a_, b_;
    std::vector<std::pair<collision::BodyIndex, fcl::CollisionObjectd*>> objects_;
};

std::vector<std::shared_ptr<fcl::CollisionGeometryd>>
fclGeometry(const collision::CollisionWorld& world)
{
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> result;
    for (const collision::Body& body : world.bodies())
    {
        auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
        std::vector<Eigen::Vector3d> vertices;
        for (const Eigen::Vector3f& v : body.mesh->vertices)
            vertices.push_back(v.cast<double>());
        std::vector<fcl::Triangle> triangles;
        for (const auto& t : body.mesh->triangles)
            triangles.emplace_back(t[0], t[1], t[2]);
        bvh->beginModel();
        bvh->addSubModel(vertices, triangles);
        bvh->endModel();
        result.push_back(bvh);
    }
    return result;
}
#endif

/// Runs `query(i, thread)` for every configuration, each thread on its own contiguous block
/// (no shared counter, no shared cache lines between threads), `rounds` times over, so that a
/// run of short queries outlasts starting the threads; returns the per-query times and the
/// wall-clock time.
template <class Query>
std::pair<std::vector<double>, double> timeQueries(std::size_t count, int threads, Query&& query,
                                                   std::size_t rounds = 1)
{
    std::vector<std::vector<double>> times(static_cast<std::size_t>(threads));
    const Clock::time_point wall = Clock::now();
    auto work = [&](int thread)
    {
        const std::size_t begin =
            count * static_cast<std::size_t>(thread) / static_cast<std::size_t>(threads);
        const std::size_t end =
            count * static_cast<std::size_t>(thread + 1) / static_cast<std::size_t>(threads);
        std::vector<double>& mine = times[static_cast<std::size_t>(thread)];
        mine.reserve((end - begin) * rounds);
        for (std::size_t round = 0; round < rounds; ++round)
            for (std::size_t i = begin; i < end; ++i)
            {
                const Clock::time_point start = Clock::now();
                query(i, thread);
                mine.push_back(nsSince(start));
            }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(work, t);
    work(0);
    for (std::thread& thread : pool)
        thread.join();
    const double wallNs = nsSince(wall);
    std::vector<double> all;
    for (const std::vector<double>& mine : times)
        all.insert(all.end(), mine.begin(), mine.end());
    return {all, wallNs};
}

Row measure(const Problem& problem, int threads)
{
    Row row;
    row.name = problem.name;
    row.threads = threads;
    row.pairs = problem.pairs.size();
    row.bodies = problem.pairs.bodies().size();
    const std::size_t n = problem.configurations.size();
    const collision::CollisionWorld& world = *problem.world;
    // Per thread: its scratch and its count, apart from the other thread's cache lines.
    struct alignas(64) PerThread
    {
        collision::WorldScratch scratch;
        std::size_t hits = 0;
    };
    std::vector<PerThread> perThread(static_cast<std::size_t>(threads));
    // Enough rounds that a short query's run lasts far longer than starting a thread.
    const std::size_t collisionRounds =
        std::max<std::size_t>(1, 50000 / std::max<std::size_t>(1, n));
    const std::size_t distanceRounds = 2;
    auto [collisionTimes, collisionWall] = timeQueries(
        n, threads,
        [&](std::size_t i, int t)
        {
            PerThread& mine = perThread[static_cast<std::size_t>(t)];
            mine.hits +=
                world.inCollision(problem.configurations[i], &problem.pairs, mine.scratch) ? 1 : 0;
        },
        collisionRounds);
    for (const PerThread& mine : perThread)
        row.colliding += mine.hits;
    row.colliding /= collisionRounds;
    collision::WorldDistanceRequest request;
    request.scope.pairs = &problem.pairs;
    auto [distanceTimes, distanceWall] = timeQueries(
        n, threads,
        [&](std::size_t i, int t)
        {
            (void)world.distance(problem.configurations[i], request,
                                 perThread[static_cast<std::size_t>(t)].scratch);
        },
        distanceRounds);
    if (threads == 1)
    {
        // How much of the work is narrowphase: backend calls per query, first hit and distance.
        collision::WorldCollisionRequest first;
        first.scope.pairs = &problem.pairs;
        collision::WorldScratch scratch;
        for (const model::RobotData& data : problem.configurations)
        {
            row.collisionTests +=
                static_cast<double>(world.collide(data, first, scratch).narrowphaseTests);
            row.distanceTests +=
                static_cast<double>(world.distance(data, request, scratch).narrowphaseTests);
        }
        row.collisionTests /= static_cast<double>(n);
        row.distanceTests /= static_cast<double>(n);
    }
    row.collisionNs = median(collisionTimes);
    row.distanceNs = median(distanceTimes);
    row.collisionPerSecond = 1e9 * static_cast<double>(n * collisionRounds) / collisionWall;
    row.distancePerSecond = 1e9 * static_cast<double>(n * distanceRounds) / distanceWall;
#ifdef SIMOX_BENCH_RAW_FCL
    const auto geometry = fclGeometry(world);
    std::vector<std::unique_ptr<FclManagers>> managers;
    for (int t = 0; t < threads; ++t)
        managers.push_back(std::make_unique<FclManagers>(problem, geometry));
    constexpr std::size_t kFclRounds = 3; // warm caches, as the world's many rounds have them
    std::vector<std::size_t> fclHits(static_cast<std::size_t>(threads) * 16,
                                     0); // a cache line apart
    auto fclCollision = timeQueries(
        n, threads,
        [&](std::size_t i, int t)
        {
            FclManagers& m = *managers[static_cast<std::size_t>(t)];
            m.place(problem.configurations[i]);
            fclHits[static_cast<std::size_t>(t) * 16] += m.collide() ? 1 : 0;
        },
        kFclRounds);
    auto fclDistance = timeQueries(n, threads,
                                   [&](std::size_t i, int t)
                                   {
                                       FclManagers& m = *managers[static_cast<std::size_t>(t)];
                                       m.place(problem.configurations[i]);
                                       (void)m.distance();
                                   });
    row.fclCollisionNs = median(fclCollision.first);
    row.fclDistanceNs = median(fclDistance.first);
    for (std::size_t count : fclHits)
        row.fclColliding += count;
    row.fclColliding /= kFclRounds;
#endif
    return row;
}

std::vector<model::RobotData> randomConfigurations(const model::RobotModel& robot,
                                                   std::size_t count, std::uint64_t seed)
{
    std::mt19937_64 generator(seed);
    std::vector<model::RobotData> result;
    model::RobotData data(robot);
    data.enforceJointLimits = false;
    for (std::size_t i = 0; i < count; ++i)
    {
        model::randomConfiguration(robot, generator, data.q);
        model::forwardKinematics(robot, data);
        result.push_back(data);
    }
    return result;
}

std::vector<std::string> nodeNames(const model::RobotModel& robot,
                                   const std::vector<std::string>& sets)
{
    std::vector<std::string> names;
    for (const std::string& set : sets)
        if (const model::NodeSetSpec* spec = robot.findNodeSet(set))
            for (model::NodeIndex node : spec->nodes)
                names.push_back(robot.node(node).name);
    return names;
}

std::vector<Problem>
armarProblems(const std::filesystem::path& shared,
              const std::shared_ptr<const collision::CollisionBackend>& backend,
              std::size_t queries)
{
    const std::filesystem::path file = shared / "data/simox/robots/ArmarIII/ArmarIII.xml";
    if (!std::filesystem::exists(file))
    {
        std::cerr << "bench_collision_world: " << file
                  << " is missing; skipping the ArmarIII cases\n";
        return {};
    }
    const auto robot =
        VirtualRobot::RobotIO::loadRobot(file.string(), VirtualRobot::RobotIO::eCollisionModel)
            ->modelPtr();
    collision::CollisionWorldBuilder builder(backend);
    builder.setRobot(robot);
    const collision::CollisionWorldPtr world = builder.build();
    const std::vector<model::RobotData> configurations =
        randomConfigurations(*robot, queries, 2024);
    Problem self{"armar_self", world, world->allPairs(), configurations};
    // The same with the pairs that never or always collided in 2,000 other samples allowed, as
    // a MoveIt setup would save them (computed here, not read from a file).
    collision::AllowedPairSampling sampling;
    sampling.samples = 2000;
    sampling.seed = 77;
    collision::CollisionWorldBuilder sampledBuilder(backend);
    sampledBuilder.setRobot(robot);
    sampledBuilder.allowSampled(collision::sampleAllowedPairs(*world, sampling));
    const collision::CollisionWorldPtr sampledWorld = sampledBuilder.build();
    Problem sampledSelf{"armar_self_sampled", sampledWorld, sampledWorld->allPairs(),
                        configurations};
    Problem arm{"armar_arm_vs_torso", world,
                world->pairsBetween(world->bodiesOfNodes(nodeNames(
                                        *robot, {"RightArmColModel", "RightHandColModel"})),
                                    world->bodiesOfNodes(nodeNames(*robot, {"TorsoHeadColModel"}))),
                configurations};
    return {self, sampledSelf, arm};
}

std::vector<Problem>
pandaProblems(const std::filesystem::path& shared,
              const std::shared_ptr<const collision::CollisionBackend>& backend,
              std::size_t queries)
{
    const std::filesystem::path file = shared / "bench/planning/shelf_scene.xml";
    const std::filesystem::path qFile = shared / "bench/queries/q_panda.csv";
    if (!std::filesystem::exists(file) || !std::filesystem::exists(qFile))
    {
        std::cerr << "bench_collision_world: " << file << " or " << qFile
                  << " is missing; skipping the Panda case\n";
        return {};
    }
    const VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(file.string());
    const VirtualRobot::RobotPtr panda = scene->getRobots().at(0);
    collision::CollisionWorldBuilder builder(backend);
    builder.setRobot(panda->modelPtr());
    for (const VirtualRobot::ObstaclePtr& obstacle : scene->getObstacles())
        builder.addObstacle(obstacle->getName(), obstacle->getCollisionModel()->getTriMeshModel(),
                            math::fromMatrix4f(obstacle->getGlobalPose()));
    const collision::CollisionWorldPtr world = builder.build();
    // The bench's uniform configurations (q_panda.csv), at the scene's base pose.
    std::ifstream in(qFile);
    std::string line;
    std::getline(in, line);
    std::vector<model::RobotData> configurations;
    model::RobotData data = panda->data();
    data.enforceJointLimits = false;
    const std::vector<model::NodeIndex> arm = panda->model().findNodeSet("Arm")->nodes;
    while (configurations.size() < queries && std::getline(in, line))
    {
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream cells(line);
        Eigen::VectorXd q(static_cast<Eigen::Index>(arm.size()));
        for (Eigen::Index j = 0; j < q.size(); ++j)
            cells >> q[j];
        model::setJointValues(panda->model(), data, arm, q);
        configurations.push_back(data);
    }
    return {Problem{"panda_shelf", world,
                    world->pairsBetween(world->robotBodies(), world->environmentBodies()),
                    configurations}};
}

} // namespace

int main(int argc, char** argv)
{
    bool json = false;
    std::size_t queries = 2000;
    std::string backendName = "pqp";
    std::string onlyCase;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "--json")
            json = true;
        else if (arg == "--queries" && i + 1 < argc)
            queries = std::stoul(argv[++i]);
        else if (arg == "--backend" && i + 1 < argc)
            backendName = argv[++i];
        else if (arg == "--case" && i + 1 < argc)
            onlyCase = argv[++i];
        else
        {
            std::cerr << "usage: bench_collision_world [--json] [--queries N] [--backend NAME] "
                         "[--case NAME]\n";
            return 2;
        }
    }
    try
    {
        plugin::Config config;
        plugin::PluginRegistry registry = plugin::discoverPlugins(config);
        std::shared_ptr<const collision::CollisionBackend> backend;
        if (backendName == "pqp")
            backend = std::make_shared<const collision::PqpBackend>();
        else
            backend = registry.create<collision::CollisionBackend>(backendName);
        const std::filesystem::path shared = SIMOX_SHARED_DIR;
        std::vector<Problem> problems = armarProblems(shared, backend, queries);
        for (Problem& p : pandaProblems(shared, backend, queries))
            problems.push_back(std::move(p));
        std::vector<Row> rows;
        for (const Problem& problem : problems)
        {
            if (!onlyCase.empty() && problem.name != onlyCase)
                continue;
            for (int threads : {1, 2})
            {
                if (!json)
                    std::cerr << "\r" << problem.name << ", " << threads << " thread(s)..."
                              << std::flush;
                rows.push_back(measure(problem, threads));
            }
        }
        if (!json)
            std::cerr << "\r" << std::string(60, ' ') << "\r";
        std::cout << "[\n";
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            const Row& r = rows[i];
            std::printf(
                "  {\"case\": \"%s\", \"backend\": \"%s\", \"threads\": %d, \"pairs\": %zu, "
                "\"bodies\": %zu, \"queries\": %zu, \"colliding\": %zu, \"collision_ns_median\": "
                "%.0f, "
                "\"distance_ns_median\": %.0f, \"collision_queries_per_s\": %.0f, "
                "\"distance_queries_per_s\": %.0f, \"fcl_manager_collision_ns_median\": %.0f, "
                "\"fcl_manager_distance_ns_median\": %.0f, \"fcl_manager_colliding\": %zu, "
                "\"narrowphase_per_collision\": %.2f, \"narrowphase_per_distance\": %.2f}%s\n",
                r.name.c_str(), backend->name().c_str(), r.threads, r.pairs, r.bodies, queries,
                r.colliding, r.collisionNs, r.distanceNs, r.collisionPerSecond, r.distancePerSecond,
                r.fclCollisionNs, r.fclDistanceNs, r.fclColliding, r.collisionTests,
                r.distanceTests, i + 1 < rows.size() ? "," : "");
        }
        std::cout << "]\n";
        if (!json)
        {
            std::printf("\n%-20s %3s %6s %10s %10s %10s %10s %8s %8s %9s %9s\n", "case", "thr",
                        "pairs", "coll ns", "dist ns", "fcl coll", "fcl dist", "x fclC", "x fclD",
                        "coll q/s", "dist q/s");
            for (const Row& r : rows)
                std::printf("%-20s %3d %6zu %10.0f %10.0f %10.0f %10.0f %8.2f %8.2f %9.0f %9.0f\n",
                            r.name.c_str(), r.threads, r.pairs, r.collisionNs, r.distanceNs,
                            r.fclCollisionNs, r.fclDistanceNs,
                            r.fclCollisionNs > 0 ? r.collisionNs / r.fclCollisionNs : 0.0,
                            r.fclDistanceNs > 0 ? r.distanceNs / r.fclDistanceNs : 0.0,
                            r.collisionPerSecond, r.distancePerSecond);
            std::printf("colliding configurations (world / fcl manager), narrowphase calls per "
                        "first-hit / distance query:\n");
            for (const Row& r : rows)
                if (r.threads == 1)
                    std::printf("  %-20s %zu / %zu, %.2f / %.2f\n", r.name.c_str(), r.colliding,
                                r.fclColliding, r.collisionTests, r.distanceTests);
        }
        return 0;
    }
    catch (const std::exception& e)
    {
        std::cerr << "bench_collision_world: " << e.what() << "\n";
        return 1;
    }
}
