// N threads with N checkers over one shared model give the serial answers.

#include "collision_test_support.hpp"

#include <gtest/gtest.h>

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <thread>

using namespace simox;

TEST(CollisionParallel, ThreadsWithTheirOwnCheckersEqualSerial)
{
    SIMOX_REQUIRE_SHARED("bench/meshes/Piggy6.stl");
    SIMOX_REQUIRE_SHARED("bench/collision/poses.csv");
    const auto mesh = std::make_shared<const geometry::TriMesh>(test::loadBenchMesh());
    const auto poses = test::readPoses(test::sharedPath("bench/collision/poses.csv"));
    test::Backends found;
    for (const auto& backend : found.all())
    {
        SCOPED_TRACE(backend->name());
        constexpr std::size_t kQueries = 160;
        auto run = [&](VirtualRobot::CollisionChecker& checker, std::size_t offset,
                       std::vector<float>& distances, std::vector<char>& hits)
        {
            // Each thread has its own facade models (own poses) over the one shared mesh.
            auto a = std::make_shared<VirtualRobot::CollisionModel>(mesh, "a");
            auto b = std::make_shared<VirtualRobot::CollisionModel>(mesh, "b");
            for (std::size_t k = 0; k < kQueries; ++k)
            {
                const std::size_t i = (k + offset) % kQueries;
                b->setGlobalPose(poses[i].matrix().cast<float>());
                hits[i] = checker.checkCollision(a, b) ? 1 : 0;
                if (k % 4 == 0)
                    distances[i] = checker.calculateDistance(a, b);
            }
        };
        VirtualRobot::CollisionChecker serialChecker(backend);
        std::vector<float> serialDistances(kQueries, -1.0f);
        std::vector<char> serialHits(kQueries, 2);
        run(serialChecker, 0, serialDistances, serialHits);
        // Offsets are multiples of 4, so every run computes distances for the same poses.
        constexpr std::size_t kThreads = 4;
        std::vector<std::vector<float>> distances(kThreads, std::vector<float>(kQueries, -1.0f));
        std::vector<std::vector<char>> hits(kThreads, std::vector<char>(kQueries, 2));
        std::vector<std::unique_ptr<VirtualRobot::CollisionChecker>> checkers;
        for (std::size_t t = 0; t < kThreads; ++t)
            checkers.push_back(std::make_unique<VirtualRobot::CollisionChecker>(backend));
        std::vector<std::thread> threads;
        for (std::size_t t = 0; t < kThreads; ++t)
            threads.emplace_back([&, t] { run(*checkers[t], 4 * t, distances[t], hits[t]); });
        for (std::thread& thread : threads)
            thread.join();
        for (std::size_t t = 0; t < kThreads; ++t)
            for (std::size_t i = 0; i < kQueries; ++i)
            {
                ASSERT_EQ(hits[t][i], serialHits[i]) << "thread " << t << " pose " << i;
                ASSERT_EQ(distances[t][i], serialDistances[i]) << "thread " << t << " pose " << i;
            }
    }
}
