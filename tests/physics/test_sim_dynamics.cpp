// SimDynamics' classes over the engines: the demo scene's robot held where it is, a ball dropped
// onto the floor, the facade's refusals.
#include "physics_test_support.hpp"

#include <SimDynamics/DynamicsWorld.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <cmath>

class SimDynamicsTest : public ::testing::TestWithParam<std::string>
{
  protected:
    void SetUp() override
    {
        if (!simox::test::createEngine(GetParam()))
            GTEST_SKIP() << "physics plugin '" << GetParam() << "' was not built";
        world = SimDynamics::DynamicsWorld::Init(GetParam());
    }
    SimDynamics::DynamicsWorldPtr world;
};

TEST_P(SimDynamicsTest, HoldsTheDemoArmAndDropsTheBall)
{
    EXPECT_EQ(world->getEngineName(), GetParam());
    const VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(simox::test::demoScenePath().string());
    const VirtualRobot::RobotPtr robot = scene->getRobot("DemoArm");
    ASSERT_TRUE(robot);
    world->createFloorPlane();
    SimDynamics::DynamicsRobotPtr arm = world->CreateDynamicsRobot(robot);
    world->addRobot(arm);
    // The ball alone (no table): it falls from 780 mm onto the floor and rests on its radius.
    VirtualRobot::ManipulationObjectPtr ball;
    for (const auto& o : scene->getManipulationObjects())
        if (o->getName() == "Ball")
            ball = o;
    ASSERT_TRUE(ball);
    SimDynamics::DynamicsObjectPtr dynBall = world->CreateDynamicsObject(ball);
    world->addObject(dynBall);
    EXPECT_EQ(dynBall->getSimType(), VirtualRobot::SceneObject::Physics::eDynamic);

    const float joint4 = arm->getJointAngle("Joint4");
    EXPECT_NEAR(joint4, M_PI / 2, 1e-6);
    arm->actuateAllAtCurrentValues();
    world->stepSimulation(1.5f);
    EXPECT_NEAR(world->getTime(), 1.5, 1e-9);
    EXPECT_NEAR(arm->getJointAngle("Joint4"), joint4, 1e-3);
    EXPECT_NEAR(arm->getJointAngle("Joint2"), 0.0, 1e-3);
    EXPECT_NEAR(dynBall->getSimulatedPose()(2, 3), 30.0f, 1.0f) << "mm: the ball's radius";
    // The hand's pose follows the simulation and the robot is synced to it.
    const Eigen::Matrix4f tcp = arm->getNodePose("TCP");
    arm->syncRobot();
    EXPECT_TRUE(robot->getRobotNode("TCP")->getGlobalPose().isApprox(tcp, 1e-4f));

    // Position control moves Joint1 to 0.3 rad.
    arm->actuateNode("Joint1", 0.3f);
    world->stepSimulation(1.0f);
    EXPECT_NEAR(arm->getJointAngle("Joint1"), 0.3f, 1e-3f);

    EXPECT_THROW(arm->getJointAngle("NoSuchNode"), VirtualRobot::VirtualRobotException);
    EXPECT_THROW(world->addRobot(world->CreateDynamicsRobot(robot)), VirtualRobot::VirtualRobotException)
        << "robots join before the first step";
    EXPECT_THROW(world->stepSimulation(-1.0f), VirtualRobot::VirtualRobotException);
}

INSTANTIATE_TEST_SUITE_P(Engines, SimDynamicsTest, ::testing::Values("bullet", "ode"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
