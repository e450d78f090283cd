// Robots drawn offscreen: the demo arm and ArmarIII cover a plausible share of the picture, a
// joint change changes pixels where that limb is (and nowhere far from it), every mode draws.
#include "osg_test_support.hpp"
#include "shared_data.hpp"

#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/Visualization/SceneDrawing.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace simox::visualization;
using simox::test::backend;

namespace
{

constexpr int kWidth = 320;
constexpr int kHeight = 240;
const simox::geometry::Color kWhite{1.0f, 1.0f, 1.0f, 1.0f};

RenderOptions smallPicture()
{
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.background = kWhite;
    return options;
}

DrawList drawRobot(const VirtualRobot::Robot& robot, VirtualRobot::SceneObject::VisualizationType mode)
{
    DrawList list;
    DrawOptions options;
    options.mode = mode;
    options.declaredFrames = false;
    addRobot(list, robot, options);
    return list;
}

/// The projected positions of `node` and every node below it.
void projectSubtree(const VirtualRobot::RobotNodePtr& node, const Camera& camera, std::vector<Eigen::Vector2d>& out)
{
    Eigen::Vector2d pixel;
    if (project(camera, kWidth, kHeight, node->getGlobalPose().block<3, 1>(0, 3).cast<double>(), pixel))
        out.push_back(pixel);
    for (const VirtualRobot::RobotNodePtr& child : node->getChildren())
        projectSubtree(child, camera, out);
}

/// Moves `jointName` by `delta` and checks the picture changes around the limb below it:
/// at least `minimumChanged` pixels change, and at least 90 % of them lie within `radius`
/// pixels of the limb's projected nodes (before or after the move). Returns the first picture.
Image expectChangeAroundLimb(VirtualRobot::Robot& robot, const std::string& jointName, float delta,
                            std::size_t minimumChanged, double radius)
{
    const VirtualRobot::RobotNodePtr joint = robot.getRobotNode(jointName);
    EXPECT_TRUE(joint) << jointName;
    if (!joint)
    {
        return Image{};
    }
    const DrawList before = drawRobot(robot, VirtualRobot::SceneObject::Full);
    // One camera for both pictures: the one framing the robot before the move.
    const Camera camera = frameBox(bounds(before), double(kWidth) / kHeight);
    std::vector<Eigen::Vector2d> limb;
    projectSubtree(joint, camera, limb);
    const Image first = backend().render(before, camera, smallPicture());

    robot.setJointValue(joint, joint->getJointValue() + delta);
    projectSubtree(joint, camera, limb);
    const Image second = backend().render(drawRobot(robot, VirtualRobot::SceneObject::Full), camera, smallPicture());

    const std::vector<std::uint8_t> changed = simox::test::changedPixels(first, second);
    const std::size_t changedCount = simox::test::count(changed);
    EXPECT_GE(changedCount, minimumChanged) << "moving " << jointName << " should change the picture";
    std::size_t near = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
        {
            if (!changed[static_cast<std::size_t>(y) * kWidth + x])
                continue;
            const Eigen::Vector2d p(x + 0.5, y + 0.5);
            for (const Eigen::Vector2d& q : limb)
            {
                if ((p - q).norm() <= radius)
                {
                    ++near;
                    break;
                }
            }
        }
    EXPECT_GE(static_cast<double>(near), 0.9 * static_cast<double>(changedCount))
        << near << " of " << changedCount << " changed pixels lie within " << radius << " px of the moved limb";
    // The far corners show background in both pictures.
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kWidth - 1, 0}, std::pair{0, kHeight - 1},
                               std::pair{kWidth - 1, kHeight - 1}})
    {
        EXPECT_FALSE(changed[static_cast<std::size_t>(y) * kWidth + x]) << "corner " << x << "," << y;
    }
    return first;
}

