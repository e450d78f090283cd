// The engine's writers produce what its readers read back to the same description, with no
// facade involved: robots, objects with grasp sets, scenes with configurations, scene node sets,
// object sets and trajectories.

#include <simox/io/object_reader.hpp>
#include <simox/io/object_writer.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/io/robot_writer.hpp>
#include <simox/io/scene_reader.hpp>
#include <simox/io/scene_writer.hpp>
#include <simox/model/robot_data.hpp>

#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <vector>

using simox::io::LoadOptions;
using simox::io::ObjectKind;

namespace
{
LoadOptions testDataOptions(std::vector<simox::Warning>& warnings)
{
    LoadOptions options;
    options.dataPaths = {simox::test::testDataDir()};
    options.warnings = simox::collectingWarningSink(warnings);
    return options;
}
} // namespace

TEST(IoRoundTrip, RobotWrittenAndReadBackHasTheSameNodesAndLimits)
{
    std::vector<simox::Warning> warnings;
    const LoadOptions options = testDataOptions(warnings);
    const auto model = simox::io::loadRobotModel("scenes/robots/arm3.xml", options);
    const std::string xml = simox::io::writeRobot(*model, simox::model::RobotData(*model));
    const auto again = simox::io::loadRobotModelFromString(xml, "", options);
    ASSERT_EQ(again->numberOfNodes(), model->numberOfNodes());
    for (simox::model::NodeIndex i = 0; i < static_cast<simox::model::NodeIndex>(model->numberOfNodes()); ++i)
    {
        EXPECT_EQ(again->node(i).name, model->node(i).name);
        EXPECT_EQ(again->node(i).joint.type, model->node(i).joint.type);
        EXPECT_DOUBLE_EQ(again->node(i).joint.limits.lo, model->node(i).joint.limits.lo);
        EXPECT_DOUBLE_EQ(again->node(i).joint.limits.hi, model->node(i).joint.limits.hi);
        EXPECT_TRUE(again->node(i).localTransform.isApprox(model->node(i).localTransform, 1e-12));
    }
}

TEST(IoRoundTrip, ObjectWithGraspSetsWrittenAndReadBackIsTheSame)
{
    std::vector<simox::Warning> warnings;
    const LoadOptions options = testDataOptions(warnings);
    const simox::io::ObjectSpec box =
        simox::io::loadObject("objects/box_with_grasps.xml", ObjectKind::ManipulationObject, options);
    const std::string xml = simox::io::writeObjectDocument(box);
    const simox::io::ObjectSpec again =
        simox::io::loadObjectFromString(xml, "", ObjectKind::ManipulationObject, options);
    EXPECT_EQ(again.name, box.name);
    EXPECT_TRUE(again.globalPose.isApprox(box.globalPose, 1e-12));
    EXPECT_DOUBLE_EQ(again.physics.massKg, box.physics.massKg);
    ASSERT_TRUE(again.visualization.hasMesh());
    EXPECT_EQ(again.visualization.mesh->vertices.size(), box.visualization.mesh->vertices.size());
    ASSERT_EQ(again.graspSets.size(), box.graspSets.size());
    for (std::size_t s = 0; s < box.graspSets.size(); ++s)
    {
        const simox::io::GraspSetSpec& a = again.graspSets[s];
        const simox::io::GraspSetSpec& b = box.graspSets[s];
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.robotType, b.robotType);
        EXPECT_EQ(a.endEffector, b.endEffector);
        ASSERT_EQ(a.grasps.size(), b.grasps.size());
        for (std::size_t g = 0; g < b.grasps.size(); ++g)
        {
            EXPECT_EQ(a.grasps[g].name, b.grasps[g].name);
            EXPECT_DOUBLE_EQ(a.grasps[g].quality, b.grasps[g].quality);
            EXPECT_TRUE(a.grasps[g].objectInTcp.isApprox(b.grasps[g].objectInTcp, 1e-12));
            EXPECT_EQ(a.grasps[g].configuration.has_value(), b.grasps[g].configuration.has_value());
        }
    }
    // The writer leaves an obstacle's grasp sets out: an <Obstacle> has none.
    simox::io::ObjectSpec obstacle = box;
    obstacle.kind = ObjectKind::Obstacle;
    EXPECT_EQ(simox::io::writeObject(obstacle).find("<GraspSet"), std::string::npos);
}

TEST(IoRoundTrip, SceneWrittenAndReadBackIsTheSame)
{
    std::vector<simox::Warning> warnings;
    const LoadOptions options = testDataOptions(warnings);
    const simox::io::SceneSpec scene = simox::io::loadScene("scenes/arm_scene.xml", options);
    const std::string xml = simox::io::writeScene(scene, options.warnings);
    const simox::io::SceneSpec again = simox::io::loadSceneFromString(xml, "", options);

    EXPECT_EQ(again.name, scene.name);
    ASSERT_EQ(again.robots.size(), scene.robots.size());
    const simox::io::SceneRobotSpec& a = again.robots[0];
    const simox::io::SceneRobotSpec& b = scene.robots[0];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.model->filename(), b.model->filename());
    EXPECT_EQ(a.initConfig, b.initConfig);
    EXPECT_EQ(a.sceneNodeSets, b.sceneNodeSets);
    EXPECT_TRUE(a.globalPose.isApprox(b.globalPose, 1e-12));
    ASSERT_EQ(a.configurations.size(), b.configurations.size());
    for (std::size_t i = 0; i < b.configurations.size(); ++i)
    {
        EXPECT_EQ(a.configurations[i].name, b.configurations[i].name);
        EXPECT_EQ(a.configurations[i].values, b.configurations[i].values);
    }
    ASSERT_EQ(again.obstacles.size(), scene.obstacles.size());
    ASSERT_EQ(again.manipulationObjects.size(), scene.manipulationObjects.size());
    EXPECT_EQ(again.manipulationObjects[0].graspSets.size(), scene.manipulationObjects[0].graspSets.size());
    ASSERT_EQ(again.sceneObjectSets.size(), scene.sceneObjectSets.size());
    EXPECT_EQ(again.sceneObjectSets[0].members, scene.sceneObjectSets[0].members);
    ASSERT_EQ(again.trajectories.size(), scene.trajectories.size());
    for (std::size_t i = 0; i < scene.trajectories.size(); ++i)
    {
        EXPECT_EQ(again.trajectories[i].name, scene.trajectories[i].name);
        EXPECT_EQ(again.trajectories[i].nodeSet, scene.trajectories[i].nodeSet);
        EXPECT_EQ(again.trajectories[i].points, scene.trajectories[i].points);
    }
}
