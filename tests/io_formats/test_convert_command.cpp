// `simox convert` and the model commands on URDF and MJCF files, run as a user runs them.
#include "shared_data.hpp"
#include "temp_dir.hpp"
#include "tool_run.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace
{
namespace fs = std::filesystem;
using nlohmann::json;
using simox::test::sharedPath;
using simox::test::ToolRun;

const char* kPanda = "data/urdf/panda/robots/panda_description/urdf/panda.urdf";

ToolRun runSimox(const std::string& arguments, const fs::path& scratch)
{
    return simox::test::runCommand(std::string(SIMOX_TOOL) + " " + arguments, scratch);
}

/// node name -> (joint value or NaN, the 16 numbers of its pose)
std::map<std::string, std::pair<double, std::vector<double>>> fkNodes(const std::string& out)
{
    std::map<std::string, std::pair<double, std::vector<double>>> nodes;
    const json parsed = json::parse(out);
    for (const json& n : parsed.at("nodes"))
        nodes[n.at("name").get<std::string>()] = {n.contains("joint_value") ? n.at("joint_value").get<double>() : std::nan(""),
                               n.at("pose").get<std::vector<double>>()};
    return nodes;
}
} // namespace

TEST(SimoxCommandsOnUrdf, FkSetsJointsByTheirUrdfNames)
{
    SIMOX_REQUIRE_SHARED(kPanda);
    simox::test::TempDir dir;
    const ToolRun run = runSimox("fk " + sharedPath(kPanda).string() + " --set panda_joint2=0.5 --json", dir.path);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto nodes = fkNodes(run.out);
    EXPECT_EQ(nodes.size(), 13u);
    EXPECT_DOUBLE_EQ(nodes.at("panda_link2").first, 0.5);
    // panda_link3 sits 316 mm along link2's -y; link2 turned by 0.5 about z of a frame whose z is
    // the base's -y (rpy -pi/2 0 0): x = 316 sin(0.5), z = 333 + 316 cos(0.5).
    const std::vector<double>& p = nodes.at("panda_link3").second;
    EXPECT_NEAR(p[3], 316.0 * std::sin(0.5), 1e-9);
    EXPECT_NEAR(p[11], 333.0 + 316.0 * std::cos(0.5), 1e-9);

    const ToolRun info = runSimox("info " + sharedPath(kPanda).string() + " --json", dir.path);
    ASSERT_EQ(info.status, 0) << info.err;
    EXPECT_EQ(json::parse(info.out).at("nodes"), 13);
}

TEST(SimoxConvert, UrdfToSimoxXmlKeepsThePosesAndTheJointNames)
{
    SIMOX_REQUIRE_SHARED(kPanda);
    simox::test::TempDir dir;
    const fs::path out = dir.path / "panda.xml";
    const ToolRun run = runSimox("convert " + sharedPath(kPanda).string() + " " + out.string(), dir.path);
    ASSERT_EQ(run.status, 0) << run.err;
    ASSERT_TRUE(fs::exists(out));
    const std::string set = " --set panda_joint2=0.5 --set panda_joint4=-1.2 --set panda_finger_joint1=30 --json";
    const ToolRun a = runSimox("fk " + sharedPath(kPanda).string() + set, dir.path);
    const ToolRun b = runSimox("fk " + out.string() + set, dir.path);
    ASSERT_EQ(a.status, 0) << a.err;
    ASSERT_EQ(b.status, 0) << b.err;
    const auto na = fkNodes(a.out), nb = fkNodes(b.out);
    ASSERT_EQ(na.size(), nb.size());
    for (const auto& [name, value] : na)
    {
        ASSERT_TRUE(nb.count(name)) << name;
        for (std::size_t i = 0; i < 16; ++i)
            EXPECT_NEAR(value.second[i], nb.at(name).second[i], 1e-9) << name;
    }
    EXPECT_DOUBLE_EQ(nb.at("panda_rightfinger").first, 30.0); // the mimic joint followed (--set takes mm)
}

