// The reachability panel's logic without the GUI (ReachabilitySession), on the planar two-link
// arm of tests/data/workspace (TCP on the annulus 100 <= r <= 500 mm in z = 0, orientation
// Rz(q1 + q2)): a map built on two threads answers for the arm's own FK and not beyond its
// reach, a saved map loads back cell for cell, a map of another robot is refused naming the file,
// bad settings give an outcome with the error, a cancelled build keeps fewer samples, and the
// voxels and a cut are drawn. Needs no display.

#include "reachability_session.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/core/exception.hpp>
#include <simox/workspace/workspace_file.hpp>

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>

namespace
{

namespace fs = std::filesystem;
using simox::viewer::ReachabilitySession;
using simox::viewer::ReachBuildSettings;

VirtualRobot::RobotPtr planarArm()
{
    return VirtualRobot::RobotIO::loadRobot(std::string(SIMOX_TEST_DATA_DIR) + "/workspace/planar_arm.xml",
                                            VirtualRobot::RobotIO::eStructure);
}

ReachBuildSettings armSettings()
{
    ReachBuildSettings s;
    s.nodeSet = "Arm";
    s.samples = 200000;
    s.threads = 2;
    s.seed = 3;
    return s;
}

fs::path scratch(const std::string& name)
{
    const fs::path d = fs::temp_directory_path() / ("simox-reach-session-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / name;
}

} // namespace

TEST(ReachabilitySession, BuildsAMapThatAnswersForTheArmsOwnPoses)
{
    ReachabilitySession session(planarArm());
    EXPECT_EQ(session.chainSets(), std::vector<std::string>{"Arm"}); // "Backwards" is not a chain
    EXPECT_FALSE(session.hasMap());
    EXPECT_THROW(session.queryTcp(), simox::Exception);

    std::atomic<std::uint64_t> lastDone{0}, calls{0};
    const auto outcome = session.build(armSettings(), nullptr,
                                       [&](const simox::workspace::FillProgress& p)
                                       {
                                           lastDone = p.samplesDone;
                                           ++calls;
                                       });
    ASSERT_TRUE(outcome.ran) << outcome.error;
    EXPECT_FALSE(outcome.cancelled);
    EXPECT_EQ(outcome.posesAdded, 200000u);
    EXPECT_GT(calls.load(), 0u);
    EXPECT_EQ(lastDone.load(), 200000u);
    ASSERT_TRUE(session.hasMap());
    EXPECT_EQ(session.map().info().base, "Base"); // the set's kinematic root
    EXPECT_EQ(outcome.filledCells, session.map().filledCells());
    EXPECT_NE(outcome.summary().find("200000 poses"), std::string::npos) << outcome.summary();

    // The arm at q = (0.3, 0.9): TCP at (300 cos 0.3 + 200 cos 1.2, 300 sin 0.3 + 200 sin 1.2, 0).
    const VirtualRobot::RobotPtr& robot = session.robot();
    robot->setJointValue(robot->getRobotNode("Joint1"), 0.3f);
    robot->setJointValue(robot->getRobotNode("Joint2"), 0.9f);
    const auto yes = session.queryTcp();
    EXPECT_TRUE(yes.inGrid);
    EXPECT_TRUE(yes.reachable()) << yes.summary();
    EXPECT_NEAR(yes.tcpInBase.translation().x(), 300 * std::cos(0.3) + 200 * std::cos(1.2), 1e-3);
    EXPECT_NE(yes.summary().find("reachable, entry"), std::string::npos) << yes.summary();
    // A copy of the robot's data answers as the robot does; 600 mm out (beyond the reach) and
    // 50 mm from the shoulder (the annulus's hole) nothing is reachable.
    const simox::model::RobotData copy = robot->data();
    EXPECT_EQ(session.queryTcp(&copy).entry, yes.entry);
    for (const double x : {600.0, 50.0})
    {
        simox::Pose p = simox::Pose::Identity();
        p.translation() = Eigen::Vector3d(x, 0, 0);
        EXPECT_FALSE(session.map().isReachable(p)) << x;
    }

    // Drawn as voxels (a ring of cells at z ~ 0) and as the cut through z = 0.
    simox::visualization::DrawList voxels, cut;
    session.draw(voxels);
    ASSERT_EQ(voxels.meshes.size(), 1u);
    const Eigen::AlignedBox3d box = simox::visualization::bounds(voxels);
    EXPECT_GT(box.max().x(), 450.0);
    EXPECT_LT(box.min().x(), -450.0);
    simox::viewer::ReachDrawSettings z0;
    z0.cutAxis = 'z';
    z0.cutAt = 0.0;
    session.draw(cut, z0);
    ASSERT_EQ(cut.meshes.size(), 1u);
    EXPECT_NEAR(simox::visualization::bounds(cut).max().z(), 0.0, 1e-3);
    z0.cutAt = 5000.0;
    simox::visualization::DrawList outside;
    EXPECT_THROW(session.draw(outside, z0), simox::Exception);
}

TEST(ReachabilitySession, SavedMapLoadsBackAndOtherRobotsAreRefused)
{
    ReachabilitySession session(planarArm());
    ASSERT_TRUE(session.build(armSettings()).ran);
    const std::string file = scratch("arm.bin").string();
    session.save(file);
    ReachabilitySession loaded(planarArm());
    loaded.load(file);
    EXPECT_TRUE(loaded.map().sameEntries(session.map()));
    EXPECT_EQ(loaded.queryTcp().entry, session.queryTcp().entry);
    EXPECT_NE(loaded.describeMap().find("Arm, "), std::string::npos) << loaded.describeMap();

    // The demo arm cannot use the planar arm's map: refused, naming the file, no map adopted.
    ReachabilitySession demo(VirtualRobot::RobotIO::loadRobot(
        std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml", VirtualRobot::RobotIO::eStructure));
    try
    {
        demo.load(file);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("robot type 'PlanarArm'"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(demo.hasMap());
    EXPECT_THROW(demo.load(scratch("missing.bin").string()), simox::Exception);
    EXPECT_THROW(demo.save(scratch("none.bin").string()), simox::Exception);
    EXPECT_FALSE(fs::exists(scratch("none.bin")));
}

TEST(ReachabilitySession, BadSettingsAndCancelGiveOutcomes)
{
    ReachabilitySession session(planarArm());
    auto bad = armSettings();
    bad.stepMm = 0;
    EXPECT_FALSE(session.build(bad).ran);
    bad = armSettings();
    bad.threads = 0;
    EXPECT_NE(session.build(bad).error.find("thread"), std::string::npos);
    bad = armSettings();
    bad.nodeSet = "Backwards";
    const auto notAChain = session.build(bad);
    EXPECT_FALSE(notAChain.ran);
    EXPECT_NE(notAChain.error.find("not a kinematic chain"), std::string::npos) << notAChain.error;
    EXPECT_NE(notAChain.summary().find("Cannot build the map"), std::string::npos);
    EXPECT_FALSE(session.hasMap());

    // Cancelled before it starts: the fill stops at once, keeping what it had (nothing).
    const std::atomic<bool> cancel{true};
    const auto stopped = session.build(armSettings(), &cancel);
    ASSERT_TRUE(stopped.ran) << stopped.error;
    EXPECT_TRUE(stopped.cancelled);
    EXPECT_LT(stopped.posesAdded, 200000u);
    EXPECT_NE(stopped.summary().find("(stopped)"), std::string::npos);
}
