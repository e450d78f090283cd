// SceneIO: every shipped scene, the manual's 3.1.11 scene, round trips and bad input (spec 8, 9,
// 11).

#include "pose_expectations.hpp"
#include "temp_dir.hpp"
#include "xml_file_text.hpp"

#include <shared_data.hpp>

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <vector>

namespace fs = std::filesystem;
using namespace VirtualRobot;
using simox::test::countTags;
using simox::test::expectLoadError;
using simox::test::lineOf;
using simox::test::readText;
using simox::test::withoutComments;

namespace
{
using simox::test::expectPoseNear;
using simox::test::TempDir;

const fs::path kScenes = simox::test::testDataDir() / "scenes";

SceneIO::LoadOptions quietOptions(RobotIO::RobotDescription description = RobotIO::eFull)
{
    SceneIO::LoadOptions options;
    options.robotDescription = description;
    options.warnings = [](const simox::Warning&) {};
    return options;
}



Eigen::Matrix4f translation(float x, float y, float z)
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 1>(0, 3) << x, y, z;
    return m;
}

/// The values of `attribute` on every `tag` start tag outside comments, in order.
std::vector<std::string> attributeValues(const std::string& text, const std::string& tag,
                                         const std::string& attribute)
{
    std::vector<std::string> values;
    const std::string clean = withoutComments(text);
    const std::regex start("<" + tag + "\\s[^>]*?\\b" + attribute + "\\s*=\\s*(['\"])(.*?)\\1",
                           std::regex::icase);
    for (auto it = std::sregex_iterator(clean.begin(), clean.end(), start);
         it != std::sregex_iterator(); ++it)
        values.push_back((*it)[2]);
    return values;
}

/// The .xml files a scene's <File> elements name, outside comments, in document order.
std::vector<std::string> referencedXmlFiles(const std::string& text)
{
    std::vector<std::string> files;
    const std::string clean = withoutComments(text);
    const std::regex file("<File[^>]*>([^<]*\\.xml)</", std::regex::icase);
    for (auto it = std::sregex_iterator(clean.begin(), clean.end(), file);
         it != std::sregex_iterator(); ++it)
        files.push_back((*it)[1]);
    return files;
}

bool existsBelowDataPathOrFolder(const std::string& name, const fs::path& folder)
{
    std::string relative = name;
    while (!relative.empty() && relative.front() == '/')
        relative.erase(relative.begin());
    return fs::is_regular_file(simox::test::sharedPath("data/simox") / relative) ||
           fs::is_regular_file(folder / relative);
}

class SharedData : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        RuntimeEnvironment::addDataPath(simox::test::sharedPath("data/simox").string(), true);
    }
};

} // namespace

