// Bullet and ODE agree: the same worlds give the same answers within the analytic tolerances.
#include "physics_test_support.hpp"

#include <simox/io/scene_reader.hpp>
#include <simox/physics/scene_world.hpp>

#include <cmath>
#include <map>

using namespace simox;
using namespace simox::physics;

namespace
{

struct Answers
{
    double fallZ = 0.0;
    double restZ = 0.0;
    double slide = 0.0;
    std::vector<double> armQ; ///< the demo arm after 1 s holding with the ball on the table
    double ballZ = 0.0;
};

Answers run(PhysicsEngine& engine)
{
    Answers a;
    {
        WorldSpec spec;
        spec.floor = false;
        spec.timeStep = 1e-4;
        Pose p = Pose::Identity();
        p.translation().z() = 10.0;
        spec.bodies.push_back(test::sphereBody("ball", 0.05, 0.5, p));
        auto world = engine.createWorld(spec);
        world->step({10000});
        a.fallZ = world->body(0).pose.translation().z();
    }
    {
        WorldSpec spec;
        Pose p = Pose::Identity();
        p.translation().z() = 0.06;
        spec.bodies.push_back(test::boxBody("box", Eigen::Vector3d(0.2, 0.3, 0.1), 2.0, p));
        auto world = engine.createWorld(spec);
        world->step({2000});
        a.restZ = world->body(0).pose.translation().z();
    }
    {
        // A box pushed along the floor: v0 = 1 m/s, mu = 0.5, stops after v0^2 / (2 mu g).
        WorldSpec spec;
        Pose p = Pose::Identity();
        p.translation().z() = 0.05;
        BodySpec box = test::boxBody("box", Eigen::Vector3d(0.1, 0.1, 0.1), 1.0, p);
        box.friction = 0.5;
        box.linearVelocity = Eigen::Vector3d(1.0, 0, 0);
        spec.bodies.push_back(box);
        auto world = engine.createWorld(spec);
        world->step({1000});
        a.slide = world->body(0).pose.translation().x();
    }
    {
        io::LoadOptions options;
        options.warnings = [](const simox::Warning&) {};
        const io::SceneSpec scene = io::loadScene(test::demoScenePath(), options);
        const SceneWorld sw = buildSceneWorld(scene, {});
        auto world = engine.createWorld(sw.spec);
        for (std::size_t j = 0; j < sw.spec.joints.size(); ++j)
            world->setCommand(static_cast<int>(j),
                              {JointCommand::Mode::Position, sw.spec.joints[j].position, 0.0, 0.0});
        world->step({1000});
        for (std::size_t j = 0; j < sw.spec.joints.size(); ++j)
            a.armQ.push_back(world->joint(static_cast<int>(j)).position);
        a.ballZ = world->body(world->findBody("Ball")).pose.translation().z();
    }
    return a;
}

} // namespace

TEST(PhysicsEnginesAgree, BulletAndOdeGiveTheSameAnswers)
{
    auto bullet = test::createEngine("bullet");
    auto ode = test::createEngine("ode");
    if (!bullet || !ode)
        GTEST_SKIP() << "needs both physics plugins, 'bullet' (libbullet-dev) and 'ode' (libode-dev)";
    const Answers b = run(*bullet);
    const Answers o = run(*ode);
    EXPECT_NEAR(b.fallZ, o.fallZ, 1e-3);
    EXPECT_NEAR(b.restZ, o.restZ, 0.5e-3);
    const double stop = 1.0 / (2 * 0.5 * 9.81);
    EXPECT_NEAR(b.slide, stop, 0.05 * stop);
    EXPECT_NEAR(o.slide, stop, 0.05 * stop);
    EXPECT_NEAR(b.slide, o.slide, 0.05 * stop);
    ASSERT_EQ(b.armQ.size(), o.armQ.size());
    for (std::size_t j = 0; j < b.armQ.size(); ++j)
        EXPECT_NEAR(b.armQ[j], o.armQ[j], 2e-3) << "joint " << j;
    EXPECT_NEAR(b.ballZ, o.ballZ, 1e-3);
}
