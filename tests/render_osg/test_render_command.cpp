// `simox render` run as a user runs it: the PNG it writes, its size, and its errors.
#include "shared_data.hpp"
#include "temp_dir.hpp"
#include "tool_run.hpp"

#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#ifdef SIMOX_TOOL

namespace
{
namespace fs = std::filesystem;

simox::test::ToolRun runTool(const simox::test::TempDir& dir, const std::string& arguments,
                            const std::string& environment = "")
{
    // No $DISPLAY: the osg backend must render without an X server.
    return simox::test::runCommand("env -u DISPLAY " + environment + " " + std::string(SIMOX_TOOL) + " " + arguments,
                                   dir.path);
}

std::string projectFile(const std::string& relative) { return (simox::test::projectDataDir() / relative).string(); }

const simox::geometry::Color kWhite{1.0f, 1.0f, 1.0f, 1.0f};

} // namespace

TEST(SimoxRender, WritesAPngOfTheRequestedSize)
{
    const simox::test::TempDir dir;
    const fs::path png = dir.path / "arm.png";
    const simox::test::ToolRun run = runTool(dir, "render " + projectFile("robots/demo_arm/demo_arm.xml") +
                                       " --set Joint2=0.5 --set Joint4=1.5708 --width 200 --height 150 --backend osg -o " + png.string());
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find(png.string()), std::string::npos) << "prints where it wrote: " << run.out;
    const simox::visualization::Image image = simox::visualization::readPng(png.string());
    EXPECT_EQ(image.width, 200);
    EXPECT_EQ(image.height, 150);
    const double share = simox::visualization::coverage(image, kWhite);
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.8);
}

TEST(SimoxRender, DrawsTheDemoSceneWithAGivenCameraAndMode)
{
    const simox::test::TempDir dir;
    const fs::path png = dir.path / "scene.png";
    const simox::test::ToolRun run = runTool(dir, "render " + projectFile("scenes/demo_scene.xml") +
                                       " --mode colldata --camera 2500 -2000 2000 0 0 800 --width 160 --height 120 -o " +
                                       png.string());
    ASSERT_EQ(run.status, 0) << run.err;
    const simox::visualization::Image image = simox::visualization::readPng(png.string());
    EXPECT_EQ(image.width, 160);
    EXPECT_GT(simox::visualization::coverage(image, kWhite), 0.01);
}

TEST(SimoxRender, BadSetValueFailsWithAMessageAndWritesNothing)
{
    const simox::test::TempDir dir;
    const fs::path png = dir.path / "never.png";
    const simox::test::ToolRun bad = runTool(dir, "render " + projectFile("robots/demo_arm/demo_arm.xml") +
                                       " --set Joint2=abc -o " + png.string());
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find("expected a number, got abc"), std::string::npos) << bad.err;
    const simox::test::ToolRun unknown = runTool(dir, "render " + projectFile("robots/demo_arm/demo_arm.xml") +
                                           " --set NoSuchJoint=1 -o " + png.string());
    EXPECT_NE(unknown.status, 0);
    EXPECT_NE(unknown.err.find("NoSuchJoint"), std::string::npos) << unknown.err;
    EXPECT_FALSE(fs::exists(png));
}

TEST(SimoxRender, UnknownBackendAndMissingOutputAreErrors)
{
    const simox::test::TempDir dir;
    const simox::test::ToolRun noOutput = runTool(dir, "render " + projectFile("robots/demo_arm/demo_arm.xml"));
    EXPECT_NE(noOutput.status, 0);
    EXPECT_NE(noOutput.err.find("-o"), std::string::npos) << noOutput.err;
    const simox::test::ToolRun noBackend = runTool(dir, "render " + projectFile("robots/demo_arm/demo_arm.xml") +
                                             " --backend no-such-renderer -o " + (dir.path / "x.png").string());
    EXPECT_NE(noBackend.status, 0);
    EXPECT_NE(noBackend.err.find("no-such-renderer"), std::string::npos) << noBackend.err;
}

TEST(SimoxRender, NoGlContextIsAClearErrorNotACrash)
{
    // No EGL vendor library (glvnd finds none) and the GLX fallback switched off: nothing can
    // render. The message lists what was tried; the exit status is 2, not a signal.
    const simox::test::TempDir dir;
    const fs::path png = dir.path / "never.png";
    const simox::test::ToolRun run = runTool(dir, "render " + projectFile("robots/demo_arm/demo_arm.xml") + " -o " + png.string(),
                                "__EGL_VENDOR_LIBRARY_FILENAMES=" + (dir.path / "no-vendor.json").string() +
                                    " SIMOX_OSG_CONTEXT=egl");
    EXPECT_EQ(run.status, 2) << run.err;
    EXPECT_NE(run.err.find("no offscreen OpenGL context could be created"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("EGL"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(png));
}

#endif // SIMOX_TOOL
