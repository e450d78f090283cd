// The model's <Physics> reaches the engines: the demo scene as a world (masses, centres of mass,
// bodies, joints, units), the demo arm holding a configuration and following the scene's
// trajectory under position control, bad <Physics> named with FILE:LINE.
#include "physics_test_support.hpp"

#include <simox/io/load_options.hpp>
#include <simox/io/scene_reader.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/physics/scene_world.hpp>

#include <cmath>

using namespace simox;
using namespace simox::physics;

namespace
{

io::LoadOptions quiet()
{
    io::LoadOptions options;
    options.warnings = [](const simox::Warning&) {};
    return options;
}

io::SceneSpec demoScene() { return io::loadScene(test::demoScenePath(), quiet()); }

int bodyNamed(const SceneWorld& world, const std::string& name)
{
    for (std::size_t i = 0; i < world.spec.bodies.size(); ++i)
        if (world.spec.bodies[i].name == name)
            return static_cast<int>(i);
    return -1;
}

/// Every joint of robot 0 under position control at `targets` (q order, model units).
void holdAt(PhysicsWorld& world, const SceneWorld& scene, const Eigen::VectorXd& targets,
            const Eigen::VectorXd& velocities)
{
    const RobotBodies& robot = scene.robots[0];
    for (std::size_t q = 0; q < robot.qJoint.size(); ++q)
        if (robot.qJoint[q] >= 0)
            world.setCommand(robot.qJoint[q],
                             {JointCommand::Mode::Position, scene.jointValueToSi(robot.qJoint[q], targets[static_cast<Eigen::Index>(q)]),
                              scene.jointValueToSi(robot.qJoint[q], velocities[static_cast<Eigen::Index>(q)]), 0.0});
}

} // namespace

TEST(SceneWorld, DemoSceneBecomesBodiesAndJointsInMetres)
{
    const io::SceneSpec scene = demoScene();
    const SceneWorld world = buildSceneWorld(scene, {});
    ASSERT_EQ(world.robots.size(), 1u);
    const RobotBodies& arm = world.robots[0];
    // Base (static, the fixed base) plus one body per moving node: 7 arm joints, 8 finger joints.
    EXPECT_EQ(world.spec.joints.size(), 15u);
    const int base = bodyNamed(world, "DemoArm/Base");
    ASSERT_GE(base, 0);
    EXPECT_EQ(world.spec.bodies[static_cast<std::size_t>(base)].type, BodyType::Static);
    // The base stands on the table at (-450, 0, 750) mm.
    EXPECT_TRUE(world.spec.bodies[static_cast<std::size_t>(base)].pose.translation().isApprox(
        Eigen::Vector3d(-0.45, 0, 0.75), 1e-12));
    const int joint1 = bodyNamed(world, "DemoArm/Joint1");
    ASSERT_GE(joint1, 0);
    const BodySpec& link1 = world.spec.bodies[static_cast<std::size_t>(joint1)];
    EXPECT_EQ(link1.type, BodyType::Dynamic);
    EXPECT_DOUBLE_EQ(link1.mass, 4.0);
    // CoM at the bounding-box centre of its cylinder: 95 mm up the node's z.
    EXPECT_NEAR(link1.com.z(), 0.095, 1e-6);
    ASSERT_EQ(link1.shapes.size(), 1u);
    EXPECT_EQ(link1.shapes[0].kind, ShapeSpec::Kind::Cylinder) << "primitives stay primitives";
    EXPECT_NEAR(link1.shapes[0].radius, 0.07, 1e-9);
    EXPECT_NEAR(link1.shapes[0].height, 0.19, 1e-9);
    // Joint 2 (axis y) 340 mm above the base.
    const JointSpec& j2 = world.spec.joints[static_cast<std::size_t>(arm.qJoint[1])];
    EXPECT_EQ(j2.name, "Joint2");
    EXPECT_TRUE(j2.anchor.isApprox(Eigen::Vector3d(-0.45, 0, 0.75 + 0.34), 1e-9));
    EXPECT_TRUE(j2.axis.isApprox(Eigen::Vector3d::UnitY(), 1e-9));
    EXPECT_NEAR(j2.lo, -120.0 * M_PI / 180.0, 1e-9);
    EXPECT_DOUBLE_EQ(world.spec.joints[static_cast<std::size_t>(arm.qJoint[0])].maxEffort, 176.0);
    // The table is static (<SimulationType value="Static"/>), the ball dynamic with its 60 g.
    const int table = bodyNamed(world, "Table");
    const int ball = bodyNamed(world, "Ball");
    ASSERT_GE(table, 0);
    ASSERT_GE(ball, 0);
    EXPECT_EQ(world.spec.bodies[static_cast<std::size_t>(table)].type, BodyType::Static);
    EXPECT_EQ(world.spec.bodies[static_cast<std::size_t>(ball)].type, BodyType::Dynamic);
    EXPECT_DOUBLE_EQ(world.spec.bodies[static_cast<std::size_t>(ball)].mass, 0.06);
    EXPECT_TRUE(world.spec.bodies[static_cast<std::size_t>(ball)].pose.translation().isApprox(
        Eigen::Vector3d(0.3, 0, 0.78), 1e-12));
    // The cereal box's <Friction value="0.6"/>; others the default.
    EXPECT_DOUBLE_EQ(world.spec.bodies[static_cast<std::size_t>(bodyNamed(world, "CerealBox"))].friction, 0.6);
    EXPECT_DOUBLE_EQ(world.spec.bodies[static_cast<std::size_t>(ball)].friction, 0.5);
    EXPECT_NO_THROW(validate(world.spec));
}

