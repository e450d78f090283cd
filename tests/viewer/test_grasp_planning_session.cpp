// The grasp-planning panel's logic without the GUI: the demo hand (data/robots/demo_arm/
// demo_hand.xml, end effector "Hand") plans grasps of the project's ball; every planned grasp is
// force closure with a quality > 0, a seed gives the same grasps, showing a grasp puts the TCP at
// the grasp and the fingers at its values, its contacts are drawn with friction cones; bad
// settings give an error, not an exception. Needs no display.

#include "grasp_planning_session.hpp"

#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/core/exception.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>

#include <gtest/gtest.h>

#include <string>

namespace
{

using simox::viewer::GraspPlanningSession;
using simox::viewer::GraspPlanSettings;

std::string dataFile(const std::string& relative)
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/" + relative;
}

struct HandAndBall
{
    VirtualRobot::RobotPtr hand = VirtualRobot::RobotIO::loadRobot(
        dataFile("robots/demo_arm/demo_hand.xml"), VirtualRobot::RobotIO::eCollisionModel);
    VirtualRobot::ManipulationObjectPtr ball =
        VirtualRobot::ObjectIO::loadManipulationObject(dataFile("objects/ball.xml"));
};

GraspPlanSettings settings(std::size_t count, std::uint64_t seed)
{
    GraspPlanSettings s;
    s.count = count;
    s.seed = seed;
    s.timeLimitSeconds = 60.0; // not reached: the grasps are found in well under a second
    s.preshape = "Open";
    return s;
}

} // namespace

TEST(GraspPlanningSession, RefusesAnUnknownEndEffectorAnObjectWithoutGeometryAndAnUnknownMeasure)
{
    HandAndBall d;
    try
    {
        GraspPlanningSession session(d.hand, "Paw", d.ball, simox::plugin::Config{});
        FAIL() << "an unknown end effector was accepted";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("'Hand'"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'Paw'"), std::string::npos) << e.what();
    }
    const auto bare = std::make_shared<VirtualRobot::ManipulationObject>("Bare");
    EXPECT_THROW(GraspPlanningSession(d.hand, "Hand", bare, simox::plugin::Config{}),
                 simox::Exception);
    simox::plugin::Config config;
    config.mergeText("[grasp-quality]\nbackend = \"no-such-measure\"\n", "test");
    try
    {
        GraspPlanningSession session(d.hand, "Hand", d.ball, config);
        FAIL() << "an unknown measure was accepted";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("wrench-space"), std::string::npos) << e.what();
    }
}

TEST(GraspPlanningSession, BadSettingsGiveAnErrorAndPlanNothing)
{
    HandAndBall d;
    GraspPlanningSession session(d.hand, "Hand", d.ball, simox::plugin::Config{});
    EXPECT_EQ(session.preshapes(), (std::vector<std::string>{"Open", "Grasp"}));
    EXPECT_EQ(session.qualityMeasure(), "wrench-space");
    EXPECT_DOUBLE_EQ(session.mu(), 0.35);
    GraspPlanSettings s = settings(0, 0);
    auto outcome = session.plan(s, d.hand->data());
    EXPECT_FALSE(outcome.ran);
    EXPECT_EQ(outcome.summary(), "grasp planning: expected a grasp count > 0, got 0");
    s = settings(1, 0);
    s.timeLimitSeconds = 0.0;
    EXPECT_FALSE(session.plan(s, d.hand->data()).ran);
    s = settings(1, 0);
    s.threads = 0;
    EXPECT_FALSE(session.plan(s, d.hand->data()).ran);
    s = settings(1, 0);
    s.preshape = "Fist";
    outcome = session.plan(s, d.hand->data());
    EXPECT_FALSE(outcome.ran);
    EXPECT_NE(outcome.error.find("'Open', 'Grasp'"), std::string::npos) << outcome.error;
    EXPECT_TRUE(session.grasps().empty());
    EXPECT_THROW(session.showGrasp(0), simox::Exception);
    EXPECT_THROW(session.describe(0), simox::Exception);
}

TEST(GraspPlanningSession, PlansForceClosureGraspsShowsThemAndASeedRepeatsThem)
{
    HandAndBall d;
    GraspPlanningSession session(d.hand, "Hand", d.ball, simox::plugin::Config{});
    const auto outcome = session.plan(settings(3, 4), d.hand->data());
    ASSERT_TRUE(outcome.ran) << outcome.error;
    ASSERT_EQ(session.grasps().size(), 3u) << outcome.summary();
    EXPECT_EQ(outcome.stats.valid, 3u);
    EXPECT_FALSE(outcome.cancelled);
    EXPECT_EQ(outcome.summary().rfind("3 of 3 grasps in ", 0), 0u) << outcome.summary();
    for (const simox::grasping::Grasp& g : session.grasps())
    {
        EXPECT_TRUE(g.forceClosure) << g.name;
        EXPECT_GT(g.quality, 0.0) << g.name;
        EXPECT_GE(g.contacts.size(), 2u) << g.name;
    }
    // The same seed: the same grasps.
    const std::vector<simox::grasping::Grasp> first = session.grasps();
    ASSERT_TRUE(session.plan(settings(3, 4), d.hand->data()).ran);
    ASSERT_EQ(session.grasps().size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_TRUE(session.grasps()[i].objectInTcp.isApprox(first[i].objectInTcp, 1e-12)) << i;
        EXPECT_EQ(session.grasps()[i].quality, first[i].quality) << i;
    }

    // Showing grasp 1: the TCP where the grasp puts it, the fingers at the grasp's values.
    const simox::grasping::Grasp& g = session.grasps()[1];
    session.showGrasp(1);
    const simox::Pose objectPose = simox::math::fromMatrix4f(d.ball->getGlobalPose());
    const simox::Pose tcp = simox::math::fromMatrix4f(
        d.hand->getEndEffector("Hand")->getTcp()->getGlobalPose());
    EXPECT_LT((tcp.translation() - g.tcpPose(objectPose).translation()).norm(), 1e-3);
    EXPECT_TRUE(tcp.linear().isApprox(g.tcpPose(objectPose).linear(), 1e-5));
    ASSERT_FALSE(g.configuration.empty());
    for (const auto& [name, value] : g.configuration)
        EXPECT_NEAR(d.hand->getRobotNode(name)->getJointValue(), value, 1e-6) << name;
    const std::string line = session.describe(1);
    EXPECT_EQ(line.rfind(g.name + " (2 of 3): quality ", 0), 0u) << line;
    EXPECT_NE(line.find(", force closure, "), std::string::npos) << line;

    // Its contacts: a sphere each, and a cone (side lines and rim) each beside the approach line.
    simox::visualization::DrawList list;
    session.drawGrasp(1, list);
    EXPECT_EQ(list.points.size(), g.contacts.size());
    EXPECT_EQ(list.lines.size(), 3 * g.contacts.size());
    const Eigen::Vector3d firstPoint = objectPose * g.contacts[0].position;
    EXPECT_LT((list.points[0].position - firstPoint).norm(), 1e-3);
}

TEST(GraspPlanningSession, ACancelledPlanStopsAtOnce)
{
    HandAndBall d;
    GraspPlanningSession session(d.hand, "Hand", d.ball, simox::plugin::Config{});
    std::atomic<bool> cancel{true};
    const auto outcome = session.plan(settings(50, 0), d.hand->data(), &cancel);
    ASSERT_TRUE(outcome.ran);
    EXPECT_TRUE(outcome.cancelled);
    EXPECT_LT(session.grasps().size(), 50u);
    EXPECT_NE(outcome.summary().find(", stopped)"), std::string::npos) << outcome.summary();
}
