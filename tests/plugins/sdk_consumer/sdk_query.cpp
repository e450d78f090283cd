// Runs a collision and a planning query through the backends the configuration selects and
// checks the answers. Exit status 0 when every check holds, 1 otherwise (each failure printed).
#include <simox/core/exception.hpp>
#include <cmath>
#include <iostream>
#include <simox/collision/collision_backend.hpp>
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_discovery.hpp>

namespace
{

int failures = 0;

void check(bool condition, const std::string& what)
{
    std::cout << (condition ? "ok    " : "FAIL  ") << what << '\n';
    if (!condition)
        ++failures;
}

/// An axis-aligned cube of edge `size` (mm) centred at the origin, outward-facing triangles.
simox::geometry::TriMesh cube(float size)
{
    simox::geometry::TriMesh mesh;
    const float h = size / 2;
    for (int i = 0; i < 8; ++i)
        mesh.vertices.emplace_back((i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h);
    mesh.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return mesh;
}

Eigen::Isometry3d at(double x, double y, double z, double yawRadians = 0)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(x, y, z));
    pose.rotate(Eigen::AngleAxisd(yawRadians, Eigen::Vector3d::UnitZ()));
    return pose;
}

void collisionQueries(simox::plugin::PluginRegistry& registry, const simox::plugin::Config& config)
{
    auto backend =
        simox::plugin::createSelected<simox::collision::CollisionBackend>(registry, config);
    check(backend->name() == config.backend("collision"),
          "collision backend is the selected one: " + backend->name());
    const auto a = backend->createModel(cube(100));
    const auto b = backend->createModel(cube(100));
    const simox::collision::CollisionRequest request{4, true};

    const auto apart = backend->collide(*a, at(0, 0, 0), *b, at(150, 0, 0), request);
    check(!apart.collision, "cubes 50 mm apart do not collide");
    const auto apartDistance = backend->distance(*a, at(0, 0, 0), *b, at(150, 0, 0), {});
    check(std::abs(apartDistance.distance - 50.0) < 1e-6,
          "their distance is 50 mm: " + std::to_string(apartDistance.distance));
    check(std::abs(apartDistance.pointOnA.x() - 50.0) < 1e-6 &&
              std::abs(apartDistance.pointOnB.x() - 100.0) < 1e-6,
          "witness points lie on the facing faces");

    const auto overlapping = backend->collide(*a, at(0, 0, 0), *b, at(80, 10, -5), request);
    check(overlapping.collision, "cubes overlapping by 20 mm collide");
    check(!overlapping.contacts.empty() && overlapping.contacts.size() <= 4,
          "with 1 to 4 contacts as requested");
    check(backend->distance(*a, at(0, 0, 0), *b, at(80, 10, -5), {}).distance == 0.0,
          "and are 0 mm apart");

    // Turned by 45 degrees, B's edge reaches 50 * sqrt(2) towards A.
    const double expected = 150.0 - 50.0 * std::sqrt(2.0) - 50.0;
    const auto turned = backend->distance(*a, at(0, 0, 0), *b, at(150, 0, 0, M_PI / 4), {});
    check(std::abs(turned.distance - expected) < 1e-4,
          "a cube turned 45 degrees is " + std::to_string(expected) +
              " mm away: " + std::to_string(turned.distance));
}

void planningQuery(simox::plugin::PluginRegistry& registry, const simox::plugin::Config& config)
{
    using simox::planning::State;
    auto planner = simox::plugin::createSelected<simox::planning::Planner>(registry, config);
    check(planner->name() == config.backend("planner"),
          "planner is the selected one: " + planner->name());

    // A 10 x 10 square with a wall x in [4, 6], y in [0, 8]: the path must pass above y = 8.
    auto space = std::make_shared<simox::planning::StateSpace>(Eigen::Vector2d(0, 0),
                                                               Eigen::Vector2d(10, 10));
    auto isFree = [](const State& s) { return !(s[0] >= 4 && s[0] <= 6 && s[1] <= 8); };
    auto checker = std::make_shared<simox::planning::FunctionValidityChecker>(isFree);
    planner->setup(space, checker, config.options("planner", planner->name()));
    for (const auto& [key, value] : config.options("planner", planner->name()))
        check(planner->param(key) == value, "config option " + key + " reached the planner");

    const State start = Eigen::Vector2d(1, 1), goal = Eigen::Vector2d(9, 1);
    const auto result = planner->solve(start, goal, 10.0);
    check(result.status.code == simox::planning::PlannerStatus::Code::ExactSolution,
          "planner solved the wall problem: " + result.status.toString());
    if (result.path.size() < 2)
    {
        check(false, "the path has at least two states");
        return;
    }
    check(result.path.front().isApprox(start) && result.path.back().isApprox(goal),
          "path runs from start to goal");
    bool valid = true, climbed = false;
    for (std::size_t i = 0; i + 1 < result.path.size(); ++i)
        for (int k = 0; k <= 100; ++k)
        {
            const State s = space->interpolate(result.path[i], result.path[i + 1], k / 100.0);
            valid = valid && isFree(s) && space->satisfiesBounds(s);
            climbed = climbed || s[1] > 8;
        }
    check(valid, "every segment is collision-free (checked at 1/100 steps)");
    check(climbed, "the path goes around the wall");
}

} // namespace

int main()
{
    try
    {
        const auto config =
            simox::plugin::loadConfig(simox::plugin::ConfigSearch::fromEnvironment());
        auto registry = simox::plugin::discoverPlugins(config);
        config.validate(registry);
        collisionQueries(registry, config);
        planningQuery(registry, config);
    }
    catch (const simox::Exception& e)
    {
        std::cout << "FAIL  " << e.what() << '\n';
        return 1;
    }
    std::cout << (failures == 0 ? "all checks passed\n"
                                : std::to_string(failures) + " checks failed\n");
    return failures == 0 ? 0 : 1;
}
