#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <gtest/gtest.h>

using namespace VirtualRobot;

namespace
{

void expectBounds(const simox::geometry::TriMesh& mesh, const Eigen::Vector3f& lo,
                  const Eigen::Vector3f& hi)
{
    Eigen::Vector3f mn = mesh.vertices.front(), mx = mesh.vertices.front();
    for (const Eigen::Vector3f& v : mesh.vertices)
    {
        mn = mn.cwiseMin(v);
        mx = mx.cwiseMax(v);
    }
    EXPECT_TRUE(mn.isApprox(lo, 1e-4f)) << mn.transpose();
    EXPECT_TRUE(mx.isApprox(hi, 1e-4f)) << mx.transpose();
}

} // namespace

TEST(FacadeObstacle, CreateBoxMesh)
{
    ObstaclePtr box = Obstacle::createBox(30.0f, 40.0f, 50.0f);
    ASSERT_TRUE(box->getCollisionModel());
    ASSERT_TRUE(box->getVisualization());
    const auto& mesh = *box->getCollisionModel()->getTriMeshModel();
    EXPECT_EQ(mesh.numberOfVertices(), 8u);
    EXPECT_EQ(mesh.numberOfTriangles(), 12u);
    expectBounds(mesh, {-15, -20, -25}, {15, 20, 25});
    EXPECT_EQ(box->getVisualization()->getTriMeshModel()->numberOfTriangles(), 12u);
    ASSERT_EQ(box->getPrimitives().size(), 1u);
    EXPECT_THROW(Obstacle::createBox(0.0f, 1.0f, 1.0f), VirtualRobotException);
}

TEST(FacadeObstacle, SphereAndCylinder)
{
    ObstaclePtr sphere = Obstacle::createSphere(10.0f);
    expectBounds(*sphere->getCollisionModel()->getTriMeshModel(), {-10, -10, -10}, {10, 10, 10});
    ObstaclePtr cylinder = Obstacle::createCylinder(5.0f, 40.0f);
    expectBounds(*cylinder->getCollisionModel()->getTriMeshModel(), {-5, -20, -5}, {5, 20, 5});
}

TEST(FacadeObstacle, PoseGeometryFollowsAndClone)
{
    ObstaclePtr box = Obstacle::createBox(10.0f, 10.0f, 10.0f);
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 1>(0, 3) = Eigen::Vector3f(100, 200, 300);
    box->setGlobalPose(m);
    EXPECT_TRUE(box->getGlobalPose().isApprox(m));
    EXPECT_TRUE(box->getCollisionModel()->getGlobalPose().isApprox(m));
    EXPECT_TRUE(box->getVisualization()->getGlobalPose().isApprox(m));
    EXPECT_TRUE(box->getVisualization(SceneObject::Collision)->getGlobalPose().isApprox(m));

    ObstaclePtr copy = box->clone("copy");
    EXPECT_EQ(copy->getName(), "copy");
    EXPECT_NE(copy->getCollisionModel(), box->getCollisionModel());
    EXPECT_TRUE(copy->getCollisionModel()->getGlobalPose().isApprox(m));
    Eigen::Matrix4f moved = m;
    moved(0, 3) = 0.0f;
    copy->setGlobalPose(moved);
    EXPECT_TRUE(copy->getCollisionModel()->getGlobalPose().isApprox(moved));
    EXPECT_TRUE(box->getCollisionModel()->getGlobalPose().isApprox(m));

    // The manual's `getCollisionModel()->clone()`: a free-standing model.
    CollisionModelPtr free = box->getCollisionModel()->clone();
    free->setGlobalPose(moved);
    EXPECT_TRUE(free->getGlobalPose().isApprox(moved));
    EXPECT_TRUE(box->getGlobalPose().isApprox(m));

    // A model attached to a second object is cloned, so each follows its own owner.
    ManipulationObject object("obj", box->getVisualization()->clone(), box->getCollisionModel());
    EXPECT_NE(object.getCollisionModel(), box->getCollisionModel());
}

TEST(FacadeObstacle, GeometryOutlivesItsObject)
{
    CollisionModelPtr model;
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m(2, 3) = 42.0f;
    {
        ObstaclePtr box = Obstacle::createBox(1.0f, 1.0f, 1.0f);
        box->setGlobalPose(m);
        model = box->getCollisionModel();
    }
    EXPECT_TRUE(model->getGlobalPose().isApprox(m));
}

TEST(FacadeSceneObjectSet, Basics)
{
    auto set = std::make_shared<SceneObjectSet>("env");
    ObstaclePtr a = Obstacle::createBox(1, 1, 1, {}, "a");
    ObstaclePtr b = Obstacle::createSphere(1, {}, "b");
    EXPECT_TRUE(set->addSceneObject(a));
    EXPECT_FALSE(set->addSceneObject(a));
    EXPECT_TRUE(set->addSceneObject(b));
    EXPECT_EQ(set->getSize(), 2u);
    EXPECT_TRUE(set->hasSceneObject("b"));
    EXPECT_TRUE(set->hasSceneObject(a));
    EXPECT_EQ(set->getCollisionModels().size(), 2u);
    EXPECT_TRUE(set->removeSceneObject(a));
    EXPECT_EQ(set->getSize(), 1u);
}
