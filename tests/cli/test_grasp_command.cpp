// `simox grasp plan` and `simox grasp eval` with the demo hand (data/robots/demo_arm/demo_hand.xml,
// end effector "Hand") on a 40 mm cube: planned grasps are force closure with their contacts on
// the cube's surface, written into a copy of the object file that keeps everything else, the same
// seed gives the same grasps on one thread and on two, eval finds the stored qualities again, and
// bad input exits 2 with the object file untouched.
#include "tool_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using nlohmann::json;
using simox::test::readWholeFile;
using simox::test::ToolRun;

const std::string kCube = "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
                          "<!-- a 40 mm cube; this comment stays -->\n"
                          "<ManipulationObject name=\"Cube\">\n"
                          "    <Visualization>\n"
                          "        <Primitives>\n"
                          "            <Box width=\"40\" height=\"40\" depth=\"40\"/>\n"
                          "        </Primitives>\n"
                          "        <UseAsCollisionModel/>\n"
                          "    </Visualization>\n"
                          "</ManipulationObject>\n";

fs::path scratch()
{
    const fs::path dir = fs::temp_directory_path() / ("simox-grasp-cli-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

ToolRun runSimox(const std::string& arguments)
{
    return simox::test::runCommand(std::string(SIMOX_TOOL) + " " + arguments, scratch());
}

std::string writeFile(const std::string& name, const std::string& text)
{
    const fs::path file = scratch() / name;
    std::ofstream(file) << text;
    return file.string();
}

std::string hand()
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/demo_arm/demo_hand.xml:Hand";
}

} // namespace

TEST(SimoxGrasp, PlanWritesForceClosureGraspsOnTheSurfaceIntoACopyOfTheObject)
{
    const std::string cube = writeFile("cube.xml", kCube);
    const std::string out = (scratch() / "cube_grasps.xml").string();
    const ToolRun run = runSimox("grasp plan " + cube + " --eef " + hand() +
                                 " --count 3 --seed 4 --json -o " + out);
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j.at("quality_measure"), "wrench-space");
    EXPECT_DOUBLE_EQ(j.at("mu").get<double>(), 0.35);
    ASSERT_EQ(j.at("grasps").size(), 3u);
    for (const json& g : j.at("grasps"))
    {
        EXPECT_TRUE(g.at("force_closure").get<bool>());
        EXPECT_GT(g.at("quality").get<double>(), 0.0);
        ASSERT_EQ(g.at("pose").size(), 16u);
        EXPECT_DOUBLE_EQ(g.at("pose")[15].get<double>(), 1.0);
        ASSERT_GE(g.at("contacts").size(), 2u);
        for (const json& c : g.at("contacts"))
        {
            const std::vector<double> p = c.at("point"), n = c.at("normal");
            // On the cube's surface: the largest coordinate is the half size.
            EXPECT_NEAR(std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])}), 20.0, 1e-3);
            EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-9);
        }
    }
    const json& stats = j.at("stats");
    EXPECT_GE(stats.at("generated").get<int>(), 3);
    EXPECT_EQ(stats.at("valid").get<int>(), 3);
    // The progress bar went to stderr and ends complete.
    EXPECT_NE(run.err.find("3/3 grasps"), std::string::npos) << run.err;
    // The copy is the object with the set added; the source is unchanged.
    EXPECT_EQ(readWholeFile(cube), kCube);
    const std::string written = readWholeFile(out);
    EXPECT_EQ(written.find("<!-- a 40 mm cube; this comment stays -->"), kCube.find("<!--"));
    EXPECT_NE(written.find("<GraspSet name=\"simox grasp plan\" RobotType=\"DemoHand\" EndEffector=\"Hand\">"),
              std::string::npos)
        << written;

    // eval closes the hand again at each stored grasp: the same qualities, force closure.
    const ToolRun eval = runSimox("grasp eval " + out + " --eef " + hand() + " --json");
    ASSERT_EQ(eval.status, 0) << eval.err;
    const json e = json::parse(eval.out);
    EXPECT_TRUE(e.at("all_force_closure").get<bool>());
    ASSERT_EQ(e.at("grasps").size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_EQ(e.at("grasps")[i].at("name"), j.at("grasps")[i].at("name"));
        EXPECT_NEAR(e.at("grasps")[i].at("quality").get<double>(),
                    j.at("grasps")[i].at("quality").get<double>(), 1e-6);
        EXPECT_NEAR(e.at("grasps")[i].at("stored_quality").get<double>(),
                    j.at("grasps")[i].at("quality").get<double>(), 1e-9);
    }
}

TEST(SimoxGrasp, TheSameSeedGivesTheSameGraspsOnOneThreadAndOnTwo)
{
    const std::string cube = writeFile("cube.xml", kCube);
    const std::string out = (scratch() / "seeded.xml").string();
    const ToolRun one = runSimox("grasp plan " + cube + " --eef " + hand() +
                                 " --count 4 --seed 11 --threads 1 --json -o " + out);
    const ToolRun two = runSimox("grasp plan " + cube + " --eef " + hand() +
                                 " --count 4 --seed 11 --threads 2 --json -o " + out);
    ASSERT_EQ(one.status, 0) << one.err;
    ASSERT_EQ(two.status, 0) << two.err;
    EXPECT_EQ(json::parse(one.out).at("grasps"), json::parse(two.out).at("grasps"));
}

TEST(SimoxGrasp, BadInputExitsTwoAndLeavesTheObjectAlone)
{
    const std::string cube = writeFile("cube.xml", kCube);
    const std::string out = (scratch() / "bad_out.xml").string();
    struct Case
    {
        std::string arguments;
        std::string message;
    };
    const std::string nothing = writeFile("nothing.xml", "<ManipulationObject name=\"Nothing\">\n</ManipulationObject>\n");
    const std::vector<Case> cases = {
        {"grasp plan " + cube + " --eef " + std::string(SIMOX_PROJECT_DATA_DIR) +
             "/robots/demo_arm/demo_hand.xml:NoHand -o " + out,
         "expected an end effector named one of 'Hand', got 'NoHand'"},
        {"grasp plan " + cube + " --eef " + hand(), "where to write the grasps? (-o OUT.xml)"},
        {"grasp plan " + cube + " --eef " + hand() + " --quality epsilon -o " + out,
         "expected a grasp-quality measure among"},
        {"grasp plan " + cube + " --eef " + hand() + " --timeout nan -o " + out,
         "--timeout: expected a number >= 0, got nan (not a finite number)"},
        {"grasp plan " + cube + " --eef demo_hand.xml -o " + out, "expected --eef ROBOT.xml:EEF"},
        {"grasp plan " + nothing + " --eef " + hand() + " -o " + out, "has no collision model"},
        {"grasp plan " + cube + " --eef " + hand() + " --count 1 -o /nonexistent/dir/out.xml", "out.xml"},
        {"grasp eval " + cube + " --eef " + hand(), "has no grasp set for robot type 'DemoHand'"},
        {"grasp frobnicate " + cube, "expected 'plan' or 'eval', got 'frobnicate'"},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.arguments);
        const ToolRun run = runSimox(c.arguments);
        EXPECT_EQ(run.status, 2) << run.out << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
        EXPECT_EQ(readWholeFile(cube), kCube);
    }
    EXPECT_FALSE(fs::exists(out));
}
