// The surface-normal approach and the grasp planner on ArmarIII's left hand and a box: planned
// grasps are valid (2+ contacts, force closure, quality >= the minimum) and stay force closure
// when the hand is put back at the stored pose and closed again; a seed gives the same grasps on
// one thread and on two; the statistics add up; bad requests are refused.

#include "grasp_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <shared_data.hpp>
#include <simox/grasping/grasp_planner.hpp>
#include <simox/grasping/grasp_pose_uncertainty.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

using namespace simox;

namespace
{

constexpr const char* kArmarHand = "data/simox/robots/ArmarIII/ArmarIII-LeftHand.xml";

class PlanOnABox : public ::testing::Test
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
        mesh = VirtualRobot::Obstacle::createBox(60.0f, 80.0f, 50.0f)->getCollisionModel()->getTriMeshModel();
        Pose objectPose = math::translation(Eigen::Vector3d(500, 200, 300));
        hand = std::make_shared<const grasping::HandWorld>(
            robot->modelPtr(), "Hand L", std::make_shared<const collision::PqpBackend>(),
            std::vector<grasping::HandTarget>{{"box", mesh, objectPose}});
        object = std::make_shared<const grasping::GraspObject>(mesh, "box");
        quality = std::make_shared<const grasping::WrenchSpaceQuality>();
    }

    grasping::GraspPlanner planner(double minQuality = 0.0) const
    {
        grasping::GraspPlannerSettings settings;
        settings.minQuality = minQuality;
        return grasping::GraspPlanner(grasping::SurfaceNormalApproach(hand), object, quality, settings);
    }

    VirtualRobot::RobotPtr robot;
    std::shared_ptr<const geometry::TriMesh> mesh;
    grasping::HandWorldPtr hand;
    grasping::GraspObjectPtr object;
    std::shared_ptr<const grasping::GraspQualityMeasure> quality;
};

} // namespace

TEST_F(PlanOnABox, PlannedGraspsAreValidAndStayForceClosureWhenReplayed)
{
    const grasping::GraspPlanner p = planner(0.01);
    grasping::GraspPlanRequest request;
    request.grasps = 3;
    request.seed = 7;
    const grasping::GraspPlanResult result = p.plan(request, robot->data());
    ASSERT_EQ(result.grasps.size(), 3u) << "generated " << result.stats.generated;
    const grasping::GraspPlannerStatistics& s = result.stats;
    EXPECT_EQ(s.generated, s.valid + s.rejectedNoApproach + s.rejectedCollision +
                               s.rejectedContacts + s.rejectedForceClosure + s.rejectedQuality);
    EXPECT_GE(s.valid, 3u);
    EXPECT_GT(s.msPerAttempt(), 0.0);
    for (const grasping::Grasp& g : result.grasps)
    {
        SCOPED_TRACE(g.name);
        EXPECT_GE(g.contacts.size(), 2u);
        EXPECT_TRUE(g.forceClosure);
        EXPECT_GE(g.quality, 0.01);
        EXPECT_EQ(g.creationMethod, "Simox - GraspStudio - wrench-space");
        EXPECT_EQ(g.endEffector, "Hand L");
        // Replay: the open hand with its TCP at objectPose * T^-1, closed again.
        model::RobotData data = robot->data();
        p.approach().openHand(data);
        p.approach().placeNode(data, hand->endEffector().tcp, g.tcpPose(hand->target(0).pose));
        collision::WorldScratch scratch;
        EXPECT_FALSE(p.approach().touchesObject(data, scratch));
        const Eigen::Vector3d towards =
            data.globalPose(p.approach().gcp()).linear().col(2); // the GCP's z: into the object
        const grasping::GraspCandidate replay = p.rateClosed(data, towards, scratch);
        EXPECT_EQ(replay.verdict, grasping::CandidateVerdict::Valid) << toString(replay.verdict);
        EXPECT_TRUE(replay.grasp.forceClosure);
        EXPECT_NEAR(replay.grasp.quality, g.quality, 1e-9);
    }
}

TEST_F(PlanOnABox, ASeedGivesTheSameGraspsOnOneThreadAndOnTwo)
{
    const grasping::GraspPlanner p = planner();
    grasping::GraspPlanRequest request;
    request.grasps = 4;
    request.seed = 42;
    const grasping::GraspPlanResult one = p.plan(request, robot->data());
    request.threads = 2;
    const grasping::GraspPlanResult two = p.plan(request, robot->data());
    ASSERT_EQ(one.grasps.size(), 4u);
    ASSERT_EQ(two.grasps.size(), 4u);
    // The statistics count the attempts the grasps stand on, whatever the other thread did.
    EXPECT_EQ(one.stats.generated, two.stats.generated);
    EXPECT_EQ(one.stats.valid, 4u);
    EXPECT_EQ(two.stats.valid, 4u);
    EXPECT_EQ(one.stats.rejectedForceClosure, two.stats.rejectedForceClosure);
    EXPECT_EQ(one.nextAttempt, two.nextAttempt);
    for (std::size_t i = 0; i < 4; ++i)
    {
        EXPECT_EQ(one.grasps[i].name, two.grasps[i].name);
        EXPECT_TRUE(one.grasps[i].objectInTcp.isApprox(two.grasps[i].objectInTcp, 1e-12));
        EXPECT_EQ(one.grasps[i].quality, two.grasps[i].quality);
    }
    request.seed = 43;
    request.threads = 1;
    const grasping::GraspPlanResult other = p.plan(request, robot->data());
    ASSERT_FALSE(other.grasps.empty());
    EXPECT_FALSE(other.grasps[0].objectInTcp.isApprox(one.grasps[0].objectInTcp, 1e-6));
}

