// Each engine against closed-form answers: free fall, a box at rest, a pendulum's period, a box
// on an inclined plane, the joint motors and limits, contact forces.
#include "physics_test_support.hpp"

#include <cmath>
#include <vector>

using namespace simox;
using namespace simox::physics;
using simox::test::boxBody;
using simox::test::sphereBody;

namespace
{

constexpr double kG = 9.81;

Pose at(double x, double y, double z)
{
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(x, y, z);
    return p;
}

/// A 1 kg ball (r = 2 cm) on a massless-rod-like hinge about y through the pivot (0, 0, 1), its
/// centre `length` below the pivot when q = 0, placed at q = q0.
WorldSpec pendulum(double length, double q0)
{
    WorldSpec spec;
    spec.floor = false;
    Pose pose = Pose::Identity();
    pose.linear() = Eigen::AngleAxisd(q0, Eigen::Vector3d::UnitY()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(0, 0, 1) + pose.linear() * Eigen::Vector3d(0, 0, -length);
    spec.bodies.push_back(sphereBody("bob", 0.02, 1.0, pose));
    JointSpec joint;
    joint.name = "hinge";
    joint.child = 0;
    joint.anchor = Eigen::Vector3d(0, 0, 1);
    joint.axis = Eigen::Vector3d::UnitY();
    joint.position = q0;
    joint.limited = false;
    spec.joints.push_back(joint);
    return spec;
}

/// Mean period from the downward zero crossings of q.
double measuredPeriod(PhysicsWorld& world, double seconds)
{
    std::vector<double> crossings;
    double last = world.joint(0).position;
    const long steps = std::lround(seconds / world.spec().timeStep);
    for (long i = 0; i < steps; ++i)
    {
        world.step({1});
        const double q = world.joint(0).position;
        if (last > 0.0 && q <= 0.0)
            crossings.push_back(world.time() - world.spec().timeStep * q / (q - last));
        last = q;
    }
    if (crossings.size() < 2)
        return 0.0;
    return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

double slideDistance(PhysicsEngine& engine, double angleDeg, double mu)
{
    const double a = angleDeg * M_PI / 180.0;
    WorldSpec spec;
    spec.floor = false;
    const Eigen::Matrix3d r = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    BodySpec ramp = boxBody("ramp", Eigen::Vector3d(4, 1, 0.1), 1.0, Pose::Identity());
    ramp.type = BodyType::Static;
    ramp.pose.linear() = r;
    ramp.friction = 1.0;
    spec.bodies.push_back(ramp);
    BodySpec box = boxBody("box", Eigen::Vector3d(0.1, 0.1, 0.1), 1.0, Pose::Identity());
    box.pose.linear() = r;
    box.pose.translation() = r * Eigen::Vector3d(0, 0, 0.05 + 0.05);
    box.friction = mu; // the contact's friction: mu * 1.0
    spec.bodies.push_back(box);
    auto world = engine.createWorld(spec);
    world->step({200}); // 0.2 s: the contact settles (or the box starts sliding)
    const Eigen::Vector3d start = world->body(1).pose.translation();
    world->step({1000});
    return (world->body(1).pose.translation() - start).norm();
}

} // namespace

TEST_P(PhysicsEngineTest, FreeFallFollowsHalfGTSquared)
{
    WorldSpec spec;
    spec.floor = false;
    // Semi-implicit Euler is ahead of g t^2 / 2 by g t dt / 2: 0.5 mm after 1 s at dt = 0.1 ms.
    spec.timeStep = 1e-4;
    spec.bodies.push_back(sphereBody("ball", 0.05, 0.5, at(0, 0, 10)));
    auto world = engine->createWorld(spec);
    world->step({10000});
    EXPECT_NEAR(world->time(), 1.0, 1e-9);
    const BodyState s = world->body(0);
    EXPECT_NEAR(s.pose.translation().z(), 10.0 - 0.5 * kG, 1e-3);
    EXPECT_NEAR(s.pose.translation().x(), 0.0, 1e-9);
    EXPECT_NEAR(s.linearVelocity.z(), -kG, 1e-3);
}

TEST_P(PhysicsEngineTest, BoxRestsAtHalfItsHeightWithoutDrift)
{
    WorldSpec spec;
    const double mass = 2.0;
    spec.bodies.push_back(boxBody("box", Eigen::Vector3d(0.2, 0.3, 0.1), mass, at(0.3, -0.2, 0.06)));
    auto world = engine->createWorld(spec);
    world->step({1000});
    const Pose settled = world->body(0).pose;
    EXPECT_NEAR(settled.translation().z(), 0.05, 0.5e-3);
    world->step({10000});
    const Pose later = world->body(0).pose;
    EXPECT_NEAR(later.translation().z(), 0.05, 0.5e-3);
    EXPECT_LT((later.translation() - settled.translation()).norm(), 0.5e-3) << "drift over 10 s";
    EXPECT_LT(Eigen::AngleAxisd(later.linear() * settled.linear().transpose()).angle(), 1e-3);
    EXPECT_NEAR(world->time(), 11.0, 1e-6);

    // The floor carries the weight: the normal forces add up to m g, each normal points from
    // the body below (A) to the one above (B).
    const WorldState state = world->state();
    ASSERT_FALSE(state.contacts.empty());
    double total = 0.0;
    for (const ContactPoint& c : state.contacts)
    {
        total += c.normalForce;
        const bool floorIsA = c.bodyA == -1;
        EXPECT_TRUE(floorIsA || c.bodyB == -1);
        EXPECT_GT((floorIsA ? 1.0 : -1.0) * c.normal.z(), 0.99);
        EXPECT_NEAR(c.position.z(), 0.0, 2e-3);
        EXPECT_GE(c.depth, 0.0);
    }
    EXPECT_NEAR(total, mass * kG, 0.02 * mass * kG);
}

TEST_P(PhysicsEngineTest, PendulumPeriodMatchesSmallAngleFormula)
{
    const double length = 0.5;
    WorldSpec spec = pendulum(length, 0.05);
    auto world = engine->createWorld(spec);
    EXPECT_NEAR(world->joint(0).position, 0.05, 1e-12);
    world->step({10});
    EXPECT_LT(world->joint(0).position, 0.05) << "gravity pulls q towards 0";
    const double inertia = 0.4 * 1.0 * 0.02 * 0.02 + 1.0 * length * length;
    const double expected = 2.0 * M_PI * std::sqrt(inertia / (1.0 * kG * length));
    const double period = measuredPeriod(*world, 6.0);
    EXPECT_NEAR(period, expected, 0.01 * expected) << "expected " << expected << " s";
}

TEST_P(PhysicsEngineTest, BoxOnInclinedPlaneSlidesOnlyWhenTanAngleExceedsMu)
{
    const double mu = 0.5;
    // 20 deg: tan = 0.36 < mu, the box stays.
    EXPECT_LT(slideDistance(*engine, 20.0, mu), 2e-3);
    // 35 deg: tan = 0.70 > mu, it slides with a = g (sin - mu cos) from rest at t = 0; measured
    // from t = 0.2 s to 1.2 s: a/2 (1.2^2 - 0.2^2).
    const double a = 35.0 * M_PI / 180.0;
    const double expected = 0.5 * kG * (std::sin(a) - mu * std::cos(a)) * (1.2 * 1.2 - 0.2 * 0.2);
    EXPECT_NEAR(slideDistance(*engine, 35.0, mu), expected, 0.05 * expected);
}

TEST_P(PhysicsEngineTest, MotorsAndLimitsActAlongTheJointAxis)
{
    const double length = 0.5;
    WorldSpec spec = pendulum(length, 0.0);
    spec.joints[0].limited = true;
    spec.joints[0].lo = -0.3;
    spec.joints[0].hi = 0.3;
    auto world = engine->createWorld(spec);

    // Position control holds 0.25 rad against gravity; the motor carries m g L sin q.
    world->setCommand(0, {JointCommand::Mode::Position, 0.25, 0.0, 0.0});
    world->step({1500});
    EXPECT_NEAR(world->joint(0).position, 0.25, 1e-3);
    EXPECT_NEAR(world->joint(0).effort, kG * length * std::sin(0.25), 0.03 * kG * length * std::sin(0.25));

    // Velocity control: -0.5 rad/s for 0.4 s.
    const double before = world->joint(0).position;
    world->setCommand(0, {JointCommand::Mode::Velocity, 0.0, -0.5, 0.0});
    world->step({400});
    EXPECT_NEAR(world->joint(0).velocity, -0.5, 1e-2);
    EXPECT_NEAR(world->joint(0).position, before - 0.2, 5e-3);

    // A torque of 3 N m pushes towards q = asin(3 / (m g L)) = 0.66, past the upper limit 0.3.
    world->setCommand(0, {JointCommand::Mode::Torque, 0.0, 0.0, 3.0});
    world->step({2000});
    EXPECT_NEAR(world->joint(0).position, 0.3, 1e-2);
    EXPECT_DOUBLE_EQ(world->joint(0).effort, 3.0);
    world->setCommand(0, {JointCommand::Mode::Torque, 0.0, 0.0, -3.0});
    world->step({2000});
    EXPECT_NEAR(world->joint(0).position, -0.3, 1e-2);
}

TEST_P(PhysicsEngineTest, PrismaticJointMotorsAndLimits)
{
    // A 2 kg box on a vertical slider (axis z) from the world, limits [-0.2, 0.2] m.
    WorldSpec spec;
    spec.floor = false;
    spec.bodies.push_back(boxBody("lift", Eigen::Vector3d(0.1, 0.1, 0.1), 2.0, at(0, 0, 1)));
    JointSpec joint;
    joint.name = "slider";
    joint.kind = JointKind::Prismatic;
    joint.child = 0;
    joint.anchor = Eigen::Vector3d(0, 0, 1);
    joint.axis = Eigen::Vector3d::UnitZ();
    joint.lo = -0.2;
    joint.hi = 0.2;
    spec.joints.push_back(joint);
    auto world = engine->createWorld(spec);
    world->setCommand(0, {JointCommand::Mode::Position, 0.1, 0.0, 0.0});
    world->step({1000});
    EXPECT_NEAR(world->joint(0).position, 0.1, 1e-3);
    EXPECT_NEAR(world->body(0).pose.translation().z(), 1.1, 1e-3) << "q > 0 moves the child along +axis";
    EXPECT_NEAR(world->joint(0).effort, 2.0 * kG, 0.03 * 2.0 * kG) << "the motor carries the weight";
    // Free: it falls onto the lower limit.
    world->setCommand(0, {});
    world->step({1000});
    EXPECT_NEAR(world->joint(0).position, -0.2, 5e-3);
    // A force of 40 N lifts it (against 19.6 N of weight) to the upper limit.
    world->setCommand(0, {JointCommand::Mode::Torque, 0.0, 0.0, 40.0});
    world->step({1000});
    EXPECT_NEAR(world->joint(0).position, 0.2, 5e-3);
}

TEST_P(PhysicsEngineTest, BadInputNamesTheBody)
{
    auto message = [&](const WorldSpec& spec)
    {
        try
        {
            engine->createWorld(spec);
        }
        catch (const simox::Exception& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    WorldSpec spec;
    spec.bodies.push_back(sphereBody("ball", 0.05, 0.0, at(0, 0, 1)));
    spec.bodies[0].sourceFile = "ball.xml";
    spec.bodies[0].sourceLine = 7;
    EXPECT_EQ(message(spec), "ball.xml:7: body 'ball': expected a mass > 0 kg for a dynamic body, got 0 kg");
    spec.bodies[0].mass = -1.0;
    EXPECT_EQ(message(spec), "ball.xml:7: body 'ball': expected a mass > 0 kg for a dynamic body, got -1 kg");
    spec.bodies[0].mass = 1.0;
    spec.bodies[0].inertia = Eigen::Vector3d(1e-3, -1e-3, 1e-3).asDiagonal();
    EXPECT_NE(message(spec).find("ball.xml:7: body 'ball': expected a positive definite inertia matrix"),
              std::string::npos)
        << message(spec);
    spec.bodies[0].inertia = Eigen::Matrix3d::Identity();
    spec.bodies[0].inertia(0, 1) = 0.5; // not symmetric
    EXPECT_NE(message(spec).find("expected a symmetric inertia matrix"), std::string::npos);
    spec.bodies[0].inertia = 1e-3 * Eigen::Matrix3d::Identity();
    spec.timeStep = 0.0;
    EXPECT_EQ(message(spec), "physics world: expected a time step > 0 s, got 0 s");
    spec.timeStep = 0.001;
    EXPECT_EQ(message(spec), "no error");
    // A static body needs no mass.
    spec.bodies[0].type = BodyType::Static;
    spec.bodies[0].mass = 0.0;
    EXPECT_EQ(message(spec), "no error");
}

TEST_P(PhysicsEngineTest, DeclaresTheSharedControllerParameters)
{
    EXPECT_TRUE(engine->hasParam("position_gain"));
    EXPECT_TRUE(engine->hasParam("velocity_gain"));
    EXPECT_TRUE(engine->hasParam("default_max_effort"));
    engine->setParam("position_gain", 20.0);
    EXPECT_DOUBLE_EQ(engine->positionGain(), 20.0);
    EXPECT_THROW(engine->setParam("position_gain", -1.0), simox::Exception);
    // kp dt > 1 would overshoot every step.
    engine->setParam("position_gain", 2000.0);
    WorldSpec spec = pendulum(0.5, 0.0);
    EXPECT_THROW(engine->createWorld(spec), simox::Exception);
}

INSTANTIATE_TEST_SUITE_P(Engines, PhysicsEngineTest, ::testing::Values("bullet", "ode"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
