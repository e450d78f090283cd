// The manual's CoinVisualization (3.2.4.1, 4.1.4): one shape per mesh, following joint motion,
// coordinate systems, and pictures of its graph equal to those of the DrawList.

#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Visualization/CoinVisualization/CoinVisualization.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/geometry/primitives.hpp>
#include <simox/math/pose.hpp>
#include <simox/plugins/coin/coin_offscreen.hpp>
#include <VirtualRobot/Visualization/SceneDrawing.h>

#include "render_test_support.hpp"

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTransform.h>

#include <gtest/gtest.h>

using namespace VirtualRobot;
using namespace simox::visualization;
using simox::test::findAll;

namespace
{

int nodesWithGeometry(const Robot& robot, SceneObject::VisualizationType mode)
{
    int n = 0;
    for (const VisualizationNodePtr& v : robot.getVisualizationNodes(mode))
        n += v->getTriMeshModel()->empty() ? 0 : 1;
    return n;
}

} // namespace

TEST(CoinVisualization, TheManualsRobotViewerCallsGiveOneShapePerMesh)
{
    RobotPtr robot = simox::test::loadDemoArm();
    for (SceneObject::VisualizationType mode : {SceneObject::Full, SceneObject::Collision})
    {
        // As in the manual's RobotViewer:
        std::shared_ptr<CoinVisualization> visualization =
            robot->getVisualization<CoinVisualization>(mode);
        SoNode* visualisationNode = visualization->getCoinVisualization();
        ASSERT_NE(visualisationNode, nullptr);
        SoSeparator* robotSep = new SoSeparator;
        robotSep->ref();
        robotSep->addChild(visualisationNode);

        const int meshes = nodesWithGeometry(*robot, mode);
        EXPECT_GT(meshes, 5);
        EXPECT_EQ(static_cast<int>(findAll(robotSep, SoIndexedFaceSet::getClassTypeId()).size()),
                  meshes);
        robotSep->unref(); // the visualization still holds its graph
        EXPECT_EQ(visualization->getCoinVisualization(), visualisationNode) << "built once, kept";
    }
}

TEST(CoinVisualization, ObjectsFromNodesWithTheirCoordinateSystems)
{
    // As in the manual's 4.1.4: new CoinVisualization(visus) for an obstacle.
    auto node = std::make_shared<VisualizationNode>(
        std::make_shared<simox::geometry::TriMesh>(
            simox::geometry::tessellate(simox::geometry::Box{100, 100, 100})),
        "Obstacle");
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    pose.block<3, 1>(0, 3) = Eigen::Vector3f(500, 0, 250);
    node->setGlobalPose(pose);
    node->showCoordinateSystem(true, 2.0f, "Obstacle frame");
    std::vector<VisualizationNodePtr> visus{node};
    std::shared_ptr<CoinVisualization> visualization0(new CoinVisualization(visus));

    SoNode* graph = visualization0->getCoinVisualization();
    EXPECT_EQ(findAll(graph, SoIndexedFaceSet::getClassTypeId()).size(), 1u);
    const std::vector<SoNode*> texts = findAll(graph, SoText2::getClassTypeId());
    ASSERT_EQ(texts.size(), 1u);
    EXPECT_STREQ(static_cast<SoText2*>(texts.front())->string[0].getString(), "Obstacle frame");
    const DrawList list = visualization0->toDrawList();
    ASSERT_EQ(list.frames.size(), 1u);
    EXPECT_DOUBLE_EQ(list.frames.front().length, 100.0) << "50 mm times the scaling 2";
    const auto* transform =
        static_cast<SoTransform*>(findAll(graph, SoTransform::getClassTypeId()).front());
    EXPECT_EQ(transform->translation.getValue(), SbVec3f(500, 0, 250));
}

TEST(CoinVisualization, FollowsJointMotionWithoutRebuilding)
{
    RobotPtr robot = simox::test::loadDemoArm();
    std::shared_ptr<CoinVisualization> visualization = robot->getVisualization<CoinVisualization>();
    SoNode* graph = visualization->getCoinVisualization();
    const SoNode* firstShape = findAll(graph, SoIndexedFaceSet::getClassTypeId()).front();

    robot->setJointValue("Joint2", 0.7f);
    EXPECT_EQ(visualization->getCoinVisualization(), graph);
    EXPECT_EQ(findAll(graph, SoIndexedFaceSet::getClassTypeId()).front(), firstShape)
        << "geometry kept";
    const DrawList now = visualization->toDrawList();
    const std::vector<SoNode*> transforms = findAll(graph, SoTransform::getClassTypeId());
    ASSERT_GE(transforms.size(), now.meshes.size()); // meshes first, then any frames
    for (std::size_t i = 0; i < now.meshes.size(); ++i)
    {
        const SbVec3f t = static_cast<SoTransform*>(transforms[i])->translation.getValue();
        const Eigen::Vector3d expected = now.meshes[i].pose.translation();
        EXPECT_NEAR(t[0], expected.x(), 1e-3) << now.meshes[i].name;
        EXPECT_NEAR(t[1], expected.y(), 1e-3) << now.meshes[i].name;
        EXPECT_NEAR(t[2], expected.z(), 1e-3) << now.meshes[i].name;
    }
}

TEST(CoinVisualization, ItsGraphRendersLikeTheRobotsDrawList)
{
    RobotPtr robot = simox::test::loadDemoArm();
    robot->setJointValue("Joint2", 0.3f);
    std::shared_ptr<CoinVisualization> visualization = robot->getVisualization<CoinVisualization>();
    DrawList list;
    DrawOptions options;
    options.declaredFrames = false; // the nodes' own coordinate systems are compared below
    addRobot(list, *robot, options);
    list.append(
        [&]
        {
            DrawList frames = visualization->toDrawList();
            frames.meshes.clear();
            return frames;
        }());
    RenderOptions render;
    render.width = 200;
    render.height = 150;
    const Camera camera = frameBox(bounds(list), 200.0 / 150.0);
    const Image ofGraph =
        simox::coin::renderOffscreen(*visualization->getCoinVisualization(), camera, render);
    const Image ofList = simox::coin::renderOffscreen(list, camera, render);
    EXPECT_GT(coverage(ofGraph, render.background), 0.02);
    EXPECT_GT(silhouetteIoU(ofGraph, ofList, render.background), 0.99);
}
