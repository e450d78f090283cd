// Closing ArmarIII's left hand and the Schunk SDH on a box and a cylinder in the engine
// (simox::grasping::closeActors over a hand world) gives the same contacts, within 1 mm, on every
// collision backend; the facade's EndEffector::closeActors is the same call.

#include "grasp_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <shared_data.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <cmath>
#include <iostream>

using namespace simox;

namespace
{

struct HandCase
{
    const char* file;
    const char* eef;
};

constexpr HandCase kArmarHand{"data/simox/robots/ArmarIII/ArmarIII-LeftHand.xml", "Hand L"};
constexpr HandCase kSchunkHand{"data/simox/robots/Schunk_SDH/schunk-dexterous-hand.xml", "TCP L"};

class CloseActorsOnEveryBackend : public ::testing::TestWithParam<std::tuple<HandCase, int>>
{
  protected:
    void SetUp() override
    {
        const HandCase hand = std::get<0>(GetParam());
        SIMOX_REQUIRE_SHARED(hand.file);
        SIMOX_REQUIRE_PLUGIN(registry, "mesh-loader", "coin", "the hands' meshes are .iv and .wrl files");
        robot = VirtualRobot::RobotIO::loadRobot(test::sharedPath(hand.file).string(),
                                                 VirtualRobot::RobotIO::eCollisionModel);
        ASSERT_TRUE(robot);
        ASSERT_TRUE(robot->getEndEffector(hand.eef));
        // A box or a cylinder (axis across the palm) the hand can close on.
        object = std::get<1>(GetParam()) == 0
                     ? VirtualRobot::Obstacle::createBox(50.0f, 50.0f, 50.0f)
                     : VirtualRobot::Obstacle::createCylinder(25.0f, 150.0f);
    }

    /// The contacts of the hand closed on the object, placed in front of the open hand.
    grasping::CloseActorsResult closeOn(std::shared_ptr<const collision::CollisionBackend> backend,
                                        Pose& objectPose)
    {
        const HandCase hand = std::get<0>(GetParam());
        const grasping::HandWorld world(
            robot->modelPtr(), hand.eef, std::move(backend),
            {{"object", object->getCollisionModel()->getTriMeshModel(), Pose::Identity()}});
        model::RobotData data = robot->data();
        grasping::openActorsToLimits(world.model(), world.endEffector(), data);
        objectPose = test::placeInFrontOfHand(world, data);
        const std::vector<Pose> poses{objectPose};
        grasping::CloseActorsRequest request;
        request.targetPoses = &poses;
        collision::WorldScratch scratch;
        grasping::CloseActorsResult result = grasping::moveActors(world, data, request, scratch);
        closedQ = data.q;
        return result;
    }

    plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    VirtualRobot::RobotPtr robot;
    VirtualRobot::ObstaclePtr object;
    Eigen::VectorXd closedQ;
};

} // namespace

TEST_P(CloseActorsOnEveryBackend, SameContactsWithinOneMillimetre)
{
    Pose referencePose;
    const grasping::CloseActorsResult reference =
        closeOn(registry.create<collision::CollisionBackend>("pqp"), referencePose);
    ASSERT_GE(reference.contacts.size(), 2u) << "the hand should close on the object";
    for (const grasping::ContactInfo& c : reference.contacts)
    {
        EXPECT_GT(c.distance, 0.0); // measured with the blocked step undone
        EXPECT_LT(c.distance, 5.0);
        EXPECT_NEAR(c.approachDirectionGlobal.norm(), 1.0, 1e-9);
    }
    const Eigen::VectorXd referenceQ = closedQ;
    // Every collision backend the build includes is compared; one that is built and does not
    // load is a failure, one that is not built is reported.
    int compared = 0;
    for (const char* name : {"fcl", "bullet"})
    {
        if (!registry.contains("collision", name))
        {
            if (test::pluginBuilt("collision", name))
                ADD_FAILURE() << "the collision plugin '" << name << "' is part of this build but does not load: "
                              << registry.refusalsFor("collision", name);
            else
                std::cout << "the " << name << " collision backend is not compared: its plugin is not built\n";
            continue;
        }
        SCOPED_TRACE(name);
        ++compared;
        Pose pose;
        const grasping::CloseActorsResult other =
            closeOn(registry.create<collision::CollisionBackend>(name), pose);
        EXPECT_TRUE(pose.isApprox(referencePose, 1e-9)) << "placed differently";
        // The fingers stop at the same step (the verdicts agree)...
        EXPECT_LT((closedQ - referenceQ).cwiseAbs().maxCoeff(), 0.02 + 1e-9);
        ASSERT_EQ(other.contacts.size(), reference.contacts.size());
        for (std::size_t i = 0; i < other.contacts.size(); ++i)
        {
            const grasping::ContactInfo& a = reference.contacts[i];
            const grasping::ContactInfo& b = other.contacts[i];
            SCOPED_TRACE(robot->getRobotNodeAt(a.link)->getName());
            EXPECT_EQ(a.link, b.link);
            EXPECT_LT((a.contactPointObstacleLocal - b.contactPointObstacleLocal).norm(), 1.0);
            EXPECT_LT((a.contactPointFingerGlobal - b.contactPointFingerGlobal).norm(), 1.0);
        }
    }
    if (compared == 0 && !HasFailure())
        SIMOX_SKIP_OR_FAIL("neither the fcl nor the bullet plugin is built: nothing to compare");
}

TEST_P(CloseActorsOnEveryBackend, TheFacadeCallsTheEngine)
{
    Pose pose;
    const grasping::CloseActorsResult engine =
        closeOn(registry.create<collision::CollisionBackend>("pqp"), pose);
    const HandCase hand = std::get<0>(GetParam());
    const VirtualRobot::EndEffectorPtr eef = robot->getEndEffector(hand.eef);
    eef->openActors();
    object->setGlobalPose(math::toMatrix4f(pose));
    const std::vector<VirtualRobot::EndEffector::ContactInfo> facade = eef->closeActors(object);
    ASSERT_EQ(facade.size(), engine.contacts.size());
    for (std::size_t i = 0; i < facade.size(); ++i)
    {
        EXPECT_EQ(facade[i].robotNode->getIndex(), engine.contacts[i].link);
        EXPECT_EQ(facade[i].obstacle, object);
        EXPECT_EQ(facade[i].eef, eef);
        // float poses in the facade: equal to a few micrometres.
        EXPECT_LT((facade[i].contactPointObstacleLocal.cast<double>() -
                   engine.contacts[i].contactPointObstacleLocal)
                      .norm(),
                  1e-2);
    }
}

INSTANTIATE_TEST_SUITE_P(HandsAndShapes, CloseActorsOnEveryBackend,
                         ::testing::Combine(::testing::Values(kArmarHand, kSchunkHand),
                                            ::testing::Values(0, 1)),
                         [](const auto& param)
                         {
                             return std::string(std::get<0>(param.param).eef[0] == 'H' ? "ArmarIII"
                                                                                      : "SchunkSDH") +
                                    (std::get<1>(param.param) == 0 ? "Box" : "Cylinder");
                         });
