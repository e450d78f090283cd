// `simox plan` on the project's demo scene: a plan to joint values and to a grasp of the cup, the
// agreed JSON keys, determinism by seed, the trajectory written into the scene and read back, and
// bad input (exit 2 with the reason) versus no solution (exit 1).
#include "shared_data.hpp"
#include "tool_run.hpp"

#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using nlohmann::json;
using simox::test::ToolRun;

fs::path scratch()
{
    const fs::path dir = fs::temp_directory_path() / ("simox-plan-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

ToolRun runSimox(const std::string& arguments)
{
    return simox::test::runCommand(std::string(SIMOX_TOOL) + " " + arguments, scratch());
}

std::string demoScene() { return (simox::test::projectDataDir() / "scenes/demo_scene.xml").string(); }

// The scene's "home" configuration of the Arm set (degrees in the file: 0 0 0 90 0 90 0).
const std::vector<double> kHome{0, 0, 0, M_PI / 2, 0, M_PI / 2, 0};
const std::string kGoal = "-0.8,0.3,0,1.2,0,1.0,0.5";
const std::vector<double> kGoalValues{-0.8, 0.3, 0, 1.2, 0, 1.0, 0.5};

void expectNear(const json& values, const std::vector<double>& expected)
{
    ASSERT_EQ(values.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_NEAR(values[i].get<double>(), expected[i], 1e-6) << "value " << i; // float configs
}

} // namespace

TEST(SimoxPlan, PlansToJointValuesWithTheAgreedKeys)
{
    const ToolRun run = runSimox("plan " + demoScene() +
                                 " --rns Arm --start home --goal-q " + kGoal + " --seed 4 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j.at("status"), "exact solution");
    EXPECT_EQ(j.at("planner"), "birrt");
    EXPECT_GT(j.at("states_checked").get<long>(), 0);
    EXPECT_GE(j.at("time_ms").get<double>(), 0.0);
    const json& path = j.at("path");
    ASSERT_GE(path.size(), 2u);
    expectNear(path.front(), kHome);
    expectNear(path.back(), kGoalValues);
    EXPECT_LE(j.at("length_shortcut").get<double>(), j.at("length_raw").get<double>() + 1e-12);
    // Never shorter than the straight line in the joint space.
    double straight = 0.0;
    for (std::size_t i = 0; i < kHome.size(); ++i)
        straight += (kGoalValues[i] - kHome[i]) * (kGoalValues[i] - kHome[i]);
    EXPECT_GE(j.at("length_shortcut").get<double>(), std::sqrt(straight) - 1e-9);
    EXPECT_TRUE(j.contains("shortcut_ms"));
}

TEST(SimoxPlan, TheSameSeedGivesTheSamePathAndAnotherPlannerAlsoSolves)
{
    const std::string args = "plan " + demoScene() + " --rns Arm --start home --goal-q " + kGoal +
                             " --seed 9 --json --shortcut 0";
    const ToolRun first = runSimox(args);
    const ToolRun second = runSimox(args);
    ASSERT_EQ(first.status, 0) << first.err;
    EXPECT_EQ(json::parse(first.out).at("path"), json::parse(second.out).at("path"));
    const ToolRun rrt = runSimox(args + " --planner rrt --param goal_bias=0.3");
    ASSERT_EQ(rrt.status, 0) << rrt.err;
    EXPECT_EQ(json::parse(rrt.out).at("planner"), "rrt");
}

TEST(SimoxPlan, PlansToAGraspOfTheCupByIk)
{
    const ToolRun run =
        runSimox("plan " + demoScene() + " --rns Arm --start home --grasp Cup:SideGrasp --seed 1 --json");
    ASSERT_EQ(run.status, 0) << run.err;
    const json j = json::parse(run.out);
    EXPECT_EQ(j.at("planner"), "ik-rrt");
    expectNear(j.at("path").front(), kHome);
}

TEST(SimoxPlan, WritesTheSceneWithTheTrajectoryThatLoadsBack)
{
    const fs::path out = scratch() / "planned.xml";
    const ToolRun run = runSimox("plan " + demoScene() + " --rns Arm --start home --goal-q " +
                                 kGoal + " --seed 4 --json -o " + out.string());
    ASSERT_EQ(run.status, 0) << run.err;
    const json path = json::parse(run.out).at("path");
    // The written scene refers to its files relative to the original's folder: write it there.
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(out.string());
    ASSERT_TRUE(scene->hasTrajectory("plan"));
    const VirtualRobot::TrajectoryPtr trajectory = scene->getTrajectory("plan");
    ASSERT_EQ(trajectory->getNumberOfPoints(), path.size());
    for (unsigned int i = 0; i < trajectory->getNumberOfPoints(); ++i)
        for (unsigned int k = 0; k < trajectory->getDimension(); ++k)
            EXPECT_NEAR(trajectory->getPoint(i)[k], path[i][k].get<double>(), 1e-5);
    EXPECT_EQ(trajectory->getRobotNodeSet()->getName(), "Arm");
}

TEST(SimoxPlan, BadInputExitsTwoWithTheReason)
{
    const std::string base = "plan " + demoScene() + " --rns Arm --start home ";
    struct Case
    {
        std::string args;
        std::string message;
    };
    const std::vector<Case> cases{
        {"plan " + demoScene() + " --rns Nope --goal-q " + kGoal, "has no node set 'Nope'"},
        {base + "--goal ready", "is in collision"},
        {base + "--goal nowhere", "has no configuration 'nowhere'"},
        {base + "--goal-q 1,2", "has 7 joints, got 2 values"},
        {base + "--goal-q 9,0,0,0,0,0,0", "out of the joint limits"},
        {base + "--goal-q " + kGoal + " --time-limit 0", "--time-limit: expected a number > 0, got 0"},
        {base + "--goal-q " + kGoal + " --planner teleport", "teleport"},
        {base + "--goal-q " + kGoal + " --param step_size=far", "step_size"},
        {base + "--grasp Cup:Nope", "has no grasp 'Nope'"},
        {base + "--grasp Vase:SideGrasp", "no manipulation object 'Vase'"},
        {base, "exactly one of --goal"},
    };
    for (const Case& c : cases)
    {
        const ToolRun run = runSimox(c.args);
        EXPECT_EQ(run.status, 2) << c.args << "\n" << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << c.args << "\n" << run.err;
    }
}

TEST(SimoxPlan, NoSolutionWithinTheLimitExitsOne)
{
    const ToolRun run = runSimox("plan " + demoScene() + " --rns Arm --start home --goal-q " +
                                 kGoal + " --planner rrt --param max_iterations=1 --json");
    ASSERT_EQ(run.status, 1) << run.err;
    EXPECT_EQ(json::parse(run.out).at("status"), "timeout");
    EXPECT_TRUE(json::parse(run.out).at("path").empty());
}
