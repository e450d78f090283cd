// simox simulate, run as a user runs it: the demo scene on each engine (JSON keys, the objects on
// the table, the trajectory followed), frames, bad input (exit 2, nothing written).
#include "physics_test_support.hpp"
#include "skip_policy.hpp"
#include "temp_dir.hpp"
#include "tool_run.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{

std::string tool() { return std::string(SIMOX_TOOL); }

} // namespace

class SimulateCommand : public PhysicsEngineTest
{
};

TEST_P(SimulateCommand, DemoArmFollowsTheSceneTrajectory)
{
    // The demo scene without its table and objects: at "ready" the fingers reach the table top and
    // the cup, which stop the hand (DemoSceneHoldsTheObjectsOnTheTable keeps them).
    simox::test::TempDir dir;
    std::string xml = simox::test::readWholeFile(simox::test::demoScenePath());
    const std::size_t from = xml.find("    <Obstacle name=\"Table\">");
    const std::size_t to = xml.find("    <!-- home to ready");
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    xml.erase(from, to - from);
    const std::string relative = "<File path=\"relative\">../robots/";
    xml.replace(xml.find(relative), relative.size(),
                "<File>" + (simox::test::demoScenePath().parent_path().parent_path() / "robots").string() + "/");
    const std::string scene = dir.write("arm.xml", xml);
    const simox::test::ToolRun run = simox::test::runCommand(
        tool() + " simulate " + scene + " --backend " + GetParam() + " --trajectory HomeToReady --json", dir.path);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.err.find("simulate: "), std::string::npos) << "progress on stderr";
    const nlohmann::json out = nlohmann::json::parse(run.out);
    EXPECT_EQ(out["engine"], GetParam());
    // The trajectory takes 0.92 s at half Joint2's 98 deg/s (45 deg), then 0.5 s of holding.
    EXPECT_GT(out["simulated_s"].get<double>(), 1.0);
    EXPECT_GT(out["wall_s"].get<double>(), 0.0);
    EXPECT_NEAR(out["joints"]["Joint1"]["value"].get<double>(), -0.261799, 1e-3);
    EXPECT_NEAR(out["joints"]["Joint2"]["value"].get<double>(), 0.785398, 1e-3);
    EXPECT_NEAR(out["joints"]["Joint6"]["value"].get<double>(), 0.785398, 1e-3);
    EXPECT_LT(out["joints"]["Joint2"]["tracking_error"].get<double>(), 1e-2);
    EXPECT_GT(out["joints"]["Joint2"]["tracking_error"].get<double>(), 0.0);
    const nlohmann::json& pose = out["bodies"]["DemoArm/Joint1"]["pose"];
    ASSERT_EQ(pose.size(), 16u);
    EXPECT_NEAR(pose[11].get<double>(), 750.0 + 150.0, 1e-3) << "mm: Joint1 150 mm above the base";
    EXPECT_DOUBLE_EQ(pose[15].get<double>(), 1.0);
}

TEST_P(SimulateCommand, DemoSceneHoldsTheObjectsOnTheTable)
{
    simox::test::TempDir dir;
    const simox::test::ToolRun run = simox::test::runCommand(
        tool() + " simulate " + simox::test::demoScenePath().string() + " --backend " + GetParam() +
            " --seconds 0.5 --json",
        dir.path);
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json out = nlohmann::json::parse(run.out);
    EXPECT_NEAR(out["simulated_s"].get<double>(), 0.5, 1e-9);
    // The ball stays on the table: pose row-major in mm, z = 750 + 30.
    const nlohmann::json& pose = out["bodies"]["Ball"]["pose"];
    ASSERT_EQ(pose.size(), 16u);
    EXPECT_NEAR(pose[11].get<double>(), 780.0, 2.0);
    EXPECT_NEAR(out["joints"]["Joint4"]["value"].get<double>(), M_PI / 2, 1e-3);
}

TEST_P(SimulateCommand, FramesArePicturesAtTheAskedRate)
{
    // 0.2 s at 10 frames per second: the frames at 0, 0.1 and 0.2 s, each a PNG of the view.
    if (!simox::test::pluginBuilt("visualization", "osg"))
        SIMOX_SKIP_OR_FAIL("the visualization plugin 'osg' is not built (simulate --frames renders with it)");
    simox::test::TempDir dir;
    const std::filesystem::path frames = dir.path / "frames";
    const simox::test::ToolRun run = simox::test::runCommand(
        tool() + " simulate " + simox::test::demoScenePath().string() + " --backend " + GetParam() +
            " --seconds 0.2 --frames " + frames.string() + " --fps 10",
        dir.path);
    if (run.status != 0 && run.err.find("no offscreen OpenGL context") != std::string::npos)
        GTEST_SKIP() << run.err;
    ASSERT_EQ(run.status, 0) << run.err;
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(frames))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    ASSERT_EQ(names, (std::vector<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
    for (const std::string& name : names)
    {
        const std::string png = simox::test::readWholeFile(frames / name);
        ASSERT_GT(png.size(), 1000u) << name;
        EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << name;
    }
}

TEST_P(SimulateCommand, BadInputExitsWithStatus2AndWritesNothing)
{
    simox::test::TempDir dir;
    const std::string scene = dir.write("bad.xml", R"(<Scene name="S">
  <ManipulationObject name="Brick">
    <Visualization><Primitives><Box width="100" height="100" depth="100"/></Primitives><UseAsCollisionModel/></Visualization>
    <Physics>
      <Mass value="0" units="kg"/>
      <SimulationType value="Dynamic"/>
    </Physics>
  </ManipulationObject>
</Scene>)");
    const std::filesystem::path frames = dir.path / "frames";
    simox::test::ToolRun run = simox::test::runCommand(
        tool() + " simulate " + scene + " --backend " + GetParam() + " --frames " + frames.string(), dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("bad.xml:2: body 'Brick': expected a mass > 0 kg for a dynamic body, got 0 kg"),
              std::string::npos)
        << run.err;
    EXPECT_FALSE(std::filesystem::exists(frames));
    run = simox::test::runCommand(tool() + " simulate " + simox::test::demoScenePath().string() + " --backend " +
                                      GetParam() + " --step-ms 0",
                                  dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("expected a time step > 0 s, got 0 s"), std::string::npos) << run.err;
    run = simox::test::runCommand(tool() + " simulate " + simox::test::demoScenePath().string() +
                                      " --backend nosuchengine",
                                  dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("unknown physics backend \"nosuchengine\""), std::string::npos) << run.err;
}

INSTANTIATE_TEST_SUITE_P(Engines, SimulateCommand, ::testing::Values("bullet", "ode"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
