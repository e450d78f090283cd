// `simox collide`: colliding pairs and the minimum distance of a robot and a scene against
// hand-computed values (the BoxBot of tests/support/box_bot.hpp), exit status 0 / 1 / 2, the
// agreed JSON keys, and the same verdict from every backend.
#include "box_bot.hpp"
#include "shared_data.hpp"
#include "tool_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using nlohmann::json;
using simox::test::ToolRun;

fs::path scratch()
{
    const fs::path dir =
        fs::temp_directory_path() / ("simox-collide-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

ToolRun runSimox(const std::string& arguments)
{
    return simox::test::runCommand(std::string(SIMOX_TOOL) + " " + arguments, scratch());
}

std::string writeBoxBot(bool sideIgnoresUpper)
{
    const fs::path file = scratch() / (sideIgnoresUpper ? "boxbot_ignore.xml" : "boxbot.xml");
    std::ofstream(file) << simox::test::boxBotXml(sideIgnoresUpper);
    return file.string();
}

} // namespace

TEST(SimoxCollide, OverlappingLinksExitOneAndAreListed)
{
    const ToolRun run = runSimox("collide " + writeBoxBot(false) + " --json");
    ASSERT_EQ(run.status, 1) << run.err;
    const json j = json::parse(run.out);
    EXPECT_TRUE(j.at("in_collision").get<bool>());
    ASSERT_EQ(j.at("pairs").size(), 1u);
    EXPECT_EQ(j.at("pairs")[0], json({"Upper", "Side"}));
    // Side-Tip, Base-Tip and Upper-Side; the adjacent pairs are not checked.
    EXPECT_EQ(j.at("checked_pairs").get<int>(), 3);
    EXPECT_TRUE(j.at("min_distance_mm").is_null()) << "no --distance";
    EXPECT_EQ(j.at("backend"), "pqp");
}

TEST(SimoxCollide, FreeRobotExitsZeroWithTheDistanceAndWitnesses)
{
    const ToolRun run = runSimox("collide " + writeBoxBot(true) + " --distance --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_FALSE(j.at("in_collision").get<bool>());
    EXPECT_TRUE(j.at("pairs").empty());
    EXPECT_NEAR(j.at("min_distance_mm").get<double>(), 1.0, 1e-4); // Side y = 15, Tip y = 14
    // Bodies in preorder (Base, Upper, Tip, Side): the pair reads Tip first.
    EXPECT_EQ(j.at("witness").at("pair"), json({"Tip", "Side"}));
    EXPECT_NEAR(j.at("witness").at("first")[1].get<double>(), 14.0, 1e-4);
    EXPECT_NEAR(j.at("witness").at("second")[1].get<double>(), 15.0, 1e-4);

    // Tipped towards Side, Tip collides with it.
    const ToolRun tipped = runSimox("collide " + writeBoxBot(true) + " --set Joint=-0.2 --json");
    ASSERT_EQ(tipped.status, 1) << tipped.err;
    EXPECT_EQ(json::parse(tipped.out).at("pairs"), json::array({json({"Tip", "Side"})}));
    const ToolRun text = runSimox("collide " + writeBoxBot(true) + " --set Joint=-0.2 --distance");
    EXPECT_EQ(text.status, 1);
    EXPECT_NE(text.out.find("in collision: 1 pair(s)"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("Tip  <->  Side"), std::string::npos) << text.out;
    EXPECT_NE(text.out.find("minimum distance: 0.000 mm"), std::string::npos) << text.out;
}

TEST(SimoxCollide, ASceneOfRobotAndObjects)
{
    // BoxBot with a small box through its Base's top face and another far away.
    const fs::path scene = scratch() / "boxbot_scene.xml";
    const std::string box =
        "<Visualization><Primitives><Box width=\"10\" height=\"10\" depth=\"10\"/>"
        "</Primitives><UseAsCollisionModel/></Visualization>";
    std::ofstream(scene)
        << "<Scene name=\"S\"><Robot name=\"bot\"><File>" << writeBoxBot(true)
        << "</File></Robot><Obstacle name=\"Near\">" << box
        << "<GlobalPose><Transform><Translation x=\"0\" y=\"0\" z=\"50\"/></Transform>"
           "</GlobalPose></Obstacle><ManipulationObject name=\"Far\">"
        << box
        << "<GlobalPose><Transform><Translation x=\"500\" y=\"0\" z=\"0\"/></Transform>"
           "</GlobalPose></ManipulationObject></Scene>";
    const ToolRun run = runSimox("collide " + scene.string() + " --distance --json");
    ASSERT_EQ(run.status, 1) << run.err << run.out;
    const json j = json::parse(run.out);
    // Near crosses Base's top face and Upper's bottom (z 45..55 against 50).
    EXPECT_EQ(j.at("pairs"), json::array({json({"Base", "Near"}), json({"Upper", "Near"})}));
    EXPECT_EQ(j.at("min_distance_mm").get<double>(), 0.0);
}

TEST(SimoxCollide, EveryBackendGivesTheSameVerdict)
{
    const ToolRun plugins = runSimox("plugins --json");
    ASSERT_EQ(plugins.status, 0) << plugins.err;
    std::vector<std::string> backends = {"pqp"};
    for (const char* name : {"fcl", "bullet"})
        if (plugins.out.find(std::string("\"") + name + "\"") != std::string::npos)
            backends.push_back(name);
    for (const std::string& backend : backends)
    {
        SCOPED_TRACE(backend);
        const ToolRun hit =
            runSimox("collide " + writeBoxBot(false) + " --backend " + backend + " --json");
        ASSERT_EQ(hit.status, 1) << hit.err;
        EXPECT_EQ(json::parse(hit.out).at("backend"), backend);
        EXPECT_EQ(json::parse(hit.out).at("pairs"), json::array({json({"Upper", "Side"})}));
        const ToolRun free = runSimox("collide " + writeBoxBot(true) + " --backend " + backend +
                                      " --distance --json");
        ASSERT_EQ(free.status, 0) << free.err;
        EXPECT_NEAR(json::parse(free.out).at("min_distance_mm").get<double>(), 1.0, 1e-3);
    }
}

TEST(SimoxCollide, BadInputExitsTwoWithTheReason)
{
    ToolRun run = runSimox("collide " + (scratch() / "missing.xml").string());
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("missing.xml"), std::string::npos) << run.err;
    run = runSimox("collide " + writeBoxBot(true) + " --set Nope=1");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("no node 'Nope'"), std::string::npos) << run.err;
    run = runSimox("collide " + writeBoxBot(true) + " --backend nosuchbackend");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("nosuchbackend"), std::string::npos) << run.err;
    run = runSimox("collide " + writeBoxBot(true) + " --frobnicate");
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("unknown option '--frobnicate'"), std::string::npos) << run.err;
    run = runSimox("collide");
    EXPECT_EQ(run.status, 2);
    // A file error names the file and line.
    const fs::path broken = scratch() / "broken.xml";
    std::ofstream(broken) << "<Robot Type=\"X\" RootNode=\"A\">\n<RobotNode name=\"A\">\n<Joint "
                             "type=\"wobbly\"/>\n</RobotNode></Robot>\n";
    run = runSimox("collide " + broken.string());
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find(broken.string() + ":3"), std::string::npos) << run.err;
}
