// closeActors skips the collision queries a measured clearance answers (HandWorld::Reach): from
// many random approaches of ArmarIII's left hand to a box and to the shared wok, closing with the
// clearance gives exactly the joint values and contacts of closing with every query made, with
// fewer collision queries.

#include "grasp_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <shared_data.hpp>
#include <simox/grasping/surface_normal_approach.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <random>

using namespace simox;

namespace
{

constexpr const char* kArmarHand = "data/simox/robots/ArmarIII/ArmarIII-LeftHand.xml";
constexpr const char* kWok = "data/simox/objects/wok.xml";

struct Totals
{
    std::size_t approaches = 0, contacts = 0, queriesAll = 0, queriesClearance = 0, distances = 0;
};

/// Closes (and opens again) the hand from `samples` random approaches to `mesh`, with and without
/// the clearance, and expects the same results.
Totals compareOn(const VirtualRobot::RobotPtr& robot, std::shared_ptr<const geometry::TriMesh> mesh,
                 std::size_t samples)
{
    const auto hand = std::make_shared<const grasping::HandWorld>(
        robot->modelPtr(), "Hand L", std::make_shared<const collision::PqpBackend>(),
        std::vector<grasping::HandTarget>{{"object", mesh, Pose::Identity()}});
    grasping::SurfaceNormalApproachSettings settings;
    settings.preshape = "Power Preshape";
    const grasping::SurfaceNormalApproach approach(hand, settings);
    std::mt19937_64 random(11);
    collision::WorldScratch scratch;
    Totals totals;
    for (std::size_t s = 0; s < samples; ++s)
    {
        model::RobotData open = robot->data();
        if (!approach.sample(open, random, scratch).found)
            continue;
        ++totals.approaches;
        for (const grasping::ActorMotion motion :
             {grasping::ActorMotion::Close, grasping::ActorMotion::Open})
        {
            grasping::CloseActorsRequest request;
            request.motion = motion;
            request.useClearance = false;
            model::RobotData every = open;
            const grasping::CloseActorsResult reference =
                grasping::moveActors(*hand, every, request, scratch);
            request.useClearance = true;
            model::RobotData skipping = open;
            const grasping::CloseActorsResult fast =
                grasping::moveActors(*hand, skipping, request, scratch);
            EXPECT_EQ(reference.distanceQueries, 0u);
            totals.queriesAll += reference.collisionQueries;
            totals.queriesClearance += fast.collisionQueries;
            totals.distances += fast.distanceQueries;
            EXPECT_EQ(fast.runs, reference.runs) << "sample " << s;
            EXPECT_EQ(skipping.q.size(), every.q.size());
            if (skipping.q.size() != every.q.size())
                return totals;
            for (Eigen::Index j = 0; j < every.q.size(); ++j)
                EXPECT_EQ(skipping.q[j], every.q[j]) << "sample " << s << ", joint " << j;
            EXPECT_EQ(fast.contacts.size(), reference.contacts.size()) << "sample " << s;
            if (fast.contacts.size() != reference.contacts.size())
                return totals;
            totals.contacts += fast.contacts.size();
            for (std::size_t c = 0; c < fast.contacts.size(); ++c)
            {
                EXPECT_EQ(fast.contacts[c].link, reference.contacts[c].link);
                EXPECT_EQ(fast.contacts[c].actor, reference.contacts[c].actor);
                EXPECT_NEAR((fast.contacts[c].contactPointObstacleLocal -
                             reference.contacts[c].contactPointObstacleLocal)
                                .norm(),
                            0.0, 1e-9);
                EXPECT_NEAR((fast.contacts[c].approachDirectionGlobal -
                             reference.contacts[c].approachDirectionGlobal)
                                .norm(),
                            0.0, 1e-9);
            }
        }
    }
    return totals;
}

class ClearanceSkipping : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        SIMOX_REQUIRE_SHARED(kArmarHand);
        plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
        SIMOX_REQUIRE_PLUGIN(registry, "mesh-loader", "coin", "the hand's meshes are .iv");
        robot = VirtualRobot::RobotIO::loadRobot(test::sharedPath(kArmarHand).string(),
                                                 VirtualRobot::RobotIO::eCollisionModel);
        ASSERT_TRUE(robot);
    }
    VirtualRobot::RobotPtr robot;
};

} // namespace

TEST_F(ClearanceSkipping, ReachBoundsEveryActorJoint)
{
    const grasping::HandWorld hand(robot->modelPtr(), "Hand L",
                                   std::make_shared<const collision::PqpBackend>(),
                                   {{"box", VirtualRobot::Obstacle::createBox(50, 50, 50)
                                                ->getCollisionModel()
                                                ->getTriMeshModel(),
                                     Pose::Identity()}});
    ASSERT_FALSE(hand.actors().empty());
    for (const grasping::HandWorld::Actor& actor : hand.actors())
        for (const grasping::HandWorld::ActorJoint& joint : actor.joints)
        {
            const model::JointIndex q = hand.model().node(joint.node).jointIndex;
            bool found = false;
            for (const grasping::HandWorld::Reach& r : actor.targetReach)
                if (r.joint == q)
                {
                    found = true;
                    // A finger joint moves its links by some millimetres per radian, not 0 and
                    // not metres.
                    EXPECT_GT(r.perUnit, 1.0);
                    EXPECT_LT(r.perUnit, 1000.0);
                }
            EXPECT_TRUE(found) << hand.model().node(joint.node).name;
        }
    EXPECT_EQ(hand.clearanceMargin(), 1e-3);
}

TEST_F(ClearanceSkipping, SameContactsAsEveryQueryOnABox)
{
    const Totals t = compareOn(
        robot, VirtualRobot::Obstacle::createBox(60, 80, 50)->getCollisionModel()->getTriMeshModel(),
        40);
    EXPECT_GT(t.approaches, 30u);
    EXPECT_GT(t.contacts, 2 * t.approaches);
    EXPECT_GT(t.distances, 0u);
    EXPECT_LT(t.queriesClearance, t.queriesAll);
}

TEST_F(ClearanceSkipping, SameContactsAsEveryQueryOnTheWok)
{
    SIMOX_REQUIRE_SHARED(kWok);
    const VirtualRobot::ManipulationObjectPtr wok =
        VirtualRobot::ObjectIO::loadManipulationObject(test::sharedPath(kWok).string());
    ASSERT_TRUE(wok);
    const Totals t = compareOn(robot, wok->getCollisionModel()->getTriMeshModel(), 40);
    EXPECT_GT(t.approaches, 30u);
    EXPECT_GT(t.contacts, t.approaches);
    EXPECT_LT(t.queriesClearance, t.queriesAll);
}
