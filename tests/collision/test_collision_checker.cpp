#include "collision_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/MathTools.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>

using namespace VirtualRobot;

namespace
{

Eigen::Matrix4f at(float x, float y, float z)
{
    Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
    pose.block<3, 1>(0, 3) = Eigen::Vector3f(x, y, z);
    return pose;
}

/// Every collision backend found; one that the build includes and that does not load fails the
/// calling test (tests/support/skip_policy.hpp).
std::vector<std::string> backendNames()
{
    simox::test::Backends found;
    const std::string missing =
        simox::test::builtPluginsMissing(found.registry, simox::collision::CollisionBackend::kPluginKind);
    if (!missing.empty())
        ADD_FAILURE() << "collision plugins built but not loaded: " << missing;
    return found.registry.names(simox::collision::CollisionBackend::kPluginKind);
}

} // namespace

TEST(CollisionChecker, BoxesAtKnownDistancesWithEveryBackend)
{
    for (const std::string& name : backendNames())
    {
        SCOPED_TRACE(name);
        CollisionChecker checker(name);
        EXPECT_EQ(checker.getBackendName(), name);
        ObstaclePtr a = Obstacle::createBox(100.0f, 100.0f, 100.0f);
        ObstaclePtr b = Obstacle::createBox(100.0f, 100.0f, 100.0f);
        a->setGlobalPose(at(0, 0, 0));
        b->setGlobalPose(at(150, 20, -10));
        EXPECT_FALSE(checker.checkCollision(a, b));
        Eigen::Vector3f p1, p2;
        EXPECT_NEAR(
            checker.calculateDistance(a->getCollisionModel(), b->getCollisionModel(), p1, p2),
            50.0f, 1e-3f);
        EXPECT_NEAR(p1.x(), 50.0f, 1e-3f);
        EXPECT_NEAR(p2.x(), 100.0f, 1e-3f);
        EXPECT_NEAR((p1 - p2).norm(), 50.0f, 1e-3f);
        // The model follows its owner: move b into a.
        b->setGlobalPose(at(90, 0, 0));
        EXPECT_TRUE(checker.checkCollision(a, b));
        EXPECT_TRUE(checker.checkCollision(a->getCollisionModel(), b->getCollisionModel()));
        EXPECT_NEAR(checker.calculateDistance(a, b), 0.0f, 1e-6f);
    }
}

TEST(CollisionChecker, SecurityMarginCountsNearObjectsAsColliding)
{
    CollisionChecker checker;
    ObstaclePtr a = Obstacle::createBox(10.0f, 10.0f, 10.0f);
    ObstaclePtr b = Obstacle::createBox(10.0f, 10.0f, 10.0f);
    b->setGlobalPose(at(15, 0, 0));
    EXPECT_FALSE(checker.checkCollision(a, b));
    checker.setSecurityMargin(6.0);
    EXPECT_TRUE(checker.checkCollision(a, b));
    EXPECT_THROW(checker.setSecurityMargin(-1.0), VirtualRobotException);
}

TEST(CollisionChecker, SetsGiveTheMinimumOverTheirMembers)
{
    CollisionChecker checker;
    auto left = std::make_shared<SceneObjectSet>("left");
    auto right = std::make_shared<SceneObjectSet>("right");
    for (int i = 0; i < 3; ++i)
    {
        ObstaclePtr box = Obstacle::createBox(10.0f, 10.0f, 10.0f, {}, "l" + std::to_string(i));
        box->setGlobalPose(at(0, 30.0f * i, 0));
        left->addSceneObject(box);
        ObstaclePtr other = Obstacle::createBox(10.0f, 10.0f, 10.0f, {}, "r" + std::to_string(i));
        other->setGlobalPose(at(20.0f + 7.0f * i, 30.0f * i, 0));
        right->addSceneObject(other);
    }
    // Nearest: l0 (x 5) to r0 (x 15): 10 mm.
    EXPECT_NEAR(checker.calculateDistance(left, right), 10.0f, 1e-4f);
    EXPECT_FALSE(checker.checkCollision(left, right));
    right->getSceneObject(2)->setGlobalPose(at(3, 60, 0));
    EXPECT_TRUE(checker.checkCollision(left, right));
    EXPECT_TRUE(checker.checkCollision(left->getSceneObject(2), right));
    EXPECT_FALSE(checker.checkCollision(left->getSceneObject(0), right));
}