// Every scene below scenes/ and environment/ loads with the counts of its text, or, when it
// names a robot or object file that the shared data does not ship, fails naming that file at
// the line of its <File>.
TEST_F(SharedData, EverySceneLoadsWithTheCountsOfItsText)
{
    SIMOX_REQUIRE_SHARED("data/simox/scenes");
    SIMOX_REQUIRE_SHARED("data/simox/environment");
    int loaded = 0, missing = 0;
    for (const char* folder : {"data/simox/scenes", "data/simox/environment"})
        for (const auto& entry : fs::recursive_directory_iterator(simox::test::sharedPath(folder)))
        {
            if (entry.path().extension() != ".xml")
                continue;
            const std::string text = readText(entry.path());
            if (countTags(text, "Scene") == 0)
                continue; // an object file, loaded by the object tests
            SCOPED_TRACE(entry.path().string());
            std::string absent;
            for (const std::string& f : referencedXmlFiles(text))
                if (absent.empty() && !existsBelowDataPathOrFolder(f, entry.path().parent_path()))
                    absent = f;
            if (!absent.empty())
            {
                expectLoadError(
                    [&] {
                        SceneIO::loadScene(entry.path().string(),
                                           quietOptions(RobotIO::eStructure));
                    },
                    entry.path(), lineOf(entry.path(), ">" + absent + "<"), absent);
                std::cout << "[ scene    ] " << entry.path().filename().string()
                          << ": names the absent file " << absent << ", fails as expected\n";
                ++missing;
                continue;
            }
            ScenePtr scene = SceneIO::loadScene(entry.path().string(), quietOptions());
            ASSERT_TRUE(scene);
            EXPECT_EQ(scene->getName(), attributeValues(text, "Scene", "name").at(0));
            EXPECT_EQ(scene->getRobots().size(), countTags(text, "Robot"));
            EXPECT_EQ(scene->getObstacles().size(), countTags(text, "Obstacle"));
            EXPECT_EQ(scene->getManipulationObjects().size(),
                      countTags(text, "ManipulationObject"));
            EXPECT_EQ(scene->getSceneObjectSets().size(), countTags(text, "SceneObjectSet"));
            EXPECT_EQ(scene->getTrajectories().size(), countTags(text, "Trajectory"));
            std::size_t configurations = 0, points = 0;
            for (const RobotPtr& r : scene->getRobots())
                configurations += scene->getRobotConfigs(r).size();
            for (const TrajectoryPtr& t : scene->getTrajectories())
                points += t->getNumberOfPoints();
            EXPECT_EQ(configurations, countTags(text, "Configuration"));
            EXPECT_EQ(points, countTags(text, "Point"));
            // Robot names are the scene's (quirk 9, fixed); the scene's node sets are added.
            const std::vector<std::string> robotNames = attributeValues(text, "Robot", "name");
            ASSERT_EQ(robotNames.size(), scene->getRobots().size());
            for (std::size_t i = 0; i < robotNames.size(); ++i)
                EXPECT_EQ(scene->getRobots()[i]->getName(), robotNames[i]);
            for (const std::string& set : attributeValues(text, "RobotNodeSet", "name"))
            {
                bool found = false;
                for (const RobotPtr& r : scene->getRobots())
                    found = found || r->hasRobotNodeSet(set);
                EXPECT_TRUE(found) << set;
            }
            for (const std::string& member : attributeValues(text, "SceneObject", "name"))
                EXPECT_TRUE(scene->getObstacle(member) || scene->getManipulationObject(member))
                    << member;
            std::cout << "[ scene    ] " << entry.path().filename().string() << ": "
                      << scene->getRobots().size() << " robots, " << scene->getObstacles().size()
                      << " obstacles, " << scene->getManipulationObjects().size() << " objects, "
                      << configurations << " configurations, " << points << " trajectory points\n";
            ++loaded;
        }
    EXPECT_GE(loaded, 3);
    EXPECT_GE(loaded + missing, 6);
}

