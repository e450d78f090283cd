// The scene graph toSceneGraph() builds (what the Qt viewer shows), without any GL context.
#include "osg_test_support.hpp"

#include <simox/plugins/osg/osg_scene_graph.hpp>
#include <VirtualRobot/Visualization/OSGVisualization/OSGVisualization.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include "shared_data.hpp"

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/MatrixTransform>

#include <gtest/gtest.h>

using namespace simox::visualization;

namespace
{

osg::MatrixTransform* itemAt(osg::Node& graph, unsigned int i)
{
    return dynamic_cast<osg::MatrixTransform*>(graph.asGroup()->getChild(i));
}

Eigen::Vector3d translationOf(const osg::MatrixTransform& transform)
{
    const osg::Vec3d t = transform.getMatrix().getTrans();
    return {t.x(), t.y(), t.z()};
}

} // namespace

TEST(OsgSceneGraph, OneTransformPerItemAndOneGeodePerMesh)
{
    const auto box = simox::test::boxMesh({10.0f, 20.0f, 30.0f});
    DrawList list;
    for (int i = 0; i < 3; ++i)
    {
        MeshItem item;
        item.mesh = box; // the same mesh three times: built once
        item.pose = Eigen::Translation3d(100.0 * i, 0.0, 0.0) * Eigen::Isometry3d::Identity();
        list.meshes.push_back(item);
    }
    list.frames.push_back(FrameItem{});
    list.points.push_back(PointItem{});
    LineItem line;
    line.points = {{0, 0, 0}, {1, 1, 1}};
    list.lines.push_back(line);

    const osg::ref_ptr<osg::Node> graph = simox::osgviz::toSceneGraph(list);
    ASSERT_TRUE(graph->asGroup());
    ASSERT_EQ(graph->asGroup()->getNumChildren(), 6u);
    for (unsigned int i = 0; i < 6; ++i)
    {
        ASSERT_TRUE(itemAt(*graph, i)) << "item " << i << " is a transform";
    }
    EXPECT_EQ(itemAt(*graph, 0)->getChild(0), itemAt(*graph, 2)->getChild(0)) << "one geode for one TriMesh";
    EXPECT_TRUE(translationOf(*itemAt(*graph, 2)).isApprox(Eigen::Vector3d(200.0, 0.0, 0.0)));
    // 12 triangles, one material: one geometry of 36 vertices (flat normals need their own vertices).
    const osg::Geode* geode = itemAt(*graph, 0)->getChild(0)->asGeode();
    ASSERT_TRUE(geode);
    ASSERT_EQ(geode->getNumDrawables(), 1u);
    EXPECT_EQ(geode->getDrawable(0)->asGeometry()->getVertexArray()->getNumElements(), 36u);
}

TEST(OsgSceneGraph, PerTriangleMaterialsBecomeOneGeometryEach)
{
    auto mesh = std::make_shared<simox::geometry::TriMesh>(*simox::test::boxMesh({10.0f, 10.0f, 10.0f}));
    mesh->materials.resize(2);
    mesh->triangleMaterial.assign(12, 0);
    mesh->triangleMaterial[5] = 1;
    DrawList list;
    MeshItem item;
    item.mesh = mesh;
    list.meshes.push_back(item);
    const osg::ref_ptr<osg::Node> graph = simox::osgviz::toSceneGraph(list);
    const osg::Geode* geode = itemAt(*graph, 0)->getChild(0)->asGeode();
    ASSERT_EQ(geode->getNumDrawables(), 2u);
    EXPECT_EQ(geode->getDrawable(0)->asGeometry()->getVertexArray()->getNumElements(), 33u);
    EXPECT_EQ(geode->getDrawable(1)->asGeometry()->getVertexArray()->getNumElements(), 3u);
}

TEST(OsgSceneGraph, UpdateTransformsMovesItemsAndRefusesOtherContent)
{
    DrawList list;
    MeshItem item;
    item.mesh = simox::test::boxMesh({10.0f, 10.0f, 10.0f});
    list.meshes.push_back(item);
    list.frames.push_back(FrameItem{});
    const osg::ref_ptr<osg::Node> graph = simox::osgviz::toSceneGraph(list);
    const osg::Node* geodeBefore = itemAt(*graph, 0)->getChild(0);

    list.meshes[0].pose.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
    list.frames[0].pose.translation() = Eigen::Vector3d(-5.0, 0.0, 0.0);
    ASSERT_TRUE(simox::osgviz::updateTransforms(*graph, list));
    EXPECT_TRUE(translationOf(*itemAt(*graph, 0)).isApprox(Eigen::Vector3d(1.0, 2.0, 3.0)));
    EXPECT_TRUE(translationOf(*itemAt(*graph, 1)).isApprox(Eigen::Vector3d(-5.0, 0.0, 0.0)));
    EXPECT_EQ(itemAt(*graph, 0)->getChild(0), geodeBefore) << "no geometry rebuilt";

    list.points.push_back(PointItem{});
    EXPECT_FALSE(simox::osgviz::updateTransforms(*graph, list));
    EXPECT_TRUE(translationOf(*itemAt(*graph, 0)).isApprox(Eigen::Vector3d(1.0, 2.0, 3.0))) << "unchanged";
}

