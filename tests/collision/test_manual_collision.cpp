// The manual's 3.2.5 examples on ArmarIII (collision meshes are .iv, read by the coin plugin),
// each answer checked against the brute-force reference on the same meshes and poses.

#include "collision_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/collision/brute_force.hpp>

using namespace VirtualRobot;

namespace
{

Eigen::Isometry3d isometry(const Eigen::Matrix4f& pose)
{
    Eigen::Isometry3d result;
    result.matrix() = pose.cast<double>();
    return result;
}

bool referenceCollide(const CollisionModelPtr& a, const CollisionModelPtr& b)
{
    return simox::collision::bruteForceCollide(*a->getTriMeshModel(), isometry(a->getGlobalPose()),
                                               *b->getTriMeshModel(), isometry(b->getGlobalPose()));
}

double referenceDistance(const std::vector<CollisionModelPtr>& as,
                         const std::vector<CollisionModelPtr>& bs)
{
    double best = std::numeric_limits<double>::infinity();
    for (const auto& a : as)
        for (const auto& b : bs)
            best = std::min(best, simox::collision::bruteForceDistance(
                                      *a->getTriMeshModel(), isometry(a->getGlobalPose()),
                                      *b->getTriMeshModel(), isometry(b->getGlobalPose()))
                                      .distance);
    return best;
}

class ManualCollision : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
        simox::test::Backends found;
        SIMOX_REQUIRE_PLUGIN(found.registry, "mesh-loader", "coin",
                             "ArmarIII's collision meshes are .iv files; install libcoin-dev");
        robot = RobotIO::loadRobot(
            simox::test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string(),
            RobotIO::eCollisionModel);
        ASSERT_TRUE(robot);
        arm = robot->getRobotNodeSet("LeftArmColModel");
        torsoHead = robot->getRobotNodeSet("TorsoHeadColModel");
        ASSERT_TRUE(arm);
        ASSERT_TRUE(torsoHead);
        // Not every node of the set has geometry (Wrist 2 L has none); those that do are meshes.
        const std::vector<CollisionModelPtr> models = collisionModelsOf(arm);
        ASSERT_GE(models.size(), 2u);
        for (const CollisionModelPtr& model : models)
            ASSERT_FALSE(model->getTriMeshModel()->empty()) << model->getName();
    }

    RobotPtr robot;
    RobotNodeSetPtr arm;
    RobotNodeSetPtr torsoHead;
};

} // namespace

TEST_F(ManualCollision, ModelsObjectsSetsAndCDManager)
{
    // 3.2.5.2
    CollisionCheckerPtr collisionChecker = CollisionChecker::getGlobalCollisionChecker();
    ASSERT_TRUE(collisionChecker);

    // 3.2.5.3 / 3.2.5.4: two models of the arm.
    RobotNodePtr upperarm = robot->getRobotNode("Upperarm L");
    RobotNodePtr wrist = robot->getRobotNode("Underarm L");
    ASSERT_TRUE(upperarm && wrist);
    CollisionModelPtr colModel1 = upperarm->getCollisionModel();
    CollisionModelPtr colModel2 = wrist->getCollisionModel();
    bool inCollision = collisionChecker->checkCollision(colModel1, colModel2);
    EXPECT_EQ(inCollision, referenceCollide(colModel1, colModel2));
    Eigen::Vector3f surface1, surface2;
    float dist = collisionChecker->calculateDistance(colModel1, colModel2, surface1, surface2);
    EXPECT_NEAR(dist, referenceDistance({colModel1}, {colModel2}), 1e-3);
    EXPECT_NEAR((surface1 - surface2).norm(), dist, 1e-3);
    EXPECT_GT(dist, 0.0f); // upper arm and wrist are apart in the zero pose

    // An obstacle against a robot node: at the node, and far away.
    ObstaclePtr obstacle = Obstacle::createBox(100.0f, 100.0f, 100.0f);
    obstacle->setGlobalPose(upperarm->getGlobalPose());
    EXPECT_TRUE(collisionChecker->checkCollision(upperarm, obstacle));
    EXPECT_EQ(collisionChecker->checkCollision(upperarm, obstacle),
              referenceCollide(upperarm->getCollisionModel(), obstacle->getCollisionModel()));
    Eigen::Matrix4f far = upperarm->getGlobalPose();
    far(0, 3) += 2000.0f;
    obstacle->setGlobalPose(far);
    EXPECT_FALSE(collisionChecker->checkCollision(upperarm, obstacle));

    // Sets: the left arm's distance to a set of obstacles.
    auto obstacles = std::make_shared<SceneObjectSet>("All_Objects");
    obstacles->addSceneObject(obstacle);
    ObstaclePtr second = Obstacle::createBox(50.0f, 50.0f, 50.0f, {}, "second");
    Eigen::Matrix4f near = wrist->getGlobalPose();
    near(1, 3) += 250.0f;
    second->setGlobalPose(near);
    obstacles->addSceneObject(second);
    float minDist = collisionChecker->calculateDistance(arm, obstacles);
    EXPECT_NEAR(minDist, referenceDistance(collisionModelsOf(arm), collisionModelsOf(obstacles)),
                1e-2);
    EXPECT_LT(minDist, 1000.0f);

    // 3.2.5.5
    CDManagerPtr cdm(new CDManager());
    cdm->addCollisionPair(obstacle, upperarm);
    cdm->addCollisionPair(arm, torsoHead);
    bool expected = false;
    for (const auto& a : collisionModelsOf(arm))
        for (const auto& b : collisionModelsOf(torsoHead))
            expected = expected || referenceCollide(a, b);
    EXPECT_EQ(cdm->isInCollision(), expected);
    obstacle->setGlobalPose(upperarm->getGlobalPose());
    EXPECT_TRUE(cdm->isInCollision());
}
