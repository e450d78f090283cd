// `simox render SCENE --trajectory NAME [--ghosts N]` as a user runs it: a picture of the TCP trace
// and ghost poses, different from the scene alone, and its errors.
#include "shared_data.hpp"
#include "render_tool_support.hpp"

#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>

#ifdef SIMOX_TOOL

namespace
{
namespace fs = std::filesystem;
using simox::test::differingPixels;
using simox::test::runRenderTool;

std::string demoScene() { return (simox::test::projectDataDir() / "scenes/demo_scene.xml").string(); }

constexpr const char* kView = " --camera 1200 -1600 1600 -300 0 950 --width 240 --height 180 --backend osg";

} // namespace

TEST(SimoxRenderTrajectory, DrawsTheTraceAndGhostsOfASceneTrajectory)
{
    const simox::test::TempDir dir;
    const fs::path ghosts = dir.path / "ghosts.png", solid = dir.path / "solid.png", plain = dir.path / "plain.png";
    const simox::test::ToolRun run =
        runRenderTool(dir, "render " + demoScene() + " --trajectory HomeToReady --ghosts 3" + kView + " -o " + ghosts.string());
    SKIP_WITHOUT_GL(run);
    ASSERT_EQ(run.status, 0) << run.err;
    const simox::visualization::Image withGhosts = simox::visualization::readPng(ghosts.string());
    EXPECT_EQ(withGhosts.width, 240);
    const double share = simox::visualization::coverage(withGhosts, {1.0f, 1.0f, 1.0f, 1.0f});
    EXPECT_GT(share, 0.02);
    EXPECT_LT(share, 0.9);

    ASSERT_EQ(runRenderTool(dir, "render " + demoScene() + " --trajectory HomeToReady --ghosts 0" + kView + " -o " + solid.string()).status, 0);
    ASSERT_EQ(runRenderTool(dir, "render " + demoScene() + kView + " -o " + plain.string()).status, 0);
    const simox::visualization::Image withoutGhosts = simox::visualization::readPng(solid.string());
    const simox::visualization::Image scene = simox::visualization::readPng(plain.string());
    // Ghosts along the motion change the picture; so does the trace over the scene alone.
    EXPECT_GT(differingPixels(withGhosts, withoutGhosts), 200u);
    EXPECT_GT(differingPixels(withoutGhosts, scene), 20u);
}

TEST(SimoxRenderTrajectory, UnknownTrajectoryOrNoSceneIsAUsageError)
{
    const simox::test::TempDir dir;
    const fs::path png = dir.path / "never.png";
    const simox::test::ToolRun unknown =
        runRenderTool(dir, "render " + demoScene() + " --trajectory Nope -o " + png.string());
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("no trajectory 'Nope'"), std::string::npos) << unknown.err;
    EXPECT_NE(unknown.err.find("HomeToReady"), std::string::npos) << unknown.err;
    const simox::test::ToolRun robot = runRenderTool(
        dir, "render " + (simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string() +
                 " --trajectory HomeToReady -o " + png.string());
    EXPECT_EQ(robot.status, 2);
    EXPECT_NE(robot.err.find("needs a scene file"), std::string::npos) << robot.err;
    const simox::test::ToolRun badCount =
        runRenderTool(dir, "render " + demoScene() + " --trajectory HomeToReady --ghosts -1 -o " + png.string());
    EXPECT_EQ(badCount.status, 2);
    EXPECT_NE(badCount.err.find("--ghosts"), std::string::npos) << badCount.err;
    EXPECT_FALSE(fs::exists(png));
}

#endif