TEST_F(PlanOnABox, LimitsAndBadRequests)
{
    const grasping::GraspPlanner p = planner(10.0); // unreachable: quality <= 1
    grasping::GraspPlanRequest request;
    request.grasps = 1;
    request.maxAttempts = 20;
    const grasping::GraspPlanResult none = p.plan(request, robot->data());
    EXPECT_TRUE(none.grasps.empty());
    EXPECT_EQ(none.stats.generated, 20u);
    EXPECT_EQ(none.stats.valid, 0u);
    request.maxAttempts = 0;
    request.timeoutSeconds = 0.2;
    const grasping::GraspPlanResult timed = p.plan(request, robot->data());
    EXPECT_TRUE(timed.stats.timedOut);
    EXPECT_LT(timed.stats.wallMs, 5000.0);
    request.timeoutSeconds = -1.0;
    EXPECT_THROW(p.plan(request, robot->data()), simox::Exception);
    EXPECT_THROW(grasping::SurfaceNormalApproach(hand, {"NoSuchPreshape"}), simox::Exception);
    EXPECT_THROW(grasping::HandWorld(robot->modelPtr(), "Hand X",
                                     std::make_shared<const collision::PqpBackend>(), {}),
                 simox::Exception);
    EXPECT_THROW(grasping::HandWorld(robot->modelPtr(), "Hand L",
                                     std::make_shared<const collision::PqpBackend>(),
                                     {{"empty", std::make_shared<const geometry::TriMesh>(), Pose::Identity()}}),
                 simox::Exception);
}

TEST_F(PlanOnABox, PlacingTheHandAgainAndAgainKeepsItsPoseRigid)
{
    // Backing off places the hand up to 1000 times in a row; each placement starts from the
    // last one, so rounding must not accumulate (it once grew into a NaN base pose).
    const grasping::SurfaceNormalApproach approach(hand);
    model::RobotData data = robot->data();
    Pose target = math::translation(Eigen::Vector3d(100, 20, 30)) *
                  Pose(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    for (int i = 0; i < 5000; ++i)
    {
        target.translation().z() += 1.0;
        approach.placeNode(data, approach.gcp(), target);
    }
    const Eigen::Matrix3d r = data.basePose.linear();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_TRUE(data.globalPose(approach.gcp()).isApprox(target, 1e-9));
}

TEST_F(PlanOnABox, PoseUncertaintyWithoutNoiseIsTheGraspItselfAndNoiseLowersIt)
{
    const grasping::GraspPlanner p = planner(0.01);
    grasping::GraspPlanRequest request;
    request.seed = 3;
    const grasping::GraspPlanResult planned = p.plan(request, robot->data());
    ASSERT_EQ(planned.grasps.size(), 1u);
    const grasping::Grasp& g = planned.grasps[0];
    grasping::PoseUncertaintySettings exact;
    exact.position = 0.0;
    exact.angle = 0.0;
    exact.samples = 5;
    const grasping::PoseUncertaintyResult same = grasping::evaluatePoseUncertainty(p, g, robot->data(), exact);
    EXPECT_EQ(same.samples, 5u);
    EXPECT_EQ(same.forceClosure, 5u);
    EXPECT_DOUBLE_EQ(same.forceClosureRate, 1.0);
    EXPECT_NEAR(same.averageQuality, g.quality, 1e-9);
    // Simox's defaults (10 mm, 5 degrees, normal): some samples fail, reproducibly by seed.
    grasping::PoseUncertaintySettings noisy;
    noisy.samples = 30;
    noisy.seed = 9;
    const grasping::PoseUncertaintyResult a = grasping::evaluatePoseUncertainty(p, g, robot->data(), noisy);
    const grasping::PoseUncertaintyResult b = grasping::evaluatePoseUncertainty(p, g, robot->data(), noisy);
    EXPECT_EQ(a.samples, 30u);
    EXPECT_EQ(a.forceClosure, b.forceClosure);
    EXPECT_EQ(a.averageQuality, b.averageQuality);
    EXPECT_LE(a.forceClosure + a.openHandCollisions, 30u);
    EXPECT_LT(a.forceClosureRate, 1.0);
    EXPECT_LE(a.averageQuality, a.averageForceClosureQuality + 1e-12);
    noisy.position = -1.0;
    EXPECT_THROW(grasping::evaluatePoseUncertainty(p, g, robot->data(), noisy), simox::Exception);
}
