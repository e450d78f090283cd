// The collision world on ArmarIII's collision model: the same verdicts, colliding pairs and
// minimum distance as every checked pair straight through the backend, the matrix from the
// file's IgnoreCollision lists, every backend through the world, and threads on one world.

#include "collision_test_support.hpp"
#include "world_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/RobotNodeSet.h>
#include <simox/collision/pqp_backend.hpp>

#include <thread>

using namespace simox;
using collision::AllowedReason;
using collision::BodyPair;

namespace
{

constexpr const char* kArmar = "data/simox/robots/ArmarIII/ArmarIII.xml";

class ArmarWorld : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        SIMOX_REQUIRE_SHARED(kArmar);
        SIMOX_REQUIRE_PLUGIN(found.registry, "mesh-loader", "coin",
                             "ArmarIII's collision meshes are .iv files; install libcoin-dev");
        robot = VirtualRobot::RobotIO::loadRobot(test::sharedPath(kArmar).string(),
                                                 VirtualRobot::RobotIO::eCollisionModel)
                    ->modelPtr();
        world = buildWorld(std::make_shared<const collision::PqpBackend>());
    }

    collision::CollisionWorldPtr
    buildWorld(std::shared_ptr<const collision::CollisionBackend> backend)
    {
        collision::CollisionWorldBuilder builder(std::move(backend));
        builder.setRobot(robot);
        return builder.build();
    }

    /// The right arm and hand against the torso and head (the benchmark's second case).
    collision::PairSet armVsTorso(const collision::CollisionWorld& w) const
    {
        std::vector<std::string> arm;
        for (const char* set : {"RightArmColModel", "RightHandColModel"})
            if (const model::NodeSetSpec* spec = robot->findNodeSet(set))
                for (model::NodeIndex node : spec->nodes)
                    arm.push_back(robot->node(node).name);
        std::vector<std::string> torso;
        for (model::NodeIndex node : robot->findNodeSet("TorsoHeadColModel")->nodes)
            torso.push_back(robot->node(node).name);
        return w.pairsBetween(w.bodiesOfNodes(arm), w.bodiesOfNodes(torso));
    }

    test::Backends found;
    std::shared_ptr<const model::RobotModel> robot;
    collision::CollisionWorldPtr world;
};

} // namespace

TEST_F(ArmarWorld, MatrixHoldsTheFilesIgnoreListsAndAdjacentLinks)
{
    const collision::AllowedCollisionMatrix& acm = world->allowedCollisions();
    std::size_t fromFile = 0;
    for (const collision::Body& body : world->bodies())
        for (const std::string& other : robot->node(body.node).physics.ignoreCollision)
        {
            const long otherBody = world->linkBody(robot->findNode(other));
            if (otherBody < 0)
                continue;
            SCOPED_TRACE(body.name + " ignores " + other);
            const BodyPair pair{world->findBody(body.name),
                                static_cast<collision::BodyIndex>(otherBody)};
            EXPECT_TRUE(acm.allows(pair.first, pair.second));
            const AllowedReason reason = acm.reason(pair.first, pair.second);
            // A pair keeps the first reason found: adjacency and rigidity are checked first.
            EXPECT_TRUE(reason == AllowedReason::IgnoredByFile ||
                        reason == AllowedReason::Adjacent || reason == AllowedReason::FixedTogether)
                << collision::reasonName(reason);
            fromFile += reason == AllowedReason::IgnoredByFile ? 1 : 0;
        }
    EXPECT_GT(fromFile, 0u);
    // Every body but the root's has a parent link, so there are at least bodies - 1 adjacent
    // or rigid pairs; the checked rest is what the benchmark's "full self-collision" means.
    EXPECT_GE(acm.count(AllowedReason::Adjacent) + acm.count(AllowedReason::FixedTogether),
              world->numberOfBodies() - 1);
    EXPECT_EQ(world->selfPairs().size(), world->allPairs().size()); // no obstacles here
    EXPECT_GT(world->allPairs().size(), 100u);
}

