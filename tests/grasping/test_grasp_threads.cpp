// The grasp planner on several threads, engine only (so that `make tsan` builds it without the
// facade): the project's DemoHand (primitives) and a box. Two threads evaluate candidates at once
// and share the hand world, the object and the quality measure; the grasps and statistics must
// be those of one thread, and the progress callback is called serialised, once per attempt.

#include <gtest/gtest.h>

#include <simox/collision/pqp_backend.hpp>
#include <simox/geometry/primitives.hpp>
#include <simox/grasping/grasp_planner.hpp>
#include <simox/grasping/hand_world.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_model.hpp>

#include <atomic>
#include <memory>

using namespace simox;

namespace
{

struct DemoHandOnABox
{
    DemoHandOnABox()
    {
        model = io::loadRobotModel(SIMOX_PROJECT_DATA_DIR "/robots/demo_arm/demo_hand.xml", io::LoadOptions());
        mesh = std::make_shared<const geometry::TriMesh>(geometry::tessellate(geometry::Box{40.0f, 40.0f, 40.0f}));
        hand = std::make_shared<const grasping::HandWorld>(
            model, "Hand", std::make_shared<const collision::PqpBackend>(),
            std::vector<grasping::HandTarget>{{"box", mesh, math::translation(Eigen::Vector3d(0, 0, 200))}});
        grasping::SurfaceNormalApproachSettings approach;
        approach.preshape = "Open";
        planner = std::make_unique<grasping::GraspPlanner>(
            grasping::SurfaceNormalApproach(hand, approach), std::make_shared<const grasping::GraspObject>(mesh, "box"),
            std::make_shared<const grasping::WrenchSpaceQuality>());
    }

    std::shared_ptr<const model::RobotModel> model;
    std::shared_ptr<const geometry::TriMesh> mesh;
    grasping::HandWorldPtr hand;
    std::unique_ptr<grasping::GraspPlanner> planner;
};

} // namespace

TEST(GraspPlannerThreads, TwoThreadsPlanTheGraspsOfOne)
{
    const DemoHandOnABox scene;
    const model::RobotData start(*scene.model);
    grasping::GraspPlanRequest request;
    request.grasps = 2;
    request.seed = 5;
    request.maxAttempts = 400;
    const grasping::GraspPlanResult one = scene.planner->plan(request, start);
    ASSERT_EQ(one.grasps.size(), 2u) << "generated " << one.stats.generated;

    request.threads = 2;
    std::atomic<int> inCallback{0};
    std::size_t calls = 0;
    bool overlapped = false;
    request.progress = [&](const grasping::GraspPlannerStatistics&) {
        overlapped |= inCallback.fetch_add(1) != 0;
        ++calls; // unsynchronised on purpose: the planner promises to serialise the calls
        inCallback.fetch_sub(1);
        return true;
    };
    const grasping::GraspPlanResult two = scene.planner->plan(request, start);
    ASSERT_EQ(two.grasps.size(), 2u);
    EXPECT_FALSE(overlapped);
    EXPECT_GE(calls, two.stats.generated);
    EXPECT_EQ(one.stats.generated, two.stats.generated);
    EXPECT_EQ(one.stats.valid, two.stats.valid);
    EXPECT_EQ(one.nextAttempt, two.nextAttempt);
    for (std::size_t i = 0; i < 2; ++i)
    {
        EXPECT_EQ(one.grasps[i].name, two.grasps[i].name);
        EXPECT_TRUE(one.grasps[i].objectInTcp.isApprox(two.grasps[i].objectInTcp, 1e-12));
        EXPECT_EQ(one.grasps[i].quality, two.grasps[i].quality);
        EXPECT_EQ(one.grasps[i].contacts.size(), two.grasps[i].contacts.size());
    }
}
