// `simox reach build|query|info` run as a user runs it, on the planar two-link arm of
// tests/data/workspace (TCP on the annulus 100 <= r <= 500 mm, orientation Rz(q1 + q2)): the
// agreed JSON keys, a pose of the arm's FK reachable and one beyond its reach not, the same file
// on 1 and 2 threads, bad input exiting 2 with nothing written, and (when MPI is built)
// `mpirun -n 2 simox reach build` equal cell for cell to one process.
#include "tool_run.hpp"

#include <simox/workspace/workspace_file.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>

namespace
{

namespace fs = std::filesystem;
using nlohmann::json;
using simox::test::ToolRun;

fs::path scratch()
{
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("simox-reach-command-" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

ToolRun runSimox(const std::string& arguments)
{
    return simox::test::runCommand(std::string(SIMOX_TOOL) + " " + arguments, scratch());
}

std::string arm()
{
    return std::string(SIMOX_TEST_DATA_DIR) + "/workspace/planar_arm.xml";
}

std::string map(const std::string& name)
{
    return (scratch() / name).string();
}

const std::string kBuild = " --rns Arm --step-mm 20 --step-rad 0.4 --samples 400000 --seed 7";

} // namespace

TEST(SimoxReachCommand, BuildInfoQuery)
{
    const ToolRun build = runSimox("reach build " + arm() + kBuild + " --threads 2 -o " + map("a.bin") + " --json");
    ASSERT_EQ(build.status, 0) << build.err;
    const json b = json::parse(build.out);
    EXPECT_EQ(b.at("samples"), 400000);
    EXPECT_GT(b.at("filled_cells").get<long>(), 1000);

    const ToolRun info = runSimox("reach info " + map("a.bin") + " --json");
    ASSERT_EQ(info.status, 0) << info.err;
    const json i = json::parse(info.out);
    EXPECT_EQ(i.at("robot_type"), "PlanarArm");
    EXPECT_EQ(i.at("node_set"), "Arm");
    EXPECT_EQ(i.at("base"), "Base"); // the set's kinematic root by default
    EXPECT_EQ(i.at("samples"), 400000);
    EXPECT_EQ(i.at("filled_cells"), b.at("filled_cells"));
    long cells = 1;
    for (const auto& n : i.at("voxels"))
        cells *= n.get<long>();
    EXPECT_EQ(i.at("cells").get<long>(), cells);
    EXPECT_EQ(i.at("version"), "2.9");

    // q = (0.3, 0.9): p = (300 cos 0.3 + 200 cos 1.2, 300 sin 0.3 + 200 sin 1.2, 0), R = Rz(1.2).
    std::ostringstream pose;
    pose.precision(10);
    pose << 300 * std::cos(0.3) + 200 * std::cos(1.2) << ' ' << 300 * std::sin(0.3) + 200 * std::sin(1.2) << " 0 "
         << std::cos(0.6) << " 0 0 " << std::sin(0.6);
    const ToolRun yes = runSimox("reach query " + map("a.bin") + " --pose " + pose.str() + " --json");
    ASSERT_EQ(yes.status, 0) << yes.err;
    EXPECT_TRUE(json::parse(yes.out).at("reachable").get<bool>()) << yes.out;
    EXPECT_GT(json::parse(yes.out).at("entry").get<int>(), 0);
    // 600 mm out: beyond the 500 mm reach. 50 mm from the shoulder: inside the hole.
    for (const std::string p : {"600 0 0 1 0 0 0", "50 0 0 1 0 0 0"})
    {
        const ToolRun no = runSimox("reach query " + map("a.bin") + " --pose " + p + " --json");
        ASSERT_EQ(no.status, 0) << no.err;
        EXPECT_FALSE(json::parse(no.out).at("reachable").get<bool>()) << p;
        EXPECT_EQ(json::parse(no.out).at("entry"), 0);
    }
}

TEST(SimoxReachCommand, SameFileOnOneAndTwoThreads)
{
    ASSERT_EQ(runSimox("reach build " + arm() + kBuild + " --threads 1 -o " + map("t1.bin")).status, 0);
    ASSERT_EQ(runSimox("reach build " + arm() + kBuild + " --threads 2 -o " + map("t2.bin")).status, 0);
    EXPECT_EQ(simox::test::readWholeFile(map("t1.bin")), simox::test::readWholeFile(map("t2.bin")));
    const ToolRun m = runSimox("reach build " + arm() + kBuild + " --manipulability --threads 2 -o " + map("m.bin"));
    ASSERT_EQ(m.status, 0) << m.err;
    EXPECT_EQ(json::parse(runSimox("reach info " + map("m.bin") + " --json").out).at("kind"), "manipulability");
}

TEST(SimoxReachCommand, BadInputExitsTwoAndWritesNothing)
{
    struct Case
    {
        std::string arguments, message;
    };
    const std::string out = map("bad.bin");
    for (const Case& c : {Case{"--rns Arm --step-mm 0", "--step-mm: expected a number > 0"},
                          Case{"--rns Arm --step-rad -0.4", "--step-rad: expected a number > 0"},
                          Case{"--rns Backwards", "is not a kinematic chain"},
                          Case{"--rns Arm --base Joint1", "belongs to node set"},
                          Case{"--rns NoSuchSet", "has no node set 'NoSuchSet'"},
                          Case{"--rns Arm --bounds 100 -100 -500 500 -10 10", "--bounds: expected min < max for x"},
                          Case{"--rns Arm --step-mm 0.5 --step-rad 0.01", "MiB"},
                          Case{"--rns Arm --samples 0", "--samples: expected an integer"}})
    {
        const ToolRun r = runSimox("reach build " + arm() + " " + c.arguments + " -o " + out);
        EXPECT_EQ(r.status, 2) << c.arguments;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.arguments;
    }
    // A corrupted map: query and info name the file and the byte.
    ASSERT_EQ(runSimox("reach build " + arm() + " --rns Arm --samples 1000 -o " + map("ok.bin")).status, 0);
    std::string bytes = simox::test::readWholeFile(map("ok.bin"));
    {
        std::ofstream cut(map("cut.bin"), std::ios::binary);
        cut.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    }
    for (const std::string& command :
         std::vector<std::string>{"info " + map("cut.bin"), "query " + map("cut.bin") + " --pose 0 0 0 1 0 0 0"})
    {
        const ToolRun r = runSimox("reach " + command);
        EXPECT_EQ(r.status, 2) << command;
        EXPECT_NE(r.err.find(map("cut.bin") + ": byte "), std::string::npos) << r.err;
    }
    const ToolRun noPose = runSimox("reach query " + map("ok.bin") + " --pose 1 2 3");
    EXPECT_EQ(noPose.status, 2);
    EXPECT_EQ(runSimox("reach frobnicate").status, 2);
}

#ifdef SIMOX_MPIEXEC
TEST(SimoxReachCommand, MpiTwoRanksEqualOneProcessCellForCell)
{
    ASSERT_EQ(runSimox("reach build " + arm() + kBuild + " --threads 1 -o " + map("one.bin")).status, 0);
    const ToolRun r = simox::test::runCommand(std::string(SIMOX_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 " +
                                                  SIMOX_TOOL + " reach build " + arm() + kBuild +
                                                  " --threads 1 -o " + map("two.bin") + " --json",
                                              scratch());
    ASSERT_EQ(r.status, 0) << r.err;
    const json j = json::parse(r.out); // only rank 0 prints
    EXPECT_EQ(j.at("ranks"), 2);
    EXPECT_EQ(j.at("samples"), 400000);
    const auto one = simox::workspace::loadWorkspace(map("one.bin"));
    const auto two = simox::workspace::loadWorkspace(map("two.bin"));
    EXPECT_TRUE(one.sameEntries(two));
    EXPECT_EQ(one.info().buildUpLoops, two.info().buildUpLoops);
    EXPECT_EQ(one.info().achievedMin, two.info().achievedMin);
    EXPECT_EQ(one.info().achievedMax, two.info().achievedMax);
    EXPECT_EQ(simox::test::readWholeFile(map("one.bin")), simox::test::readWholeFile(map("two.bin")));
}
#endif