TEST(OsgSceneGraph, ApplyCameraMapsTheSimoxCameraToOsgEyeSpace)
{
    const Camera camera = lookAt({1000.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    osg::ref_ptr<osg::Camera> target = new osg::Camera;
    simox::osgviz::applyCamera(*target, camera, 640, 480);
    // OSG eye space looks along -z with +y up: the looked-at point is 1000 mm in front, a point
    // above it (world +z) is at eye +y.
    const osg::Vec3d center = osg::Vec3d(0.0, 0.0, 0.0) * target->getViewMatrix();
    EXPECT_NEAR(center.z(), -1000.0, 1e-9);
    EXPECT_NEAR(center.x(), 0.0, 1e-9);
    const osg::Vec3d above = osg::Vec3d(0.0, 0.0, 100.0) * target->getViewMatrix();
    EXPECT_NEAR(above.y(), 100.0, 1e-9);
    double fovy = 0, aspect = 0, zNear = 0, zFar = 0;
    ASSERT_TRUE(target->getProjectionMatrixAsPerspective(fovy, aspect, zNear, zFar));
    EXPECT_NEAR(fovy, camera.verticalFieldOfViewDegrees, 1e-6);
    EXPECT_NEAR(aspect, 640.0 / 480.0, 1e-9);
    EXPECT_NEAR(zNear, camera.nearPlane, 1e-6 * camera.nearPlane);
    EXPECT_NEAR(zFar, camera.farPlane, 1e-6 * camera.farPlane);
}

TEST(OsgVisualization, FollowsTheNodesPoses)
{
    auto node = std::make_shared<VirtualRobot::VisualizationNode>(simox::test::boxMesh({10.0f, 10.0f, 10.0f}), "box");
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    pose(0, 3) = 7.0f;
    node->setGlobalPose(pose);
    const auto visualization = VirtualRobot::OSGVisualization::create({node});
    osg::ref_ptr<osg::Node> graph = visualization->getOSGVisualization();
    ASSERT_TRUE(graph);
    EXPECT_TRUE(translationOf(*itemAt(*graph, 0)).isApprox(Eigen::Vector3d(7.0, 0.0, 0.0)));
    pose(1, 3) = -4.0f;
    node->setGlobalPose(pose);
    visualization->update();
    EXPECT_EQ(visualization->getOSGVisualization(), graph.get()) << "the same graph, moved";
    EXPECT_TRUE(translationOf(*itemAt(*graph, 0)).isApprox(Eigen::Vector3d(7.0, -4.0, 0.0)));
    // A node that starts showing its axes: the items change, rebuilt below the same group.
    node->showCoordinateSystem(true, 2.0f, "box");
    visualization->update();
    EXPECT_EQ(graph->asGroup()->getNumChildren(), 2u);
}

TEST(OsgVisualization, TheManualsRobotViewerOsgSnippet)
{
    // Manual 3.2.4.2: robot->getVisualization<OSGVisualization>(visuMode)->getOSGVisualization().
    const VirtualRobot::RobotPtr robot =
        VirtualRobot::RobotIO::loadRobot((simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string());
    const auto visualization = robot->getVisualization<VirtualRobot::OSGVisualization>(VirtualRobot::SceneObject::Full);
    osg::ref_ptr<osg::Group> osgRobot = new osg::Group;
    osg::Node* visualisationNode = visualization->getOSGVisualization();
    osgRobot->addChild(visualisationNode);
    ASSERT_GT(visualization->getNumberOfNodes(), 0u);
    // One transform per visualization node (and one per declared frame, after them).
    ASSERT_GE(visualisationNode->asGroup()->getNumChildren(), visualization->getNumberOfNodes());
    // The transform of the flange's mesh follows a joint change after update().
    const VirtualRobot::RobotNodePtr joint = robot->getRobotNode("Joint1");
    const std::vector<VirtualRobot::VisualizationNodePtr>& nodes = visualization->getVisualizationNodes();
    const Eigen::Vector3d before = translationOf(*itemAt(*visualisationNode, static_cast<unsigned int>(nodes.size() - 1)));
    robot->setJointValue(joint, 1.0f);
    visualization->update();
    const Eigen::Vector3d after = translationOf(*itemAt(*visualisationNode, static_cast<unsigned int>(nodes.size() - 1)));
    const Eigen::Vector3d expected = nodes.back()->getGlobalPose().block<3, 1>(0, 3).cast<double>();
    EXPECT_TRUE(after.isApprox(expected, 1e-5)) << after.transpose() << " vs " << expected.transpose();
    EXPECT_GT((after - before).norm(), 1.0) << "Joint1 moves the last mesh (it is off the Joint1 axis)";
}
