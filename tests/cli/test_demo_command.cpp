// `simox demo`, the main job, run as `make demo` runs it: exit 0, every output file present and
// loadable; the trajectory read back from the written scene is collision-free under a dense
// re-check done here (through Saba's CSpace, not the demo's own setup); the chosen grasp is force
// closure when re-evaluated from the written file; the pictures are not blank and the robot covers
// a sensible share of the frame; the same seed gives the same trajectory file.
#include "shared_data.hpp"
#include "tool_run.hpp"

#include <GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h>
#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/planning/path.hpp>
#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace
{
namespace fs = std::filesystem;
using nlohmann::json;

fs::path scratch(const std::string& name)
{
    const fs::path dir =
        fs::temp_directory_path() / ("simox-demo-" + std::to_string(::getpid())) / name;
    fs::create_directories(dir);
    return dir;
}

std::string demoScene() { return (simox::test::projectDataDir() / "scenes/demo_scene.xml").string(); }

std::string readFile(const fs::path& file)
{
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The share of pixels not of the demo pictures' background colour.
double coverage(const simox::visualization::Image& image)
{
    return simox::visualization::coverage(image, {0.93f, 0.94f, 0.96f, 1.0f}, 12);
}

struct DemoRun
{
    simox::test::ToolRun run;
    json summary;
    fs::path out;
};

const DemoRun& demoRun()
{
    static const DemoRun result = []
    {
        DemoRun r;
        r.out = scratch("first");
        r.run = simox::test::runCommand(std::string(SIMOX_TOOL) + " demo --scene " + demoScene() +
                                            " --seed 3 --json --out " + r.out.string(),
                                        r.out);
        if (r.run.status == 0)
        {
            const std::string& out = r.run.out;
            r.summary = json::parse(out.substr(out.find("\n{") + 1));
        }
        return r;
    }();
    return result;
}

} // namespace

TEST(SimoxDemo, RunsThePipelineAndWritesEveryFile)
{
    const DemoRun& demo = demoRun();
    ASSERT_EQ(demo.run.status, 0) << demo.run.err;
    for (const char* stage : {"load", "grasps", "ik", "plan", "shortcut", "write"})
        EXPECT_TRUE(demo.summary.at("stages_ms").contains(stage)) << stage;
    EXPECT_GE(demo.summary.at("grasps").get<int>(), 1);
    EXPECT_TRUE(fs::exists(demo.out / "demo_trajectory.xml"));
    EXPECT_NE(demo.run.err.find("demo: planning"), std::string::npos) << "progress on stderr";
}

TEST(SimoxDemo, TheWrittenTrajectoryIsCollisionFreeUnderADenseReCheck)
{
    const DemoRun& demo = demoRun();
    ASSERT_EQ(demo.run.status, 0) << demo.run.err;
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene((demo.out / "demo_trajectory.xml").string());
    ASSERT_TRUE(scene->hasTrajectory("DemoToGrasp"));
    const VirtualRobot::TrajectoryPtr trajectory = scene->getTrajectory("DemoToGrasp");
    ASSERT_GE(trajectory->getNumberOfPoints(), 2u);
    VirtualRobot::RobotPtr robot = scene->getRobots().front();
    // Every state of the scene's robot at the trajectory's points and between them: the links the
    // planned joints move (the base stands on the table by design), arm and hand, against the
    // table and the other objects; the arm (not the hand) against the cup.
    const VirtualRobot::RobotNodeSetPtr planned = trajectory->getRobotNodeSet();
    auto moving = [&](const std::string& setName)
    {
        VirtualRobot::SceneObjectSetPtr set(new VirtualRobot::SceneObjectSet(setName));
        for (const VirtualRobot::RobotNodePtr& node : robot->getRobotNodeSet(setName)->getAllRobotNodes())
            for (const VirtualRobot::RobotNodePtr& joint : planned->getAllRobotNodes())
                if (robot->model().isAncestorOrSelf(joint->getIndex(), node->getIndex()))
                {
                    set->addSceneObject(node);
                    break;
                }
        return set;
    };
    const VirtualRobot::SceneObjectSetPtr arm = moving("ArmColModel");
    const VirtualRobot::SceneObjectSetPtr hand = moving("HandColModel");
    ASSERT_GT(arm->getSize(), 0u);
    ASSERT_GT(hand->getSize(), 0u);
    VirtualRobot::CDManagerPtr cdm(new VirtualRobot::CDManager());
    for (const VirtualRobot::SceneObjectSetPtr& links : {arm, hand})
    {
        cdm->addCollisionPair(links, scene->getObstacle("Table"));
        for (const char* other : {"CerealBox", "Ball"})
            cdm->addCollisionPair(links, scene->getManipulationObject(other));
    }
    cdm->addCollisionPair(arm, scene->getManipulationObject("Cup"));
    Saba::CSpaceSampledPtr cspace(new Saba::CSpaceSampled(robot, cdm, trajectory->getRobotNodeSet()));
    simox::planning::Path path;
    for (const Eigen::VectorXf& point : trajectory->getPoints())
        path.push_back(cspace->toState(point));
    const simox::planning::Path dense =
        simox::planning::densifyPath(cspace->spaceInformation()->space(), path, 0.002);
    for (std::size_t i = 0; i < dense.size(); ++i)
        ASSERT_TRUE(cspace->isConfigValid(dense[i].cast<float>())) << "state " << i << " of " << dense.size();
}

TEST(SimoxDemo, TheChosenGraspIsForceClosureWhenReEvaluatedFromTheFile)
{
    const DemoRun& demo = demoRun();
    ASSERT_EQ(demo.run.status, 0) << demo.run.err;
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene((demo.out / "demo_trajectory.xml").string());
    VirtualRobot::ManipulationObjectPtr cup = scene->getManipulationObject("Cup");
    VirtualRobot::GraspSetPtr planned = cup->getGraspSet("DemoPlannedGrasps");
    ASSERT_TRUE(planned) << "the planned grasp set is written with the cup";
    const std::string name = demo.summary.at("grasp").at("name");
    VirtualRobot::GraspPtr grasp = planned->getGrasp(name);
    ASSERT_TRUE(grasp);
    EXPECT_NEAR(grasp->getQuality(), demo.summary.at("grasp").at("quality").get<double>(), 1e-4);
    // The hand alone (a clone of the robot), opened and put at the grasp, closed on the cup.
    VirtualRobot::RobotPtr hand = scene->getRobots().front()->clone();
    VirtualRobot::EndEffectorPtr eef = hand->getEndEffector("Hand");
    eef->openActors();
    hand->setGlobalPoseForRobotNode(eef->getTcp(), grasp->getTcpPoseGlobal(cup->getGlobalPose()));
    std::vector<VirtualRobot::EndEffector::ContactInfo> contacts = eef->closeActors(cup);
    const Eigen::Vector3f gcpZ = eef->getGCP()->getGlobalPose().block<3, 1>(0, 2);
    eef->addStaticPartContacts(cup, contacts, -gcpZ);
    GraspStudio::GraspQualityMeasureWrenchSpace measure(cup);
    measure.setContactPoints(contacts);
    EXPECT_TRUE(measure.isGraspForceClosure()) << measure.getReason();
    EXPECT_NEAR(measure.getGraspQuality(), grasp->getQuality(), 0.05 * grasp->getQuality() + 1e-4);
}

TEST(SimoxDemo, PicturesShowTheSceneAndTheGrasps)
{
    const DemoRun& demo = demoRun();
    ASSERT_EQ(demo.run.status, 0) << demo.run.err;
    if (!demo.summary.at("files").contains("picture"))
        GTEST_SKIP() << "no pictures (no offscreen rendering here)";
    const auto scene = simox::visualization::readPng((demo.out / "demo.png").string());
    const auto grasps = simox::visualization::readPng((demo.out / "demo_grasps.png").string());
    // Framed on the robot's motion and the cup: it covers a sensible share, not a speck.
    EXPECT_GT(coverage(scene), 0.15);
    EXPECT_LT(coverage(scene), 0.95);
    EXPECT_GT(coverage(grasps), 0.10);
}

TEST(SimoxDemo, TheSameSeedGivesTheSameTrajectory)
{
    const DemoRun& demo = demoRun();
    ASSERT_EQ(demo.run.status, 0) << demo.run.err;
    const fs::path again = scratch("again");
    const simox::test::ToolRun run = simox::test::runCommand(
        std::string(SIMOX_TOOL) + " demo --scene " + demoScene() + " --seed 3 --no-pictures --out " +
            again.string(),
        again);
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(readFile(again / "demo_trajectory.xml"), readFile(demo.out / "demo_trajectory.xml"));
}

TEST(SimoxDemo, TheSamePipelineRunsOnArmarIIIInTheKitchen)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    SIMOX_REQUIRE_SHARED("data/simox/environment/KIT_kitchen_sideboard.wrl");
    const fs::path out = scratch("armar");
    const simox::test::ToolRun run = simox::test::runCommand(
        std::string(SIMOX_TOOL) + " demo --armar --no-pictures --json --data-path " +
            simox::test::sharedPath("data/simox").string() + " --out " + out.string(),
        out);
    ASSERT_EQ(run.status, 0) << run.err;
    const json summary = json::parse(run.out.substr(run.out.find("\n{") + 1));
    EXPECT_GE(summary.at("path").at("states").get<int>(), 2);
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene((out / "demo_trajectory.xml").string());
    ASSERT_TRUE(scene->hasTrajectory("DemoToGrasp"));
    EXPECT_EQ(scene->getTrajectory("DemoToGrasp")->getRobotNodeSet()->getName(), "TorsoLeftArm");
    ASSERT_TRUE(scene->getManipulationObject("Vitalis")->getGraspSet("DemoPlannedGrasps"));
}