// The scene of the manual's section 3.1.11 (tests/data/scenes/manual_3_1_11.xml).
TEST_F(SharedData, ManualScene3111)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    SIMOX_REQUIRE_SHARED("data/simox/objects/plate.xml");
    const fs::path file = kScenes / "manual_3_1_11.xml";
    ScenePtr scene = SceneIO::loadScene(file.string(), quietOptions());
    ASSERT_TRUE(scene);
    EXPECT_EQ(scene->getName(), "Armar3Scene");
    ASSERT_EQ(scene->getRobots().size(), 2u);
    RobotPtr armar3 = scene->getRobot("Armar3");
    RobotPtr armar3b = scene->getRobot("Armar3b");
    ASSERT_TRUE(armar3);
    ASSERT_TRUE(armar3b);
    EXPECT_NE(armar3, armar3b);
    EXPECT_EQ(armar3->getType(), "Armar3");
    EXPECT_EQ(armar3b->getType(), "Armar3");
    expectPoseNear(armar3->getGlobalPose(), translation(1000, 0, 0));
    expectPoseNear(armar3b->getGlobalPose(), Eigen::Matrix4f::Identity());
    // initConfig "start" is applied to Armar3 only.
    ASSERT_EQ(scene->getRobotConfigs(armar3).size(), 1u);
    EXPECT_TRUE(scene->getRobotConfigs(armar3b).empty());
    EXPECT_EQ(scene->getRobotConfigs(armar3)[0]->getName(), "start");
    EXPECT_NEAR(armar3->getRobotNode("Shoulder 1 L")->getJointValue(), -0.85f, 1e-6);
    EXPECT_NEAR(armar3->getRobotNode("Shoulder 2 R")->getJointValue(), 0.8f, 1e-6);
    EXPECT_NEAR(armar3->getRobotNode("Upperarm R")->getJointValue(), 0.85f, 1e-6);
    EXPECT_NEAR(armar3b->getRobotNode("Shoulder 1 L")->getJointValue(), 0.0f, 1e-6);

    // Box at (9000, 1500, 150), yaw 90 degrees; the visual is its collision model.
    ObstaclePtr box = scene->getObstacle("Box");
    ASSERT_TRUE(box);
    Eigen::Matrix4f boxPose = translation(9000, 1500, 150);
    boxPose.block<3, 3>(0, 0) << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    expectPoseNear(box->getGlobalPose(), boxPose, 1e-3, 1e-6);
    ASSERT_TRUE(box->getCollisionModel());
    ASSERT_TRUE(box->getVisualization());
    EXPECT_EQ(box->getCollisionModel()->getTriMeshModel(),
              box->getVisualization()->getTriMeshModel());

    // Plate from objects/plate.xml, at (-250, 0, 600) with roll 90, yaw 90: Rz(90) * Rx(90).
    ManipulationObjectPtr plate = scene->getManipulationObject("Plate");
    ASSERT_TRUE(plate);
    Eigen::Matrix4f platePose = translation(-250, 0, 600);
    platePose.block<3, 3>(0, 0) << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    expectPoseNear(plate->getGlobalPose(), platePose, 1e-3, 1e-6);
    const std::string plateText = readText(simox::test::sharedPath("data/simox/objects/plate.xml"));
    ASSERT_EQ(plate->getGraspSets().size(), countTags(plateText, "GraspSet"));
    EXPECT_EQ(plate->getGraspSets()[0]->getSize(), countTags(plateText, "Grasp"));
}

TEST(SceneIO, ReadsTheArmScene)
{
    ScenePtr scene = SceneIO::loadScene((kScenes / "arm_scene.xml").string(), quietOptions());
    ASSERT_EQ(scene->getRobots().size(), 1u);
    RobotPtr arm = scene->getRobot("LeftArm");
    ASSERT_TRUE(arm);
    EXPECT_EQ(arm->getType(), "TestArm3");
    // initConfig "ready": 45 degrees, -0.5 rad, 75 mm.
    EXPECT_NEAR(arm->getRobotNode("Joint1")->getJointValue(), M_PI / 4, 1e-6);
    EXPECT_NEAR(arm->getRobotNode("Joint2")->getJointValue(), -0.5, 1e-6);
    EXPECT_NEAR(arm->getRobotNode("Slider")->getJointValue(), 75, 1e-4);
    RobotConfigPtr ready = scene->getRobotConfig("LeftArm", "ready");
    ASSERT_TRUE(ready);
    EXPECT_EQ(ready->getTCPName(), "TCP");
    // The scene's node set, with the default kinematic root (the robot's root) and its tcp.
    RobotNodeSetPtr shoulder = arm->getRobotNodeSet("Shoulder");
    ASSERT_TRUE(shoulder);
    EXPECT_EQ(shoulder->getSize(), 2u);
    EXPECT_EQ(shoulder->getKinematicRoot()->getName(), "Base");
    EXPECT_EQ(shoulder->getTCP()->getName(), "Joint2");
    EXPECT_TRUE(arm->getRobotNodeSet("Arm"));
    // The base pose: (-500, 250, 10), yaw 90 degrees.
    Eigen::Matrix4f base = translation(-500, 250, 10);
    base.block<3, 3>(0, 0) << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    expectPoseNear(arm->getGlobalPose(), base);

    SceneObjectSetPtr environment = scene->getSceneObjectSet("Environment");
    ASSERT_TRUE(environment);
    ASSERT_EQ(environment->getSize(), 2u);
    EXPECT_EQ(environment->getSceneObject(0), scene->getObstacle("Floor"));
    EXPECT_EQ(environment->getSceneObject(1), scene->getManipulationObject("Box"));
    expectPoseNear(scene->getManipulationObject("Box")->getGlobalPose(), translation(400, 0, 20));

    TrajectoryPtr wave = scene->getTrajectory("Wave");
    ASSERT_TRUE(wave);
    EXPECT_EQ(wave->getRobotNodeSet(), shoulder);
    ASSERT_EQ(wave->getNumberOfPoints(), 3u);
    EXPECT_FLOAT_EQ(wave->getPoint(2)[1], -0.25f);
    TrajectoryPtr reach = scene->getTrajectory("Reach");
    ASSERT_TRUE(reach);
    EXPECT_EQ(reach->getDimension(), 3u);
    EXPECT_FLOAT_EQ(reach->getPoint(1)[2], 60.0f);
}

