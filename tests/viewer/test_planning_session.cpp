// The planning panel's logic without the GUI: the demo scene's configurations as states, the
// registry's planners, a plan from "home" to a free goal that is collision-free, its playback and
// its TCP trace; bad requests give a status, not an exception. Needs no display.

#include "planning_session.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>
#include <simox/core/exception.hpp>
#include <simox/planning/path.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{

using simox::viewer::PlanningSession;
using simox::viewer::PlanRequest;
using Code = simox::planning::PlannerStatus::Code;

constexpr double kDegree = M_PI / 180.0;

/// A free goal of the demo arm in the demo scene (as tests/cli/test_plan_command.cpp's).
simox::planning::State freeGoal()
{
    simox::planning::State goal(7);
    goal << -0.8, 0.3, 0, 1.2, 0, 1.0, 0.5;
    return goal;
}

std::string demoScene()
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/scenes/demo_scene.xml";
}

struct DemoScene
{
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(demoScene());
    VirtualRobot::RobotPtr robot = scene->getRobot("DemoArm");
    PlanningSession session{scene, robot, "Arm", simox::plugin::Config{}};
};

TEST(PlanningSession, ListsTheScenesConfigurationsAsStatesOfTheSet)
{
    DemoScene demo;
    EXPECT_EQ(demo.session.configurationNames(), (std::vector<std::string>{"home", "ready"}));
    ASSERT_EQ(demo.session.joints().size(), 7u);
    // data/scenes/demo_scene.xml: ready is -15, 45, 0, 90, 0, 45, 0 degrees.
    const simox::planning::State ready = demo.session.configuration("ready");
    const double expected[] = {-15, 45, 0, 90, 0, 45, 0};
    for (int i = 0; i < 7; ++i)
        EXPECT_NEAR(ready[i], expected[i] * kDegree, 1e-5) << "joint " << i;
    // "ready" holds the open hand's fingertip in the table top (simox plan refuses it too).
    EXPECT_EQ(demo.session.whyInvalid(ready), "is in collision (Index_Joint3 with Table)");
    EXPECT_EQ(demo.session.whyInvalid(demo.session.configuration("home")), "is valid");
    try
    {
        demo.session.configuration("nowhere");
        FAIL() << "an unknown configuration was accepted";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("home, ready"), std::string::npos) << e.what();
    }
}

TEST(PlanningSession, ListsThePlannersOfTheRegistry)
{
    DemoScene demo;
    const std::vector<std::string> planners = demo.session.planners();
    for (const char* name : {"rrt", "birrt"})
        EXPECT_NE(std::find(planners.begin(), planners.end(), name), planners.end()) << name;
    EXPECT_TRUE(std::is_sorted(planners.begin(), planners.end()));
}

TEST(PlanningSession, PlansACollisionFreePathAndPlaysItBack)
{
    DemoScene demo;
    PlanRequest request;
    request.planner = "birrt";
    request.start = demo.session.configuration("home");
    request.goal = freeGoal();
    request.timeLimitSeconds = 20.0;
    request.seed = 3;
    const simox::viewer::PlanOutcome outcome = demo.session.plan(request);
    ASSERT_TRUE(outcome.solved()) << outcome.status.toString();
    EXPECT_NE(outcome.summary("birrt").find("exact solution"), std::string::npos)
        << outcome.summary("birrt");
    ASSERT_GE(outcome.path.size(), 2u);
    EXPECT_TRUE(outcome.path.front().isApprox(request.start));
    EXPECT_TRUE(outcome.path.back().isApprox(request.goal));
    EXPECT_NEAR(outcome.length, simox::planning::pathLength(demo.session.space(), outcome.path),
                1e-12);
    EXPECT_GE(outcome.length, demo.session.space().distance(request.start, request.goal) - 1e-9);
    EXPECT_EQ(demo.session.path().size(), outcome.path.size());

    // Playback: the ends, and every state between them valid.
    EXPECT_TRUE(demo.session.stateAt(0.0).isApprox(request.start));
    EXPECT_TRUE(demo.session.stateAt(1.0).isApprox(request.goal));
    EXPECT_TRUE(demo.session.stateAt(7.0).isApprox(request.goal)); // clamped
    for (int k = 0; k <= 50; ++k)
        EXPECT_EQ(demo.session.whyInvalid(demo.session.stateAt(k / 50.0)), "is valid") << "t " << k;

    // apply() moves the robot as the sliders do.
    const simox::planning::State middle = demo.session.stateAt(0.5);
    demo.session.apply(middle);
    EXPECT_TRUE(demo.session.currentState().isApprox(middle, 1e-5));

    simox::visualization::DrawList list;
    demo.session.drawPath(list);
    ASSERT_EQ(list.lines.size(), 1u);
    EXPECT_GE(list.lines.front().points.size(), outcome.path.size());
    EXPECT_EQ(list.points.size(), outcome.path.size());
}

TEST(PlanningSession, BadRequestsGiveAStatusNotAnException)
{
    DemoScene demo;
    PlanRequest request;
    request.start = demo.session.configuration("home");
    request.goal = request.start;
    request.goal[1] = 100.0; // far outside the limits
    EXPECT_EQ(demo.session.plan(request).status.code, Code::InvalidGoal);
    EXPECT_NE(demo.session.plan(request).status.message.find("out of the joint limits"),
              std::string::npos);

    request.goal = freeGoal();
    request.planner = "no-such-planner";
    const simox::viewer::PlanOutcome unknown = demo.session.plan(request);
    EXPECT_EQ(unknown.status.code, Code::Error);
    EXPECT_NE(unknown.status.message.find("no-such-planner"), std::string::npos)
        << unknown.status.message;
    EXPECT_TRUE(demo.session.path().empty());
    EXPECT_THROW(demo.session.stateAt(0.5), simox::Exception);

    request.planner = "birrt";
    request.timeLimitSeconds = 0.0;
    EXPECT_EQ(demo.session.plan(request).status.code, Code::InvalidRequest);
    request.start = simox::planning::State::Zero(3);
    request.timeLimitSeconds = 1.0;
    EXPECT_EQ(demo.session.plan(request).status.code, Code::InvalidStart);
}

TEST(PlanningSession, ARobotFileIsPlannedOnItsOwn)
{
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(
        std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml");
    PlanningSession session(nullptr, robot, "Arm", simox::plugin::Config{});
    EXPECT_TRUE(session.configurationNames().empty());
    PlanRequest request;
    request.start = session.currentState();
    request.goal = request.start;
    request.goal[0] += 0.5;
    request.timeLimitSeconds = 10.0;
    ASSERT_EQ(session.whyInvalid(request.goal), "is valid");
    const simox::viewer::PlanOutcome outcome = session.plan(request);
    ASSERT_TRUE(outcome.solved()) << outcome.status.toString();
    EXPECT_TRUE(session.stateAt(1.0).isApprox(request.goal));
}

TEST(PlanningSession, RefusesAnUnknownSet)
{
    DemoScene demo;
    EXPECT_THROW(PlanningSession(demo.scene, demo.robot, "NoSuchSet", simox::plugin::Config{}),
                 simox::Exception);
}

} // namespace
