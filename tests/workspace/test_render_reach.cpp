// `simox render ROBOT --reach MAP.bin` as a user runs it (issue 15's pictures): a small map of
// the demo arm built with `simox reach build`, drawn as voxels and as a cut, and the base-placement
// heat map of the cup's grasps: each picture has many more heat-coloured pixels than the robot
// alone from the same camera. Bad input (a missing map, a map of another robot type, a cut
// outside the map) exits 2 naming the file and writes no picture. The cut is drawn by both
// visualization plugins (osg and, when built, coin).
#include "shared_data.hpp"
#include "skip_policy.hpp"
#include "temp_dir.hpp"
#include "tool_run.hpp"

#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

namespace
{

namespace fs = std::filesystem;
using simox::test::ToolRun;

ToolRun runTool(const simox::test::TempDir& dir, const std::string& arguments)
{
    return simox::test::runCommand("env -u DISPLAY " + std::string(SIMOX_TOOL) + " " + arguments, dir.path);
}

std::string demoArm() { return (simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string(); }
std::string cup() { return (simox::test::projectDataDir() / "objects/cup.xml").string(); }

/// Pixels of saturated colour (the heat map, shaded; the robot is grey, the background white).
std::size_t vividPixels(const simox::visualization::Image& image)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4)
    {
        const int hi = std::max({image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]});
        const int lo = std::min({image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]});
        n += hi - lo >= 60 ? 1 : 0;
    }
    return n;
}

constexpr const char* kView = " --width 200 --height 150 --backend osg --camera 2600 -2600 1800 0 0 300";

/// Skips without the osg plugin or without an offscreen GL context.
#define SKIP_WITHOUT_OSG()                                                                                   \
    if (!simox::test::pluginBuilt("visualization", "osg"))                                                  \
    SIMOX_SKIP_OR_FAIL("the visualization plugin 'osg' is not built (simox render draws with it)")
#define SKIP_WITHOUT_GL(run)                                                                                 \
    if ((run).status != 0 && (run).err.find("no offscreen OpenGL context") != std::string::npos)            \
    GTEST_SKIP() << (run).err

} // namespace

TEST(SimoxRenderReach, VoxelsCutAndBasePlacementColourThePicture)
{
    SKIP_WITHOUT_OSG();
    const simox::test::TempDir dir;
    const std::string map = (dir.path / "arm.bin").string();
    const ToolRun build = runTool(dir, "reach build " + demoArm() +
                                         " --rns Arm --step-mm 80 --step-rad 1.0 --samples 30000 --threads 2 --seed 1 -o " + map);
    ASSERT_EQ(build.status, 0) << build.err;

    const fs::path robot = dir.path / "robot.png", voxels = dir.path / "voxels.png", cut = dir.path / "cut.png",
                   placement = dir.path / "placement.png";
    const ToolRun plain = runTool(dir, "render " + demoArm() + kView + " -o " + robot.string());
    SKIP_WITHOUT_GL(plain);
    ASSERT_EQ(plain.status, 0) << plain.err;
    const ToolRun v = runTool(dir, "render " + demoArm() + " --reach " + map + kView + " -o " + voxels.string());
    ASSERT_EQ(v.status, 0) << v.err;
    EXPECT_NE(v.out.find("reachability: "), std::string::npos) << v.out;
    const ToolRun c =
        runTool(dir, "render " + demoArm() + " --reach " + map + " --reach-cut z=300" + kView + " -o " + cut.string());
    ASSERT_EQ(c.status, 0) << c.err;
    const ToolRun p = runTool(dir, "render " + demoArm() + " --reach " + map + " --placement " + cup() +
                                     " --object-at 400 0 300" + kView + " -o " + placement.string());
    ASSERT_EQ(p.status, 0) << p.err;
    EXPECT_NE(p.out.find("base placement: "), std::string::npos) << p.out;

    const std::size_t base = vividPixels(simox::visualization::readPng(robot.string()));
    const std::size_t withVoxels = vividPixels(simox::visualization::readPng(voxels.string()));
    const std::size_t withCut = vividPixels(simox::visualization::readPng(cut.string()));
    const std::size_t withPlacement = vividPixels(simox::visualization::readPng(placement.string()));
    EXPECT_GT(withVoxels, base + 2000) << "robot alone " << base << ", with voxels " << withVoxels;
    EXPECT_GT(withCut, base + 500) << "robot alone " << base << ", with the cut " << withCut;
    EXPECT_GT(withPlacement, base + 200) << "robot alone " << base << ", with the placement grid " << withPlacement
                                         << "\n" << p.out;
    // The other visualization plugin draws the same DrawList: the cut through coin.
    if (simox::test::pluginBuilt("visualization", "coin"))
    {
        const fs::path coinCut = dir.path / "cut-coin.png";
        std::string view = kView;
        view.replace(view.find("--backend osg"), 13, "--backend coin");
        const ToolRun coin = runTool(dir, "render " + demoArm() + " --reach " + map + " --reach-cut z=300" + view + " -o " +
                                            coinCut.string());
        SKIP_WITHOUT_GL(coin);
        ASSERT_EQ(coin.status, 0) << coin.err;
        const std::size_t withCoinCut = vividPixels(simox::visualization::readPng(coinCut.string()));
        EXPECT_GT(withCoinCut, base + 500) << "coin: robot alone " << base << ", with the cut " << withCoinCut;
    }
    // A higher minimum entry draws fewer voxels.
    const ToolRun strict = runTool(dir, "render " + demoArm() + " --reach " + map + " --reach-min-entry 3" + kView +
                                          " -o " + (dir.path / "strict.png").string());
    ASSERT_EQ(strict.status, 0) << strict.err;
    EXPECT_LT(vividPixels(simox::visualization::readPng((dir.path / "strict.png").string())), withVoxels);
}