/// The demo arm bent like the demo scene's "home" (upright it is a thin column).
VirtualRobot::RobotPtr loadBentDemoArm()
{
    const VirtualRobot::RobotPtr robot =
        VirtualRobot::RobotIO::loadRobot((simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    robot->setJointValue("Joint2", 0.5f);
    robot->setJointValue("Joint4", 1.5708f);
    robot->setJointValue("Joint6", 1.5708f);
    return robot;
}

} // namespace

TEST(OsgRobots, DemoArmCoversAPlausibleShare)
{
    const VirtualRobot::RobotPtr robot = loadBentDemoArm();
    const DrawList list = drawRobot(*robot, VirtualRobot::SceneObject::Full);
    ASSERT_FALSE(list.meshes.empty());
    const Camera camera = frameBox(bounds(list), double(kWidth) / kHeight);
    const double share = coverage(backend().render(list, camera, smallPicture()), kWhite);
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.60);
}

TEST(OsgRobots, DemoArmElbowChangesPixelsAroundTheForearm)
{
    const VirtualRobot::RobotPtr robot = loadBentDemoArm();
    expectChangeAroundLimb(*robot, "Joint4", 0.6f, 200, 0.25 * kHeight);
}

TEST(OsgRobots, DemoArmEveryModeDraws)
{
    const VirtualRobot::RobotPtr robot = loadBentDemoArm();
    const DrawList full = drawRobot(*robot, VirtualRobot::SceneObject::Full);
    const Camera camera = frameBox(bounds(full), double(kWidth) / kHeight);
    const double fullShare = coverage(backend().render(full, camera, smallPicture()), kWhite);
    const Image shaded =
        backend().render(drawRobot(*robot, VirtualRobot::SceneObject::Collision), camera, smallPicture());
    const Image wire =
        backend().render(drawRobot(*robot, VirtualRobot::SceneObject::CollisionData), camera, smallPicture());
    EXPECT_GT(fullShare, 0.05);
    EXPECT_GT(coverage(shaded, kWhite), 0.05);
    EXPECT_GT(coverage(wire, kWhite), 0.01);
    // The wireframe lies on the collision model's silhouette (edges may poke out by a pixel),
    // and it is a different picture (lines, not lit faces).
    const std::vector<std::uint8_t> shadedMask = silhouette(shaded, kWhite);
    const std::vector<std::uint8_t> wireMask = silhouette(wire, kWhite);
    std::size_t outside = 0;
    for (std::size_t i = 0; i < wireMask.size(); ++i)
    {
        outside += (wireMask[i] && !shadedMask[i]) ? 1 : 0;
    }
    EXPECT_LT(static_cast<double>(outside), 0.15 * static_cast<double>(simox::test::count(wireMask)));
    EXPECT_GT(simox::test::count(simox::test::changedPixels(shaded, wire)), 500u);
}

TEST(OsgRobots, ArmarIIIFullAndCollisionRenderAndTheLeftShoulderMovesTheLeftArm)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    const VirtualRobot::RobotPtr robot =
        VirtualRobot::RobotIO::loadRobot(simox::test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string());
    const DrawList full = drawRobot(*robot, VirtualRobot::SceneObject::Full);
    if (full.meshes.empty())
    {
        // Its meshes are Open Inventor files: without an .iv mesh loader (the coin plugin) the
        // robot loads without geometry (with warnings) and there is nothing to draw.
        ASSERT_FALSE(simox::test::pluginBuilt("mesh-loader", "coin"))
            << "the coin mesh-loader plugin is part of this build, yet ArmarIII loaded without meshes";
        SIMOX_SKIP_OR_FAIL("ArmarIII has no meshes here: no .iv mesh loader (coin plugin) in this build");
    }
    ASSERT_GT(full.meshes.size(), 30u);
    const Camera camera = frameBox(bounds(full), double(kWidth) / kHeight);
    const double collisionShare = coverage(
        backend().render(drawRobot(*robot, VirtualRobot::SceneObject::Collision), camera, smallPicture()), kWhite);
    EXPECT_GT(collisionShare, 0.05);
    EXPECT_LT(collisionShare, 0.60);
    // Renders the full model at the start pose (the same camera: frameBox of the same bounds).
    const Image fullPicture = expectChangeAroundLimb(*robot, "Shoulder 1 L", 0.8f, 100, 0.2 * kHeight);
    const double share = coverage(fullPicture, kWhite);
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.60);
}
