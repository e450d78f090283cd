// THE CROSS-BACKEND TEST: the same scene drawn by "osg" and "coin" (both created by name through
// the plugin registry, as `simox render --backend` does), same camera and size: their
// silhouettes must agree (intersection over union > 0.8).

#include <VirtualRobot/Scene.h>
#include <VirtualRobot/XML/SceneIO.h>
#include <VirtualRobot/Visualization/SceneDrawing.h>

#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace simox::visualization;

namespace
{

constexpr double kMinimumIoU = 0.8;

class BackendsAgree : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        ASSERT_TRUE(simox::test::hasVisualizationBackend("coin"));
        if (!simox::test::hasVisualizationBackend("osg"))
        {
#ifdef SIMOX_TEST_OSG_IS_BUILT
            FAIL()
                << "simox-visualization-osg is part of this build, but the registry cannot create "
                   "visualization plugin 'osg'";
#else
            GTEST_SKIP() << "the osg visualization plugin is not built (libopenscenegraph-dev), "
                            "nothing to compare coin with";
#endif
        }
        osg = simox::test::visualizationBackend("osg");
        coin = simox::test::visualizationBackend("coin");
    }

    /// Renders `list` with both backends from `direction` and returns their silhouettes' IoU.
    double iou(const DrawList& list, const Eigen::Vector3d& direction, const std::string& what)
    {
        RenderOptions options;
        options.width = 320;
        options.height = 240;
        const Camera camera = frameBox(bounds(list), 320.0 / 240.0, direction);
        const Image byOsg = osg->render(list, camera, options);
        const Image byCoin = coin->render(list, camera, options);
        const double osgShare = coverage(byOsg, options.background);
        const double coinShare = coverage(byCoin, options.background);
        EXPECT_GT(osgShare, 0.02) << what << ": osg drew (almost) nothing";
        EXPECT_GT(coinShare, 0.02) << what << ": coin drew (almost) nothing";
        const double agreement = silhouetteIoU(byOsg, byCoin, options.background);
        std::printf("[ osg/coin ] %s: IoU %.3f, coverage osg %.3f coin %.3f\n", what.c_str(),
                    agreement, osgShare, coinShare);
        if (agreement <= kMinimumIoU)
        {
            // Leave the pictures for whoever has to find out why.
            const std::string stem = std::string(SIMOX_BINARY_DIR) + "/render_coin_" + what;
            writePng(stem + "_osg.png", byOsg);
            writePng(stem + "_coin.png", byCoin);
        }
        return agreement;
    }

    std::shared_ptr<VisualizationBackend> osg;
    std::shared_ptr<VisualizationBackend> coin;
};

} // namespace

TEST_F(BackendsAgree, DemoSceneSilhouettes)
{
    const VirtualRobot::ScenePtr scene =
        VirtualRobot::SceneIO::loadScene(simox::test::projectFile("scenes/demo_scene.xml"));
    ASSERT_TRUE(scene);
    DrawList list;
    addScene(list, *scene);
    ASSERT_FALSE(list.meshes.empty());
    EXPECT_GT(iou(list, Eigen::Vector3d(1.0, -0.8, 0.6), "demo_scene"), kMinimumIoU);
    EXPECT_GT(iou(list, Eigen::Vector3d(-0.3, 1.0, 0.2), "demo_scene_side"), kMinimumIoU);
}

TEST_F(BackendsAgree, DemoArmCollisionModelSilhouettes)
{
    VirtualRobot::RobotPtr robot = simox::test::loadDemoArm();
    DrawList list;
    DrawOptions options;
    options.mode = VirtualRobot::SceneObject::Collision;
    addRobot(list, *robot, options);
    EXPECT_GT(iou(list, Eigen::Vector3d(1.0, -0.8, 0.6), "demo_arm_collision"), kMinimumIoU);
}

TEST_F(BackendsAgree, ArmarIIISilhouettes)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(
        simox::test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string());
    ASSERT_TRUE(robot);
    DrawList list;
    addRobot(list, *robot);
    EXPECT_GT(iou(list, Eigen::Vector3d(1.0, -0.8, 0.6), "armar3"), kMinimumIoU);
}
