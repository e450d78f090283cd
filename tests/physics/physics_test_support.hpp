#pragma once
// The physics engines under test: each test runs once per engine plugin ("bullet", "ode") and
// skips, naming the plugin, when that plugin was not built.

#include <gtest/gtest.h>

#include <simox/physics/physics_engine.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace simox::test
{

/// The project's demo scene (data/scenes/demo_scene.xml).
inline std::filesystem::path demoScenePath()
{
    return std::filesystem::path(SIMOX_PROJECT_DATA_DIR) / "scenes" / "demo_scene.xml";
}

inline std::shared_ptr<physics::PhysicsEngine> createEngine(const std::string& name)
{
    plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    if (!registry.contains(physics::PhysicsEngine::kPluginKind, name))
        return nullptr;
    return registry.create<physics::PhysicsEngine>(name);
}

/// A dynamic box body (m), its inertia that of a solid box.
inline physics::BodySpec boxBody(const std::string& name, const Eigen::Vector3d& size, double mass,
                                 const Pose& pose)
{
    physics::BodySpec body;
    body.name = name;
    body.mass = mass;
    body.inertia = Eigen::Vector3d(mass / 12 * (size.y() * size.y() + size.z() * size.z()),
                                   mass / 12 * (size.x() * size.x() + size.z() * size.z()),
                                   mass / 12 * (size.x() * size.x() + size.y() * size.y()))
                       .asDiagonal();
    body.pose = pose;
    physics::ShapeSpec shape;
    shape.kind = physics::ShapeSpec::Kind::Box;
    shape.halfExtents = 0.5 * size;
    body.shapes.push_back(shape);
    return body;
}

inline physics::BodySpec sphereBody(const std::string& name, double radius, double mass, const Pose& pose)
{
    physics::BodySpec body;
    body.name = name;
    body.mass = mass;
    body.inertia = (0.4 * mass * radius * radius) * Eigen::Matrix3d::Identity();
    body.pose = pose;
    physics::ShapeSpec shape;
    shape.kind = physics::ShapeSpec::Kind::Sphere;
    shape.radius = radius;
    body.shapes.push_back(shape);
    return body;
}

} // namespace simox::test

class PhysicsEngineTest : public ::testing::TestWithParam<std::string>
{
  protected:
    void SetUp() override
    {
        engine = simox::test::createEngine(GetParam());
        if (!engine)
            GTEST_SKIP() << "physics plugin '" << GetParam() << "' was not built (its library: "
                         << (GetParam() == "ode" ? "libode-dev" : "libbullet-dev") << ")";
    }
    std::shared_ptr<simox::physics::PhysicsEngine> engine;
};
