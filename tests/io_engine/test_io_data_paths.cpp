// simox::io resolves relative names through LoadOptions::dataPaths alone: a file reachable only
// through a data path loads when the path is given, and fails naming the file when it is not.

#include <simox/core/exception.hpp>
#include <simox/io/object_reader.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/io/scene_reader.hpp>

#include "shared_data.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using simox::io::LoadOptions;
using simox::io::ObjectKind;

namespace
{
// Names below tests/data that do not exist relative to the test's working directory.
const std::string kRobot = "scenes/robots/arm3.xml";
const std::string kObject = "objects/box_with_grasps.xml";
const std::string kScene = "scenes/arm_scene.xml";

LoadOptions optionsWith(std::vector<fs::path> dataPaths, std::vector<simox::Warning>& warnings)
{
    LoadOptions options;
    options.dataPaths = std::move(dataPaths);
    options.warnings = simox::collectingWarningSink(warnings);
    return options;
}

// What `load` throws (a test failure when it throws nothing).
template <typename Load>
simox::Exception thrownBy(Load load)
{
    try
    {
        load();
    }
    catch (const simox::Exception& e)
    {
        return e;
    }
    ADD_FAILURE() << "expected a simox::Exception";
    return simox::Exception("nothing thrown");
}

class IoDataPaths : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        for (const std::string& name : {kRobot, kObject, kScene})
            ASSERT_FALSE(fs::exists(name)) << name << " exists in the working directory "
                                           << fs::current_path() << ": the test needs it not to";
    }
    std::vector<simox::Warning> warnings;
};
} // namespace

TEST(FindDataFile, TriesTheNameAsGivenThenEachDataPathInOrder)
{
    simox::test::TempDir first, second;
    fs::create_directories(first.path / "robots");
    fs::create_directories(second.path / "robots");
    first.write("robots/a.xml", "<Robot/>");
    second.write("robots/a.xml", "<Robot/>");
    second.write("robots/b.xml", "<Robot/>");
    const std::vector<fs::path> paths{first.path, second.path};

    EXPECT_EQ(simox::io::findDataFile("robots/a.xml", paths), (first.path / "robots/a.xml").lexically_normal());
    EXPECT_EQ(simox::io::findDataFile("/robots/b.xml", paths), (second.path / "robots/b.xml").lexically_normal());
    EXPECT_EQ(simox::io::findDataFile("robots/c.xml", paths), std::nullopt);
    EXPECT_EQ(simox::io::findDataFile("", paths), std::nullopt);
    // A file that exists as given wins over the data paths, and comes back absolute.
    const std::string direct = (second.path / "robots/b.xml").string();
    EXPECT_EQ(simox::io::findDataFile(direct, {first.path}), fs::path(direct));
}

TEST_F(IoDataPaths, RobotIsFoundThroughADataPathOnly)
{
    const auto model =
        simox::io::loadRobotModel(kRobot, optionsWith({simox::test::testDataDir()}, warnings));
    ASSERT_NE(model, nullptr);
    EXPECT_EQ(model->type(), "TestArm3");
    EXPECT_EQ(fs::path(model->filename()), (simox::test::testDataDir() / kRobot).lexically_normal());
}

TEST_F(IoDataPaths, RobotNotFoundWithoutTheDataPathNamesTheFile)
{
    const simox::Exception e =
        thrownBy([&] { simox::io::loadRobotModel(kRobot, optionsWith({}, warnings)); });
    EXPECT_EQ(e.file(), kRobot);
    EXPECT_EQ(std::string(e.what()),
              kRobot + ":0: cannot open robot file: no such file (also searched the data paths)");
}

TEST_F(IoDataPaths, ObjectIsFoundThroughADataPathAndLoadsItsMesh)
{
    const simox::io::ObjectSpec box = simox::io::loadObject(
        kObject, ObjectKind::ManipulationObject, optionsWith({simox::test::testDataDir()}, warnings));
    EXPECT_EQ(box.name, "TestBox");
    EXPECT_EQ(box.graspSets.size(), 2u);
    EXPECT_TRUE(box.visualization.hasMesh()) << "the built-in STL loader reads the box";
    EXPECT_EQ(box.collision.mesh, box.visualization.mesh);
    EXPECT_TRUE(warnings.empty()) << warnings.front().toString();
}