TEST(SimoxRenderReach, BadInputExitsTwoNamingTheFileAndWritesNothing)
{
    SKIP_WITHOUT_OSG();
    const simox::test::TempDir dir;
    const std::string out = (dir.path / "never.png").string();
    const std::string missing = (dir.path / "missing.bin").string();
    const ToolRun none = runTool(dir, "render " + demoArm() + " --reach " + missing + kView + " -o " + out);
    EXPECT_EQ(none.status, 2);
    EXPECT_NE(none.err.find(missing), std::string::npos) << none.err;

    // A map of the planar arm over the demo arm.
    const std::string planar = (dir.path / "planar.bin").string();
    ASSERT_EQ(runTool(dir, "reach build " + std::string(SIMOX_TEST_DATA_DIR) +
                             "/workspace/planar_arm.xml --rns Arm --samples 2000 --threads 1 -o " + planar)
                  .status,
              0);
    const ToolRun other = runTool(dir, "render " + demoArm() + " --reach " + planar + kView + " -o " + out);
    EXPECT_EQ(other.status, 2);
    EXPECT_NE(other.err.find(planar), std::string::npos) << other.err;
    EXPECT_NE(other.err.find("robot type 'PlanarArm'"), std::string::npos) << other.err;
    EXPECT_NE(other.err.find("'DemoArm'"), std::string::npos) << other.err;

    const std::string arm = (dir.path / "arm.bin").string();
    ASSERT_EQ(runTool(dir, "reach build " + demoArm() + " --rns Arm --step-mm 100 --step-rad 1.5 --samples 2000 -o " + arm)
                  .status,
              0);
    const ToolRun far = runTool(dir, "render " + demoArm() + " --reach " + arm + " --reach-cut z=99999" + kView + " -o " + out);
    EXPECT_EQ(far.status, 2);
    EXPECT_NE(far.err.find("outside the map's bounds"), std::string::npos) << far.err;
    EXPECT_EQ(runTool(dir, "render " + demoArm() + " --reach " + arm + " --reach-cut w=3 -o " + out).status, 2);
    EXPECT_EQ(runTool(dir, "render " + demoArm() + " --reach " + arm + " --reach-min-entry 0 -o " + out).status, 2);
    EXPECT_EQ(runTool(dir, "render " + demoArm() + " --reach-cut z=0 -o " + out).status, 2);
    EXPECT_EQ(runTool(dir, "render " + cup() + " --reach " + arm + " -o " + out).status, 2);
    EXPECT_FALSE(fs::exists(out));
}
