// bench_dynamics: simulated seconds per wall second of each physics engine plugin on
//  - demo: the demo scene (the DemoArm holding its init configuration under position control,
//    the cereal box, cup and ball on the table), 1 ms steps;
//  - armar: ArmarIII (../shared, meshes through the mesh-loader plugins) on the floor, its root
//    fixed, every joint holding its initial value under position control, 1 ms steps.
// Usage: bench_dynamics [--seconds S] [--runs N] [--json]   (S simulated seconds per run, default 2)
#include "bench_timing.hpp"

#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/io/scene_reader.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/physics/scene_world.hpp>
#include <simox/physics/select_engine.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace
{

using namespace simox;

struct Row
{
    std::string engine, world;
    std::size_t bodies = 0, joints = 0;
    double factor = 0.0; ///< median over runs
    double msPerStep = 0.0;
};

/// Median real-time factor of `runs` runs of `seconds` each, every joint holding its start value.
Row measure(physics::PhysicsEngine& engine, const physics::WorldSpec& spec, double seconds, int runs)
{
    Row row;
    row.bodies = spec.bodies.size();
    row.joints = spec.joints.size();
    std::vector<double> factors, perStep;
    const long steps = std::lround(seconds / spec.timeStep);
    for (int r = 0; r < runs; ++r)
    {
        auto world = engine.createWorld(spec);
        for (std::size_t j = 0; j < spec.joints.size(); ++j)
            world->setCommand(static_cast<int>(j),
                              {physics::JointCommand::Mode::Position, spec.joints[j].position, 0.0, 0.0});
        const auto start = bench::Clock::now();
        world->step({steps});
        const double ns = bench::nsSince(start);
        factors.push_back(seconds / (ns * 1e-9));
        perStep.push_back(ns * 1e-6 / static_cast<double>(steps));
    }
    row.factor = bench::median(factors);
    row.msPerStep = bench::median(perStep);
    return row;
}

} // namespace

int main(int argc, char** argv)
{
    double seconds = 2.0;
    int runs = 3;
    bool json = false;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc)
            seconds = std::max(0.01, std::atof(argv[++i]));
        else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
            runs = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else
        {
            std::fprintf(stderr, "usage: bench_dynamics [--seconds S] [--runs N] [--json]\n");
            return 2;
        }
    }
    try
    {
        const plugin::Config config;
        plugin::PluginRegistry registry = plugin::discoverPlugins(config);
        const geometry::MeshLoaderSet loaders = geometry::MeshLoaderSet::withPlugins(registry, config);
        io::LoadOptions load;
        load.meshLoaders = &loaders;
        load.warnings = [](const simox::Warning&) {};

        std::vector<std::pair<std::string, physics::WorldSpec>> worlds;
        const io::SceneSpec demo =
            io::loadScene(std::filesystem::path(SIMOX_PROJECT_DATA_DIR) / "scenes/demo_scene.xml", load);
        worlds.emplace_back("demo", physics::buildSceneWorld(demo, {}).spec);
        const std::filesystem::path armarFile =
            std::filesystem::path(SIMOX_SHARED_DIR) / "data/simox/robots/ArmarIII/ArmarIII.xml";
        if (std::filesystem::exists(armarFile))
        {
            auto armar = io::loadRobotModel(armarFile, load);
            physics::SceneWorld world;
            model::RobotData data(*armar);
            physics::SceneWorldOptions options;
            physics::addRobot(world, "ArmarIII", armar, data, options);
            worlds.emplace_back("armar", world.spec);
        }
        else
            std::fprintf(stderr, "bench_dynamics: %s missing, no ArmarIII row\n", armarFile.string().c_str());

        std::vector<Row> rows;
        for (const std::string& name : registry.names(physics::PhysicsEngine::kPluginKind))
        {
            auto engine = physics::createEngine(registry, config, name);
            for (const auto& [label, spec] : worlds)
            {
                Row row = measure(*engine, spec, seconds, runs);
                row.engine = name;
                row.world = label;
                rows.push_back(row);
            }
        }
        if (json)
        {
            std::map<std::string, std::vector<const Row*>> byEngine;
            for (const Row& r : rows)
                byEngine[r.engine].push_back(&r);
            std::printf("{\"simulated_s_per_run\": %.3f, \"runs\": %d", seconds, runs);
            for (const auto& [engine, list] : byEngine)
            {
                std::printf(",\n \"%s\": {", engine.c_str());
                for (std::size_t i = 0; i < list.size(); ++i)
                    std::printf("%s\"realtime_factor_%s\": %.3f, \"ms_per_step_%s\": %.4f, \"bodies_%s\": %zu, \"joints_%s\": %zu",
                                i ? ", " : "", list[i]->world.c_str(), list[i]->factor, list[i]->world.c_str(),
                                list[i]->msPerStep, list[i]->world.c_str(), list[i]->bodies, list[i]->world.c_str(),
                                list[i]->joints);
                std::printf("}");
            }
            std::printf("}\n");
            return 0;
        }
        std::printf("%-8s %-6s %7s %7s %14s %12s\n", "engine", "world", "bodies", "joints", "realtime x", "ms/step");
        for (const Row& r : rows)
            std::printf("%-8s %-6s %7zu %7zu %14.2f %12.4f\n", r.engine.c_str(), r.world.c_str(), r.bodies, r.joints,
                        r.factor, r.msPerStep);
    }
    catch (const std::exception& e)
    {
        std::fprintf(stderr, "bench_dynamics: %s\n", e.what());
        return 1;
    }
    return 0;
}