TEST_F(IoDataPaths, ObjectNotFoundNamesTheFileAndTheKind)
{
    const simox::Exception e = thrownBy(
        [&] { simox::io::loadObject(kObject, ObjectKind::Obstacle, optionsWith({}, warnings)); });
    EXPECT_EQ(e.file(), kObject);
    EXPECT_EQ(e.message(), "cannot open Obstacle file: no such file (also searched the data paths)");
}

TEST_F(IoDataPaths, SceneIsFoundThroughADataPath)
{
    const simox::io::SceneSpec scene =
        simox::io::loadScene(kScene, optionsWith({simox::test::testDataDir()}, warnings));
    EXPECT_EQ(scene.name, "ArmScene");
    ASSERT_EQ(scene.robots.size(), 1u);
    EXPECT_EQ(scene.robots[0].sceneNodeSets, std::vector<std::string>{"Shoulder"});
    ASSERT_EQ(scene.trajectories.size(), 2u);
    EXPECT_EQ(scene.trajectories[0].robotType, "TestArm3");
    EXPECT_EQ(scene.trajectories[0].dimension, 2u);

    const simox::Exception e =
        thrownBy([&] { simox::io::loadScene(kScene, optionsWith({}, warnings)); });
    EXPECT_EQ(e.message(), "cannot open scene file: no such file (also searched the data paths)");
}

TEST_F(IoDataPaths, FilesNamedInASceneResolveThroughTheDataPaths)
{
    simox::test::TempDir dir;
    const std::string sceneFile = dir.write("scene.xml", R"(<Scene name="Elsewhere">
    <Robot name="Arm">
        <File>)" + kRobot + R"(</File>
    </Robot>
    <ManipulationObject name="Box">
        <File>)" + kObject + R"(</File>
    </ManipulationObject>
</Scene>
)");
    const simox::io::SceneSpec scene =
        simox::io::loadScene(sceneFile, optionsWith({simox::test::testDataDir()}, warnings));
    ASSERT_EQ(scene.robots.size(), 1u);
    EXPECT_EQ(scene.robots[0].model->type(), "TestArm3");
    ASSERT_EQ(scene.manipulationObjects.size(), 1u);
    EXPECT_EQ(scene.manipulationObjects[0].name, "Box");
    EXPECT_EQ(scene.manipulationObjects[0].graspSets.size(), 2u);

    // Without the data path the robot's <File> (line 3) is reported, not found.
    const simox::Exception e =
        thrownBy([&] { simox::io::loadScene(sceneFile, optionsWith({}, warnings)); });
    EXPECT_EQ(fs::path(e.file()), fs::path(sceneFile));
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.message().find("'" + kRobot + "' not found"), std::string::npos) << e.what();
}

TEST_F(IoDataPaths, SharedSimoxDataLoadsThroughItsDataPath)
{
    SIMOX_REQUIRE_SHARED("data/simox/scenes/examples/GraspRrt/planning.xml");
    LoadOptions options = optionsWith({simox::test::sharedPath("data/simox")}, warnings);
    options.robotDescription = simox::io::RobotDescription::Structure;

    const auto armar = simox::io::loadRobotModel("robots/ArmarIII/ArmarIII.xml", options);
    EXPECT_GT(armar->numberOfNodes(), 50u);

    // The scene's robot and object files are named relative to the data path, not the scene.
    const simox::io::SceneSpec scene =
        simox::io::loadScene("scenes/examples/GraspRrt/planning.xml", options);
    ASSERT_EQ(scene.robots.size(), 1u);
    EXPECT_EQ(scene.robots[0].name, "Armar-III");
    EXPECT_EQ(scene.robots[0].model->numberOfNodes(), armar->numberOfNodes());
    EXPECT_FALSE(scene.obstacles.empty());
}
