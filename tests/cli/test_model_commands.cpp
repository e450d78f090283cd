// `simox info`, `simox fk` and `simox demo`: JSON keys, values against hand-computed ones,
// and errors as `FILE:LINE: message` with exit status 2.
#include "shared_data.hpp"
#include "tool_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using nlohmann::json;
using simox::test::ToolRun;
using simox::test::readWholeFile;

fs::path scratch()
{
    const fs::path dir = fs::temp_directory_path() / ("simox-model-commands-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

ToolRun simox(const std::string& arguments)
{
    return simox::test::runCommand(std::string(SIMOX_TOOL) + " " + arguments, scratch());
}

std::string demoArm() { return (simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string(); }

TEST(SimoxInfo, RobotJsonHasTheAgreedKeys)
{
    const ToolRun run = simox("info " + demoArm() + " --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j.at("kind"), "robot");
    EXPECT_EQ(j.at("type"), "DemoArm");
    EXPECT_EQ(j.at("name"), "DemoArm");
    // Counts from tests/data/demo_expected.json (derived by hand from the files).
    const json expected = json::parse(readWholeFile(simox::test::testDataDir() / "demo_expected.json"))
                              .at("structure")
                              .at("data/robots/demo_arm/demo_arm.xml");
    EXPECT_EQ(j.at("nodes"), expected.at("nodes"));
    EXPECT_EQ(j.at("joints"), expected.at("joints"));
    std::vector<std::string> sets;
    for (const auto& [name, nodes] : expected.at("node_sets").items())
        sets.push_back(name);
    std::vector<std::string> got = j.at("node_sets").get<std::vector<std::string>>();
    std::sort(got.begin(), got.end());
    std::sort(sets.begin(), sets.end());
    EXPECT_EQ(got, sets);
    EXPECT_EQ(j.at("end_effectors"), json::array({"Hand"}));
}

TEST(SimoxInfo, SceneObjectAndObstacle)
{
    const fs::path data = simox::test::projectDataDir();
    ToolRun run = simox("info " + (data / "scenes/demo_scene.xml").string() + " --json");
    ASSERT_EQ(run.status, 0) << run.err;
    json j = json::parse(run.out);
    EXPECT_EQ(j.at("kind"), "scene");
    EXPECT_EQ(j.at("name"), "DemoScene");
    EXPECT_EQ(j.at("robots").size(), 1u);
    EXPECT_EQ(j.at("obstacles").size(), 1u);
    EXPECT_EQ(j.at("manipulation_objects").size(), 3u);

    run = simox("info " + (data / "objects/cup.xml").string() + " --json");
    ASSERT_EQ(run.status, 0) << run.err;
    j = json::parse(run.out);
    EXPECT_EQ(j.at("kind"), "object");
    ASSERT_EQ(j.at("grasp_sets").size(), 1u);
    EXPECT_EQ(j.at("grasp_sets")[0].at("grasps"), 3);

    run = simox("info " + (data / "objects/table.xml").string() + " --json");
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(json::parse(run.out).at("kind"), "obstacle");
}

TEST(SimoxInfo, TextOutputNamesJointsAndLimits)
{
    const ToolRun run = simox("info " + demoArm());
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("robot 'DemoArm'"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("joint Joint1 (revolute)"), std::string::npos) << run.out;
}

TEST(SimoxInfo, SharedArmarIII)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    const ToolRun run =
        simox("info " + simox::test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string() + " --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j.at("type"), "Armar3"); // <Robot Type="Armar3"> in the file
    const auto sets = j.at("node_sets").get<std::vector<std::string>>();
    EXPECT_NE(std::find(sets.begin(), sets.end(), "TorsoRightArm"), sets.end());
}

// TCP of the demo arm at "home" (J4 = J6 = 90 deg), computed by hand in tests/data/demo_expected.json.
TEST(SimoxFk, PosesAfterSettingJointsMatchHandComputedValues)
{
    const ToolRun run = simox("fk " + demoArm() + " --set Joint4=1.5707963268 --set Joint6=1.5707963268 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    bool found = false;
    for (const json& node : j.at("nodes"))
    {
        ASSERT_EQ(node.at("pose").size(), 16u);
        if (node.at("name") != "TCP")
            continue;
        found = true;
        const auto p = node.at("pose").get<std::vector<double>>();
        EXPECT_NEAR(p[3], 400.0, 1e-3);
        EXPECT_NEAR(p[7], 0.0, 1e-3);
        EXPECT_NEAR(p[11], 504.0, 1e-3);
        EXPECT_NEAR(p[0], -1.0, 1e-6); // R = diag(-1, 1, -1)
        EXPECT_NEAR(p[5], 1.0, 1e-6);
        EXPECT_NEAR(p[10], -1.0, 1e-6);
        EXPECT_EQ(p[12], 0.0);
        EXPECT_EQ(p[15], 1.0);
    }
    EXPECT_TRUE(found);
}

TEST(SimoxFk, ValuesAreClampedToTheLimits)
{
    // Joint2 is limited to 120 deg: 150 deg clamps (demo_expected.json "clamp_Joint2_150").
    const ToolRun run = simox("fk " + demoArm() + " --set Joint2=2.617993878 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json report = json::parse(run.out); // a named object: a temporary would die before the loop
    for (const json& node : report.at("nodes"))
    {
        if (node.at("name") == "Joint2")
        {
            EXPECT_NEAR(node.at("joint_value").get<double>(), 2.0943951024, 1e-9);
        }
        if (node.at("name") == "TCP")
        {
            const auto p = node.at("pose").get<std::vector<double>>();
            EXPECT_NEAR(p[3], 897.2023, 1e-3);
            EXPECT_NEAR(p[11], -178.0, 1e-3);
        }
    }
}

TEST(SimoxFk, UnknownNodeAndBadValueAreUsageErrors)
{
    ToolRun run = simox("fk " + demoArm() + " --set Nope=1");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("no node 'Nope'"), std::string::npos) << run.err;
    run = simox("fk " + demoArm() + " --set Joint1=abc");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("expected a number, got"), std::string::npos) << run.err;
}

TEST(SimoxModelCommands, FileErrorsReadFileLineMessage)
{
    const fs::path bad = scratch() / "bad_robot.xml";
    std::ofstream(bad) << "<Robot Type='T' RootNode='root'>\n<RobotNode name='root'>\n<Child name='ghost'/>\n"
                          "</RobotNode>\n</Robot>\n";
    for (const char* command : {"info", "fk"})
    {
        const ToolRun run = simox(std::string(command) + " " + bad.string());
        EXPECT_EQ(run.status, 2) << command;
        EXPECT_EQ(run.err.rfind(bad.string() + ":3: ", 0), 0u) << command << ": " << run.err;
        EXPECT_TRUE(run.out.empty()) << command;
    }
    const ToolRun missing = simox("info /nonexistent/file.xml");
    EXPECT_EQ(missing.status, 2);
    EXPECT_NE(missing.err.find("/nonexistent/file.xml"), std::string::npos) << missing.err;
}

TEST(SimoxDemo, PrintsTheSceneAndTheTcpAtItsConfigurations)
{
    const ToolRun run = simox("demo --summary-only --scene " +
                              (simox::test::projectDataDir() / "scenes/demo_scene.xml").string());
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("scene 'DemoScene'"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("configuration 'home'"), std::string::npos) << run.out;
    // Home in the scene: TCP at (-50, 0, 1254) (demo_expected.json, robot on the table).
    EXPECT_NE(run.out.find("x    -50.00  y      0.00  z   1254.00"), std::string::npos) << run.out;
}

} // namespace