TEST(SceneIO, RoundTripWithConfigurationsAndTrajectories)
{
    TempDir dir;
    ScenePtr original = SceneIO::loadScene((kScenes / "arm_scene.xml").string(), quietOptions());
    // Move a joint away from every stored configuration: the save must keep it.
    RobotPtr arm = original->getRobot("LeftArm");
    arm->setJointValue("Slider", 33.0f);
    const fs::path saved = dir.path / "scene.xml";
    ASSERT_TRUE(SceneIO::saveScene(original, saved.string()));
    ScenePtr copy = SceneIO::loadScene(saved.string(), quietOptions());
    ASSERT_TRUE(copy);
    EXPECT_EQ(copy->getName(), original->getName());

    ASSERT_EQ(copy->getRobots().size(), 1u);
    RobotPtr armCopy = copy->getRobot("LeftArm");
    ASSERT_TRUE(armCopy);
    expectPoseNear(armCopy->getGlobalPose(), arm->getGlobalPose());
    for (const RobotNodePtr& n : arm->getRobotNodes())
    {
        EXPECT_NEAR(armCopy->getRobotNode(n->getName())->getJointValue(), n->getJointValue(), 1e-6)
            << n->getName();
        expectPoseNear(armCopy->getRobotNode(n->getName())->getGlobalPose(), n->getGlobalPose());
    }
    // Every configuration survives (plus the one that restores the moved joint).
    for (const RobotConfigPtr& c : original->getRobotConfigs(arm))
    {
        RobotConfigPtr d = copy->getRobotConfig("LeftArm", c->getName());
        ASSERT_TRUE(d) << c->getName();
        EXPECT_EQ(d->getNodeNames(), c->getNodeNames());
        EXPECT_EQ(d->getTCPName(), c->getTCPName());
        for (const std::string& node : c->getNodeNames())
            EXPECT_NEAR(d->getConfig(node), c->getConfig(node), 1e-6) << node;
    }
    EXPECT_EQ(copy->getRobotConfigs(armCopy).size(), original->getRobotConfigs(arm).size() + 1);
    // The node set added by the scene is written once, the robot file's own is not repeated.
    RobotNodeSetPtr shoulder = armCopy->getRobotNodeSet("Shoulder");
    ASSERT_TRUE(shoulder);
    EXPECT_EQ(shoulder->getTCP()->getName(), "Joint2");
    EXPECT_EQ(countTags(readText(saved), "RobotNodeSet"), 1u);

    ASSERT_EQ(copy->getObstacles().size(), original->getObstacles().size());
    ASSERT_EQ(copy->getManipulationObjects().size(), original->getManipulationObjects().size());
    for (const ObstaclePtr& o : original->getObstacles())
    {
        ASSERT_TRUE(copy->getObstacle(o->getName()));
        expectPoseNear(copy->getObstacle(o->getName())->getGlobalPose(), o->getGlobalPose());
    }
    for (const ManipulationObjectPtr& o : original->getManipulationObjects())
    {
        ManipulationObjectPtr c = copy->getManipulationObject(o->getName());
        ASSERT_TRUE(c);
        expectPoseNear(c->getGlobalPose(), o->getGlobalPose());
        EXPECT_EQ(c->getGraspSets().size(), o->getGraspSets().size());
    }
    ASSERT_EQ(copy->getSceneObjectSets().size(), 1u);
    EXPECT_EQ(copy->getSceneObjectSet("Environment")->getSize(), 2u);

    ASSERT_EQ(copy->getTrajectories().size(), original->getTrajectories().size());
    for (const TrajectoryPtr& t : original->getTrajectories())
    {
        TrajectoryPtr u = copy->getTrajectory(t->getName());
        ASSERT_TRUE(u) << t->getName();
        EXPECT_EQ(u->getRobotNodeSet()->getName(), t->getRobotNodeSet()->getName());
        ASSERT_EQ(u->getNumberOfPoints(), t->getNumberOfPoints());
        for (unsigned int i = 0; i < t->getNumberOfPoints(); ++i)
            EXPECT_TRUE(u->getPoint(i).isApprox(t->getPoint(i))) << t->getName() << " point " << i;
    }
    // Saving the copy again gives the same text.
    EXPECT_EQ(SceneIO::toXML(*copy), SceneIO::toXML(*original));
}