TEST(SceneWorld, DynamicObjectWithoutMassIsRefusedWithItsLine)
{
    const std::string xml = R"(<Scene name="S">
  <ManipulationObject name="Brick">
    <Visualization><Primitives><Box width="100" height="100" depth="100"/></Primitives><UseAsCollisionModel/></Visualization>
    <Physics>
      <Mass value="0" units="kg"/>
      <SimulationType value="Dynamic"/>
    </Physics>
  </ManipulationObject>
</Scene>)";
    const io::SceneSpec scene = io::loadSceneFromString(xml, ".", quiet());
    const SceneWorld world = buildSceneWorld(scene, {});
    try
    {
        validate(world.spec);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(":2: body 'Brick': expected a mass > 0 kg for a dynamic body, got 0 kg"),
                  std::string::npos)
            << e.what();
    }
}

TEST(SceneWorld, RobotDataFromTheInitialStateIsTheSceneConfiguration)
{
    const io::SceneSpec scene = demoScene();
    const SceneWorld world = buildSceneWorld(scene, {});
    WorldState state;
    for (const BodySpec& b : world.spec.bodies)
    {
        BodyState body;
        body.pose = b.pose;
        state.bodies.push_back(body);
    }
    for (const JointSpec& j : world.spec.joints)
    {
        JointState joint;
        joint.position = j.position;
        state.joints.push_back(joint);
    }
    const model::RobotData data = world.robotData(0, state);
    // Joint4 and Joint6 at 90 degrees in "home".
    const model::NodeIndex j4 = scene.robots[0].model->findNode("Joint4");
    EXPECT_NEAR(data.q[scene.robots[0].model->node(j4).jointIndex], M_PI / 2, 1e-9);
    // The poses are the model's forward kinematics of the scene's init configuration (mm).
    const model::RobotModel& model = *scene.robots[0].model;
    model::RobotData reference(model);
    reference.basePose = scene.robots[0].globalPose;
    for (const model::ConfigurationSpec& c : scene.robots[0].configurations)
        if (c.name == scene.robots[0].initConfig)
            for (const auto& [name, value] : c.values)
                model::setJointValue(model, reference, model.findNode(name), value);
    model::forwardKinematics(model, reference);
    for (const char* name : {"Base", "Joint3", "TCP", "Index_Joint3"})
    {
        const model::NodeIndex node = model.findNode(name);
        ASSERT_NE(node, model::kNoIndex) << name;
        EXPECT_TRUE(data.globalPose(node).isApprox(reference.globalPose(node), 1e-9))
            << name << "\n" << data.globalPose(node).matrix() << "\n" << reference.globalPose(node).matrix();
    }
}

