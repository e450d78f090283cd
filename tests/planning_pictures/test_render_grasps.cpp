// Pictures of grasps (issue 14): the friction cones' geometry against hand-computed values, and
// `simox render OBJECT --grasps SET --eef ROBOT:EEF --contacts` as a user runs it (a picture that
// differs from the object alone and from the frames alone; its errors).
#include "shared_data.hpp"
#include "render_tool_support.hpp"

#include <VirtualRobot/Visualization/SceneDrawing.h>

#include <simox/core/exception.hpp>
#include <simox/visualization/image.hpp>

#include <gtest/gtest.h>

#include <cmath>

TEST(FrictionCones, SideLinesMakeTheHalfAngleAtanMuAboutTheApproachOutOfTheObject)
{
    VirtualRobot::EndEffector::ContactInfo contact;
    contact.contactPointObstacleGlobal = Eigen::Vector3f(10, 20, 30);
    contact.approachDirectionGlobal = Eigen::Vector3f(0, 0, -2); // the finger pushes down
    simox::visualization::DrawList list;
    simox::visualization::addFrictionCones(list, {contact}, 0.5, 40.0, 6);
    ASSERT_EQ(list.lines.size(), 2u); // the sides and the rim
    const auto& sides = list.lines[0];
    ASSERT_EQ(sides.points.size(), 12u); // 6 segments from the apex
    const Eigen::Vector3d apex(10, 20, 30), up(0, 0, 1);
    for (std::size_t k = 0; k < sides.points.size(); k += 2)
    {
        EXPECT_TRUE(sides.points[k].isApprox(apex));
        const Eigen::Vector3d edge = sides.points[k + 1] - apex;
        EXPECT_NEAR(edge.norm(), 40.0, 1e-9);
        // Out of the object (against the push), at atan(0.5) from the axis.
        EXPECT_NEAR(std::acos(edge.normalized().dot(up)), std::atan(0.5), 1e-9);
    }
    EXPECT_EQ(list.lines[1].points.size(), 7u); // the rim closes on itself
    EXPECT_TRUE(list.lines[1].points.front().isApprox(list.lines[1].points.back()));
    // No approach direction, no cone; bad arguments are refused.
    contact.approachDirectionGlobal.setZero();
    simox::visualization::DrawList none;
    simox::visualization::addFrictionCones(none, {contact});
    EXPECT_TRUE(none.lines.empty());
    EXPECT_THROW(simox::visualization::addFrictionCones(none, {contact}, -0.1), simox::Exception);
    EXPECT_THROW(simox::visualization::addFrictionCones(none, {contact}, 0.3, 10.0, 2), simox::Exception);
}

#ifdef SIMOX_TOOL

namespace
{
namespace fs = std::filesystem;
using simox::test::differingPixels;
using simox::test::runRenderTool;

std::string data(const std::string& relative) { return (simox::test::projectDataDir() / relative).string(); }

constexpr const char* kView = " --width 240 --height 180 --backend osg";

} // namespace

TEST(SimoxRenderGrasps, DrawsFramesHandsContactsAndCones)
{
    const simox::test::TempDir dir;
    const fs::path frames = dir.path / "frames.png", hands = dir.path / "hands.png";
    const std::string cup = data("objects/cup.xml");
    const simox::test::ToolRun run =
        runRenderTool(dir, "render " + cup + " --grasps all" + kView + " -o " + frames.string());
    SKIP_WITHOUT_GL(run);
    ASSERT_EQ(run.status, 0) << run.err;
    ASSERT_EQ(runRenderTool(dir, "render " + cup + " --grasps DemoHandGrasps --eef " +
                               data("robots/demo_arm/demo_arm.xml") + ":Hand --hands 1 --contacts" +
                               kView + " -o " + hands.string())
                  .status,
              0);
    const auto a = simox::visualization::readPng(frames.string());
    const auto b = simox::visualization::readPng(hands.string());
    EXPECT_GT(differingPixels(a, b), 500u) << "the hand, contacts and cones change the picture";
}

TEST(SimoxRenderGrasps, BadInputExitsTwo)
{
    const simox::test::TempDir dir;
    const std::string cup = data("objects/cup.xml");
    const auto unknownSet = runRenderTool(dir, "render " + cup + " --grasps Nope -o x.png");
    EXPECT_EQ(unknownSet.status, 2);
    EXPECT_NE(unknownSet.err.find("DemoHandGrasps"), std::string::npos) << unknownSet.err;
    const auto notAnObject = runRenderTool(dir, "render " + data("scenes/demo_scene.xml") + " --grasps all -o x.png");
    EXPECT_EQ(notAnObject.status, 2);
    const auto unknownEef = runRenderTool(dir, "render " + cup + " --grasps all --eef " +
                                             data("robots/demo_arm/demo_arm.xml") + ":Claw -o x.png");
    EXPECT_EQ(unknownEef.status, 2);
    EXPECT_NE(unknownEef.err.find("no end effector 'Claw'"), std::string::npos) << unknownEef.err;
    EXPECT_EQ(runRenderTool(dir, "render " + cup + " --contacts -o x.png").status, 2);
}

#endif