TEST(SceneIO, FromStringAndDimMismatchWarning)
{
    std::vector<simox::Warning> warnings;
    SceneIO::LoadOptions options;
    options.warnings = simox::collectingWarningSink(warnings);
    ScenePtr scene = SceneIO::createSceneFromString(
        "<Scene name='S'><Robot name='A'><File>robots/arm3.xml</File></Robot>"
        "<Trajectory Model='TestArm3' ModelNodeSet='Arm' dimension='7'><Point><c value='1'/><c "
        "value='2'/>"
        "<c value='3'/></Point></Trajectory></Scene>",
        kScenes.string(), options);
    ASSERT_EQ(scene->getTrajectories().size(), 1u);
    EXPECT_EQ(scene->getTrajectories()[0]->getName(), "Trajectory");
    bool dimWarning = false;
    for (const simox::Warning& w : warnings)
        dimWarning = dimWarning || w.message.find("dim=7") != std::string::npos;
    EXPECT_TRUE(dimWarning);
}

// Spec 11: each bad input names its file and line.
TEST(SceneIOBadInput, RobotWithoutFile)
{
    const fs::path f = kScenes / "bad" / "robot_without_file.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Robot name"), "Missing file definition");
}

TEST(SceneIOBadInput, UnknownInitConfig)
{
    const fs::path f = kScenes / "bad" / "unknown_init_config.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "initConfig="), "initConfig 'ready'");
}

TEST(SceneIOBadInput, SceneObjectSetWithUnknownObject)
{
    const fs::path f = kScenes / "bad" / "set_unknown_object.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "\"Ceiling\""), "<SceneObject name='Ceiling'>");
}

TEST(SceneIOBadInput, TrajectoryPointOfTheWrongSize)
{
    const fs::path f = kScenes / "bad" / "trajectory_point_size.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Point><c value=\"0\"/><c value=\"0\"/></Point>"),
                    "has 2 values, expected 3");
}

TEST(SceneIOBadInput, TrajectoryUnknownNodeSet)
{
    const fs::path f = kScenes / "bad" / "trajectory_unknown_set.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "<Trajectory"), "no RobotNodeSet <Legs>");
}

TEST(SceneIOBadInput, MissingRobotFile)
{
    const fs::path f = kScenes / "bad" / "missing_robot_file.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f, lineOf(f, "<File>"),
                    "Invalid robot file");
}

TEST(SceneIOBadInput, MissingObjectFile)
{
    const fs::path f = kScenes / "bad" / "missing_object_file.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f, lineOf(f, "<File>"),
                    "objects/no_such_cup.xml");
}

TEST(SceneIOBadInput, WrongRootCase)
{
    const fs::path f = kScenes / "bad" / "wrong_root_case.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f, lineOf(f, "<scene"),
                    "No <Scene> tag");
}

TEST(SceneIOBadInput, UnknownChild)
{
    const fs::path f = kScenes / "bad" / "unknown_child.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f, lineOf(f, "<Light"),
                    "XML node of type <Light> is not supported");
}

TEST(SceneIOBadInput, UnknownAttribute)
{
    const fs::path f = kScenes / "bad" / "unknown_attribute.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "version=\"2\""), "unknown attribute 'version'");
}

TEST(SceneIOBadInput, NodeSetWithUnknownNode)
{
    const fs::path f = kScenes / "bad" / "robot_node_set_unknown_node.xml";
    expectLoadError([&] { SceneIO::loadScene(f.string(), quietOptions()); }, f,
                    lineOf(f, "\"Elbow\""), "node <Elbow> is not present in the current robot");
}