TEST_P(PhysicsEngineTest, DemoArmHoldsItsConfigurationUnderPositionControl)
{
    const io::SceneSpec scene = demoScene();
    const SceneWorld sceneWorld = buildSceneWorld(scene, {});
    auto world = engine->createWorld(sceneWorld.spec);
    const RobotBodies& arm = sceneWorld.robots[0];
    Eigen::VectorXd q0(static_cast<Eigen::Index>(arm.qJoint.size()));
    for (std::size_t q = 0; q < arm.qJoint.size(); ++q)
        q0[static_cast<Eigen::Index>(q)] = sceneWorld.spec.joints[static_cast<std::size_t>(arm.qJoint[q])].position;
    holdAt(*world, sceneWorld, q0, Eigen::VectorXd::Zero(q0.size()));
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i)
    {
        world->step({1});
        if (i >= 500)
            for (std::size_t q = 0; q < arm.qJoint.size(); ++q)
                worst = std::max(worst, std::abs(world->joint(arm.qJoint[q]).position - q0[static_cast<Eigen::Index>(q)]));
    }
    EXPECT_LT(worst, 1e-3) << "rad, after the first 0.5 s";
    // Gravity really loads the shoulder: Joint2 carries the arm held out horizontally.
    EXPECT_GT(std::abs(world->joint(arm.qJoint[1]).effort), 5.0);
    // The objects stay on the table (z = 750 mm + half height).
    const int ball = world->findBody("Ball");
    EXPECT_NEAR(world->body(ball).pose.translation().z(), 0.78, 2e-3);
}

TEST_P(PhysicsEngineTest, DemoArmTracksTheSceneTrajectory)
{
    // The arm alone: at "ready" the fingers reach the table top and the cup, which would push
    // back against the motors (the hold test keeps the table and the objects).
    io::SceneSpec scene = demoScene();
    scene.manipulationObjects.clear();
    scene.obstacles.clear();
    ASSERT_EQ(scene.trajectories.size(), 1u);
    const io::TrajectorySpec& trajectory = scene.trajectories[0];
    const SceneWorld sceneWorld = buildSceneWorld(scene, {});
    auto world = engine->createWorld(sceneWorld.spec);
    const RobotBodies& arm = sceneWorld.robots[0];
    const model::RobotModel& model = *arm.model;
    const model::NodeSetSpec* set = model.findNodeSet(trajectory.nodeSet);
    ASSERT_NE(set, nullptr);
    // Every joint holds its initial value; the node set's joints follow the trajectory, linear in
    // time between its points over 2 s, with the segment's velocity as feed-forward.
    Eigen::VectorXd target(static_cast<Eigen::Index>(arm.qJoint.size()));
    for (std::size_t q = 0; q < arm.qJoint.size(); ++q)
        target[static_cast<Eigen::Index>(q)] = sceneWorld.spec.joints[static_cast<std::size_t>(arm.qJoint[q])].position;
    const double duration = 2.0;
    const std::size_t segments = trajectory.points.size() - 1;
    double worst = 0.0;
    const long steps = std::lround(duration / sceneWorld.spec.timeStep);
    for (long i = 0; i <= steps + 500; ++i)
    {
        const double t = std::min(1.0, static_cast<double>(i) / static_cast<double>(steps));
        const double s = t * static_cast<double>(segments);
        const std::size_t k = std::min(segments - 1, static_cast<std::size_t>(s));
        const double f = s - static_cast<double>(k);
        Eigen::VectorXd velocity = Eigen::VectorXd::Zero(target.size());
        for (std::size_t n = 0; n < set->nodes.size(); ++n)
        {
            const model::JointIndex q = model.node(set->nodes[n]).jointIndex;
            const Eigen::Index e = static_cast<Eigen::Index>(n);
            target[q] = trajectory.points[k][e] + f * (trajectory.points[k + 1][e] - trajectory.points[k][e]);
            if (i < steps)
                velocity[q] = (trajectory.points[k + 1][e] - trajectory.points[k][e]) * static_cast<double>(segments) / duration;
        }
        holdAt(*world, sceneWorld, target, velocity);
        world->step({1});
        for (std::size_t n = 0; n < set->nodes.size(); ++n)
        {
            const model::JointIndex q = model.node(set->nodes[n]).jointIndex;
            worst = std::max(worst, std::abs(world->joint(arm.qJoint[static_cast<std::size_t>(q)]).position - target[q]));
        }
    }
    EXPECT_LT(worst, 5e-3) << "rad, the largest tracking error along the way";
    for (std::size_t n = 0; n < set->nodes.size(); ++n)
    {
        const model::JointIndex q = model.node(set->nodes[n]).jointIndex;
        EXPECT_NEAR(world->joint(arm.qJoint[static_cast<std::size_t>(q)]).position,
                    trajectory.points.back()[static_cast<Eigen::Index>(n)], 1e-3);
    }
}
