// simox-viewer as a program: --screenshot loads, renders and quits (no display needed: the
// viewer starts Xvfb), --set moves a limb where the picture shows it, bad input fails clearly.

#include "shared_data.hpp"
#include "temp_dir.hpp"

#include <simox/visualization/camera.hpp>
#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace
{

using simox::test::TempDir;
namespace viz = simox::visualization;

const simox::geometry::Color kWhite{1.0f, 1.0f, 1.0f, 1.0f};

struct RunResult
{
    int status = -1;
    std::string output; // stdout and stderr
};

std::string quoted(const std::string& text)
{
    std::string result = "'";
    for (char c : text)
        result += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return result + "'";
}

/// Runs the viewer with no $DISPLAY (it must bring its own), killed after 120 s.
RunResult runViewer(const std::vector<std::string>& arguments, const TempDir& dir)
{
    std::string command =
        "env -u DISPLAY -u QT_QPA_PLATFORM timeout 120 " + quoted(SIMOX_VIEWER_EXECUTABLE);
    for (const auto& argument : arguments)
        command += " " + quoted(argument);
    const std::string log = (dir.path / "viewer.log").string();
    command += " > " + quoted(log) + " 2>&1";
    const int raw = std::system(command.c_str());
    RunResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    result.output = text.str();
    return result;
}

std::string demoArm()
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_arm.xml";
}

/// Renders `file` to a PNG in `dir` and reads it back; fails the test when the viewer fails.
viz::Image screenshot(const std::string& file, const std::vector<std::string>& extra,
                      const TempDir& dir, const std::string& name = "shot.png")
{
    const std::string png = (dir.path / name).string();
    std::vector<std::string> arguments{file, "--screenshot", png};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const RunResult run = runViewer(arguments, dir);
    EXPECT_EQ(run.status, 0) << run.output;
    if (run.status != 0 || !std::filesystem::exists(png))
        return {};
    return viz::readPng(png);
}

/// Share of pixels in rows [rowBegin, rowEnd) that differ between a and b by more than 8 levels.
double changedShare(const viz::Image& a, const viz::Image& b, int rowBegin, int rowEnd)
{
    int changed = 0;
    int total = 0;
    for (int y = std::max(0, rowBegin); y < std::min(a.height, rowEnd); ++y)
    {
        for (int x = 0; x < a.width; ++x)
        {
            ++total;
            for (int c = 0; c < 3; ++c)
            {
                if (std::abs(int(a.pixel(x, y)[c]) - int(b.pixel(x, y)[c])) > 8)
                {
                    ++changed;
                    break;
                }
            }
        }
    }
    return total > 0 ? double(changed) / total : 0.0;
}

TEST(ViewerApp, DemoArmScreenshotShowsTheRobot)
{
    TempDir dir;
    const viz::Image image = screenshot(demoArm(), {"--width", "320", "--height", "240"}, dir);
    ASSERT_EQ(image.width, 320);
    ASSERT_EQ(image.height, 240);
    // Framed from the front-right-above, the upright arm (1.3 m tall, 140 mm wide at most)
    // is a tall thin figure: a few percent of the picture, far from empty or filled.
    const double share = viz::coverage(image, kWhite);
    EXPECT_GT(share, 0.03);
    EXPECT_LT(share, 0.5);
}

TEST(ViewerApp, ArmarIIIScreenshotShowsTheRobot)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    TempDir dir;
    const viz::Image image = screenshot(
        simox::test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string(), {}, dir);
    ASSERT_EQ(image.width, 800);
    ASSERT_EQ(image.height, 600);
    const double share = viz::coverage(image, kWhite);
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.7);
}

TEST(ViewerApp, SettingTheShoulderMovesOnlyWhatIsAboveIt)
{
    TempDir dir;
    // Looking along +y at the arm's x-z plane, so Joint2 (about y, at z = 340 mm) swings the
    // upper arm within the picture; the pedestal and Joint1 below z = 270 mm do not move.
    const std::vector<std::string> view{"--width", "300", "--height", "400", "--camera", "0",
                                        "-3500",   "700", "0",        "0",   "700"};
    std::vector<std::string> bent = view;
    bent.insert(bent.end(), {"--set", "Joint2=1.0"});
    const viz::Image straight = screenshot(demoArm(), view, dir, "straight.png");
    const viz::Image swung = screenshot(demoArm(), bent, dir, "swung.png");
    ASSERT_FALSE(straight.empty());
    ASSERT_FALSE(swung.empty());
    ASSERT_EQ(straight.width, swung.width);

    const viz::Camera camera = viz::lookAt({0, -3500, 700}, {0, 0, 700});
    Eigen::Vector2d below, above;
    ASSERT_TRUE(viz::project(camera, 300, 400, {0, 0, 250}, below));
    ASSERT_TRUE(viz::project(camera, 300, 400, {0, 0, 500}, above));
    ASSERT_GT(below.y(), above.y()); // image rows grow downwards
    EXPECT_LT(changedShare(straight, swung, int(below.y()), 400), 0.002) << "the base moved";
    EXPECT_GT(changedShare(straight, swung, 0, int(above.y())), 0.03) << "the arm did not move";
}

TEST(ViewerApp, SceneWithHandsAtGraspsDrawsMore)
{
    TempDir dir;
    const std::string scene = std::string(SIMOX_PROJECT_DATA_DIR) + "/scenes/demo_scene.xml";
    const std::vector<std::string> view{"--width", "320",  "--height", "240", "--camera", "600",
                                        "-1600",   "1600", "0",        "0",   "800"};
    std::vector<std::string> withHands = view;
    withHands.push_back("--hand");
    const viz::Image plain = screenshot(scene, view, dir, "plain.png");
    const viz::Image hands = screenshot(scene, withHands, dir, "hands.png");
    ASSERT_FALSE(plain.empty());
    ASSERT_FALSE(hands.empty());
    EXPECT_GT(viz::coverage(plain, kWhite), 0.05);
    EXPECT_GT(changedShare(plain, hands, 0, 240), 0.002) << "the hands at the grasps are not drawn";
}

TEST(ViewerApp, MissingFileFailsWithItsName)
{
    TempDir dir;
    const RunResult run =
        runViewer({"no_such_robot.xml", "--screenshot", (dir.path / "x.png").string()}, dir);
    EXPECT_NE(run.status, 0);
    EXPECT_NE(run.output.find("no_such_robot.xml"), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(dir.path / "x.png"));
}

TEST(ViewerApp, BrokenFileFailsWithItsLine)
{
    TempDir dir;
    const std::string file = dir.write(
        "broken.xml", "<Robot Type=\"X\" RootNode=\"A\">\n  <RobotNode name=\"A\">\n</Robot>\n");
    const RunResult run = runViewer({file, "--screenshot", (dir.path / "x.png").string()}, dir);
    EXPECT_NE(run.status, 0);
    EXPECT_NE(run.output.find("broken.xml:"), std::string::npos) << run.output;
}

TEST(ViewerApp, UnknownJointFailsNamingIt)
{
    TempDir dir;
    const RunResult run = runViewer(
        {demoArm(), "--screenshot", (dir.path / "x.png").string(), "--set", "Elbow=0.5"}, dir);
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.output.find("Elbow"), std::string::npos) << run.output;
}

TEST(ViewerApp, BadFlagIsAUsageError)
{
    TempDir dir;
    const RunResult run = runViewer({demoArm(), "--screenshot", "x.png", "--width", "ten"}, dir);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.output.find("--width"), std::string::npos) << run.output;
}

} // namespace