TEST(SimoxConvert, ToUrdfWithPackagesAndFromMjcf)
{
    SIMOX_REQUIRE_SHARED("data/urdf/ur5");
    simox::test::TempDir dir;
    const fs::path ur5 = sharedPath("data/urdf/ur5/robots/ur_description/urdf/ur5_robot.urdf");
    const fs::path out = dir.path / "ur5_out.urdf";
    const ToolRun run = runSimox("convert " + ur5.string() + " " + out.string() + " --package example-robot-data=" +
                                  sharedPath("data/urdf/ur5").string(),
                              dir.path);
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string text = simox::test::readWholeFile(out);
    EXPECT_NE(text.find("package://example-robot-data/robots/ur_description/meshes/ur5/visual/base.dae"), std::string::npos);
    // The written URDF loads again, its packages mapped the same way.
    const ToolRun again = runSimox("info " + out.string() + " --package example-robot-data=" +
                                    sharedPath("data/urdf/ur5").string() + " --json",
                                dir.path);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(json::parse(again.out).at("nodes"), 11);

    SIMOX_REQUIRE_SHARED("data/mjcf/wonik_allegro/wonik_allegro/right_hand.xml");
    const fs::path hand = dir.path / "hand.urdf";
    const ToolRun mjcf = runSimox("convert " + sharedPath("data/mjcf/wonik_allegro/wonik_allegro/right_hand.xml").string() +
                                   " " + hand.string(),
                               dir.path);
    ASSERT_EQ(mjcf.status, 0) << mjcf.err;
    const ToolRun fk = runSimox("fk " + hand.string() + " --set ffj1=0.4 --json", dir.path);
    ASSERT_EQ(fk.status, 0) << fk.err;
    EXPECT_DOUBLE_EQ(fkNodes(fk.out).at("ff_proximal").first, 0.4);
}

TEST(SimoxConvert, CopyMeshesPutsThemBesideTheOutput)
{
    SIMOX_REQUIRE_SHARED(kPanda);
    simox::test::TempDir dir;
    for (const std::string name : {"panda.xml", "panda.urdf"})
    {
        SCOPED_TRACE(name);
        const fs::path out = dir.path / name;
        const ToolRun run = runSimox("convert " + sharedPath(kPanda).string() + " " + out.string() + " --copy-meshes", dir.path);
        ASSERT_EQ(run.status, 0) << run.err;
        const fs::path meshes = dir.path / "panda_meshes";
        ASSERT_TRUE(fs::is_directory(meshes));
        std::size_t copied = 0;
        for (const auto& entry : fs::directory_iterator(meshes))
        {
            ++copied;
            EXPECT_EQ(entry.path().extension() == ".tmp", false) << entry.path(); // no half copies left
        }
        EXPECT_GT(copied, 10u); // the Panda's visual DAE and collision STL files
        // The output names the copies, not the shared files, and reads back with every mesh.
        std::ifstream in(out);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_NE(text.find("panda_meshes/"), std::string::npos);
        EXPECT_EQ(text.find("shared/data"), std::string::npos);
        const ToolRun a = runSimox("info " + sharedPath(kPanda).string() + " --json", dir.path);
        const ToolRun b = runSimox("info " + out.string() + " --json", dir.path);
        ASSERT_EQ(b.status, 0) << b.err;
        EXPECT_EQ(b.err.find("not found"), std::string::npos) << b.err; // every copy is where OUT says
        EXPECT_EQ(nlohmann::json::parse(a.out).at("nodes"), nlohmann::json::parse(b.out).at("nodes"));
        fs::remove_all(meshes);
    }
}

TEST(SimoxConvert, BadInputExitsTwoAndWritesNothing)
{
    simox::test::TempDir dir;
    {
        std::ofstream bad(dir.path / "bad.urdf");
        bad << "<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\">\n<parent link=\"a\"/><child link=\"b\"/></joint>\n</robot>\n";
    }
    const fs::path out = dir.path / "out.xml";
    ToolRun run = runSimox("convert " + (dir.path / "bad.urdf").string() + " " + out.string(), dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(run.err.rfind((dir.path / "bad.urdf").string() + ":4:", 0), 0u) << run.err;
    EXPECT_FALSE(fs::exists(out));
    // An existing output stays as it was.
    {
        std::ofstream existing(out);
        existing << "old";
    }
    run = runSimox("convert " + (dir.path / "bad.urdf").string() + " " + out.string(), dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_EQ(simox::test::readWholeFile(out), "old");
    run = runSimox("convert " + (dir.path / "bad.urdf").string() + " " + out.string() + " --format sdf", dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("--format"), std::string::npos) << run.err;
    run = runSimox("convert a.urdf b.xml --package nonsense", dir.path);
    EXPECT_EQ(run.status, 2);
    EXPECT_NE(run.err.find("NAME=DIR"), std::string::npos) << run.err;
}