TEST_F(ArmarWorld, SameAnswersAsBruteForceAtTenThousandConfigurations)
{
    std::mt19937_64 generator(12);
    model::RobotData data(*robot);
    data.enforceJointLimits = false;
    collision::WorldScratch scratch;
    collision::WorldCollisionRequest all;
    all.stopAtFirst = false;
    const collision::PairSet arm = armVsTorso(*world);
    ASSERT_GT(arm.size(), 10u);
    std::size_t colliding = 0;
    constexpr std::size_t kConfigurations = 10000;
    constexpr std::size_t kDistanceStride = 10; // the full distance on every 10th
    for (std::size_t i = 0; i < kConfigurations; ++i)
    {
        test::randomConfiguration(*robot, generator, data);
        const std::vector<BodyPair> expected =
            test::bruteForcePairs(*world, world->allPairs(), data);
        const collision::WorldCollisionResult result = world->collide(data, all, scratch);
        ASSERT_EQ(result.pairs, expected) << "configuration " << i;
        ASSERT_EQ(world->inCollision(data, nullptr, scratch), !expected.empty())
            << "configuration " << i;
        colliding += expected.empty() ? 0 : 1;
        const double armDistance = world->distance(data, {{&arm, nullptr}}, scratch).distance;
        ASSERT_NEAR(armDistance, test::bruteForceDistance(*world, arm, data), 1e-6)
            << "configuration " << i;
        if (i % kDistanceStride == 0)
        {
            const collision::WorldDistanceResult d = world->distance(data, {}, scratch);
            ASSERT_NEAR(d.distance, test::bruteForceDistance(*world, world->allPairs(), data), 1e-6)
                << "configuration " << i;
            if (d.distance > 0.0)
            {
                ASSERT_NEAR((d.pointOnFirst - d.pointOnSecond).norm(), d.distance, 1e-6);
            }
        }
    }
    // Random configurations of a humanoid fold it into itself often, but not always.
    EXPECT_GT(colliding, kConfigurations / 20);
    EXPECT_LT(colliding, kConfigurations);
}

TEST_F(ArmarWorld, EveryBackendThroughTheWorldAgrees)
{
    const auto backends = found.all();
    std::mt19937_64 generator(99);
    model::RobotData data(*robot);
    data.enforceJointLimits = false;
    std::vector<collision::CollisionWorldPtr> worlds;
    for (const auto& backend : backends)
        worlds.push_back(buildWorld(backend));
    collision::WorldCollisionRequest all;
    all.stopAtFirst = false;
    const collision::PairSet arm = armVsTorso(*world);
    for (int i = 0; i < 300; ++i)
    {
        test::randomConfiguration(*robot, generator, data);
        const std::vector<BodyPair> reference = world->collide(data, all).pairs;
        const double referenceDistance = world->distance(data, {{&arm, nullptr}}).distance;
        for (std::size_t b = 0; b < worlds.size(); ++b)
        {
            SCOPED_TRACE(backends[b]->name() + ", configuration " + std::to_string(i));
            const std::vector<BodyPair> pairs = worlds[b]->collide(data, all).pairs;
            // Backends may differ only on grazing pairs (closer than 0.01 mm by pqp).
            std::vector<BodyPair> differing;
            std::set_symmetric_difference(pairs.begin(), pairs.end(), reference.begin(),
                                          reference.end(), std::back_inserter(differing));
            for (const BodyPair& pair : differing)
            {
                const collision::PairSet one(world->numberOfBodies(), {pair});
                EXPECT_LT(world->distance(data, {{&one, nullptr}}).distance, 1e-2)
                    << world->body(pair.first).name << " / " << world->body(pair.second).name;
            }
            const collision::PairSet armHere = armVsTorso(*worlds[b]);
            EXPECT_NEAR(worlds[b]->distance(data, {{&armHere, nullptr}}).distance,
                        referenceDistance, std::max(1e-3, 1e-4 * referenceDistance));
        }
    }
}

TEST_F(ArmarWorld, EightThreadsQueryOneWorldWithTheirOwnData)
{
    constexpr int kThreads = 8;
    constexpr int kPerThread = 150;
    const collision::PairSet arm = armVsTorso(*world);
    struct Answer
    {
        bool collision;
        std::size_t pairs;
        double distance;
    };
    auto answer =
        [&](model::RobotData& data, std::mt19937_64& generator, collision::WorldScratch& scratch)
    {
        test::randomConfiguration(*robot, generator, data);
        collision::WorldCollisionRequest all;
        all.stopAtFirst = false;
        const collision::WorldCollisionResult hit = world->collide(data, all, scratch);
        return Answer{hit.collision, hit.pairs.size(),
                      world->distance(data, {{&arm, nullptr}}, scratch).distance};
    };
    std::vector<std::vector<Answer>> parallel(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back(
            [&, t]
            {
                model::RobotData data(*robot);
                data.enforceJointLimits = false;
                std::mt19937_64 generator(1000 + t);
                collision::WorldScratch scratch;
                for (int i = 0; i < kPerThread; ++i)
                    parallel[t].push_back(answer(data, generator, scratch));
            });
    for (std::thread& thread : threads)
        thread.join();
    for (int t = 0; t < kThreads; ++t)
    {
        model::RobotData data(*robot);
        data.enforceJointLimits = false;
        std::mt19937_64 generator(1000 + t);
        collision::WorldScratch scratch;
        for (int i = 0; i < kPerThread; ++i)
        {
            const Answer serial = answer(data, generator, scratch);
            ASSERT_EQ(parallel[t][i].collision, serial.collision)
                << "thread " << t << ", query " << i;
            ASSERT_EQ(parallel[t][i].pairs, serial.pairs);
            ASSERT_EQ(parallel[t][i].distance, serial.distance);
        }
    }
}
