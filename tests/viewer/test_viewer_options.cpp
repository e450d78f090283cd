// The viewer's command line.

#include "viewer_options.hpp"

#include <gtest/gtest.h>

namespace
{

using simox::viewer::parseViewerOptions;
using simox::viewer::UsageError;
using simox::viewer::ViewSettings;

TEST(ViewerOptions, ScreenshotWithSizeAndJoints)
{
    const auto options =
        parseViewerOptions({"robot.xml", "--screenshot", "out.png", "--width", "320", "--height",
                            "200", "--set", "Joint2=0.5", "--set", "J=-1e-1"});
    EXPECT_EQ(options.file, "robot.xml");
    ASSERT_TRUE(options.screenshot.has_value());
    EXPECT_EQ(*options.screenshot, "out.png");
    EXPECT_EQ(options.width, 320);
    EXPECT_EQ(options.height, 200);
    ASSERT_EQ(options.jointValues.size(), 2u);
    EXPECT_EQ(options.jointValues[0].first, "Joint2");
    EXPECT_FLOAT_EQ(options.jointValues[0].second, 0.5f);
    EXPECT_EQ(options.jointValues[1].first, "J");
    EXPECT_FLOAT_EQ(options.jointValues[1].second, -0.1f);
}

TEST(ViewerOptions, DisplayFlags)
{
    const auto options = parseViewerOptions({"scene.xml", "--mode", "collisiondata", "--frames",
                                             "--hand", "--camera", "1", "2", "3", "4", "5", "6"});
    EXPECT_EQ(options.settings.drawing.mode, VirtualRobot::SceneObject::CollisionData);
    EXPECT_TRUE(options.settings.drawing.allFrames);
    EXPECT_EQ(options.settings.graspSet, ViewSettings::kAllGraspSets);
    EXPECT_TRUE(options.settings.showHand);
    ASSERT_TRUE(options.camera.has_value());
    EXPECT_EQ(options.camera->first, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(options.camera->second, Eigen::Vector3d(4, 5, 6));
}

TEST(ViewerOptions, Mistakes)
{
    EXPECT_THROW(parseViewerOptions({"a.xml", "--width", "ten"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--width", "8"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--set", "Joint2"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--set", "Joint2=abc"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--mode", "pretty"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "b.xml"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"--screenshot", "out.png"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--camera", "1", "2", "3", "1", "2", "3"}),
                 UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--frobnicate"}), UsageError);
    EXPECT_THROW(parseViewerOptions({"a.xml", "--height"}), UsageError);
}

} // namespace