TEST(CollisionChecker, ContactsWithTheFloor)
{
    CollisionChecker checker;
    ObstaclePtr box = Obstacle::createBox(40.0f, 40.0f, 40.0f);
    box->setGlobalPose(at(0, 0, 20.5f)); // bottom face 0.5 mm above the floor
    std::vector<MathTools::ContactPoint> contacts;
    checker.getContacts(MathTools::getFloorPlane(), box->getCollisionModel(), contacts, 1.0f);
    ASSERT_EQ(contacts.size(), 4u); // the bottom corners of the 8-vertex box
    for (const MathTools::ContactPoint& c : contacts)
    {
        EXPECT_NEAR(c.p.z(), 0.5f, 1e-4f);
        EXPECT_TRUE(c.n.isApprox(Eigen::Vector3f::UnitZ()));
    }
    contacts.clear();
    checker.getContacts(MathTools::getFloorPlane(), box->getCollisionModel(), contacts, 0.4f);
    EXPECT_TRUE(contacts.empty());
}

TEST(CollisionChecker, GlobalCheckerIsOneObjectAndUnknownBackendsAreNamed)
{
    EXPECT_EQ(CollisionChecker::getGlobalCollisionChecker(),
              CollisionChecker::getGlobalCollisionChecker());
    try
    {
        CollisionChecker checker("no-such-backend");
        FAIL() << "expected an exception";
    }
    catch (const VirtualRobotException& e)
    {
        EXPECT_NE(std::string(e.what()).find("no-such-backend"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("pqp"), std::string::npos) << e.what();
    }
    simox::plugin::Config config;
    config.mergeText("[collision]\nbackend = \"pqp\"\n", "test");
    EXPECT_EQ(CollisionChecker::fromConfig(config)->getBackendName(), "pqp");
}

TEST(CDManager, PairsAndSets)
{
    auto checker = std::make_shared<CollisionChecker>();
    ObstaclePtr a = Obstacle::createBox(10.0f, 10.0f, 10.0f, {}, "a");
    ObstaclePtr b = Obstacle::createBox(10.0f, 10.0f, 10.0f, {}, "b");
    ObstaclePtr c = Obstacle::createBox(10.0f, 10.0f, 10.0f, {}, "c");
    b->setGlobalPose(at(30, 0, 0));
    c->setGlobalPose(at(5, 0, 0)); // overlaps a
    CDManager cdm(checker);
    EXPECT_FALSE(cdm.hasCollisionModels());
    EXPECT_FALSE(cdm.isInCollision());
    cdm.addCollisionPair(a, b);
    EXPECT_FALSE(cdm.isInCollision());
    EXPECT_NEAR(cdm.getDistance(), 20.0f, 1e-4f);
    // a and c overlap, but only pairs that were added count.
    auto group = std::make_shared<SceneObjectSet>("group");
    group->addSceneObject(a);
    group->addSceneObject(c);
    CDManager sets(checker);
    sets.addCollisionModel(group); // within one set: not checked
    sets.addCollisionModel(b);
    EXPECT_FALSE(sets.isInCollision());
    EXPECT_NEAR(sets.getDistance(), 15.0f, 1e-4f); // c (x 10) to b (x 25)
    cdm.addCollisionPair(c, group);                // c with itself is skipped; c with a collides
    EXPECT_TRUE(cdm.isInCollision());
    EXPECT_EQ(cdm.getDistance(), 0.0f);
}
