#include <simox/collision/sample_allowed_pairs.hpp>
#include <simox/core/exception.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/random_configuration.hpp>

#include <algorithm>
#include <atomic>
#include <random>
#include <thread>

namespace simox::collision
{

namespace
{

/// Sample i's configuration: its own generator, seeded from (seed, i), so any thread may draw it.
void drawConfiguration(const model::RobotModel& robot, std::uint64_t seed, std::size_t sample,
                       model::RobotData& data)
{
    std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                           static_cast<std::uint32_t>(sample),
                           static_cast<std::uint32_t>(sample >> 32)};
    std::mt19937_64 generator(sequence);
    model::randomConfiguration(robot, generator, data.q);
    model::forwardKinematics(robot, data);
}

} // namespace

SampledAllowedPairs sampleAllowedPairs(const CollisionWorld& world,
                                       const AllowedPairSampling& sampling)
{
    if (!world.robot())
        throw Exception("sampleAllowedPairs: the collision world has no robot");
    if (sampling.samples == 0)
        throw Exception("sampleAllowedPairs: expected at least one sample, got 0");
    const model::RobotModel& robot = *world.robot();
    const PairSet self = world.selfPairs();
    const unsigned threads = sampling.threads != 0
                                 ? sampling.threads
                                 : std::max(1u, std::thread::hardware_concurrency());

    // hits[t][k]: how often thread t saw self pair k collide.
    std::vector<std::vector<std::size_t>> hits(threads, std::vector<std::size_t>(self.size(), 0));
    std::vector<std::size_t> pairIndex(world.numberOfBodies() * world.numberOfBodies(), 0);
    for (std::size_t k = 0; k < self.size(); ++k)
        pairIndex[self.pairs()[k].first * world.numberOfBodies() + self.pairs()[k].second] = k;

    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    auto work = [&](unsigned t)
    {
        model::RobotData data(robot);
        data.enforceJointLimits = false;
        WorldScratch scratch;
        WorldCollisionRequest request;
        request.scope.pairs = &self;
        request.stopAtFirst = false;
        for (std::size_t i = next++; i < sampling.samples; i = next++)
        {
            drawConfiguration(robot, sampling.seed, i, data);
            for (const BodyPair& pair : world.collide(data, request, scratch).pairs)
                ++hits[t][pairIndex[pair.first * world.numberOfBodies() + pair.second]];
            ++done;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work, t);
    if (sampling.progress)
    {
        // The calling thread reports while the others work, then joins the work itself.
        std::thread worker(work, 0);
        while (done.load() < sampling.samples)
        {
            sampling.progress(done.load(), sampling.samples);
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
        }
        worker.join();
        sampling.progress(sampling.samples, sampling.samples);
    }
    else
        work(0);
    for (std::thread& thread : pool)
        thread.join();

    SampledAllowedPairs result;
    result.robot = robot.name();
    result.samples = sampling.samples;
    result.seed = sampling.seed;
    for (std::size_t k = 0; k < self.size(); ++k)
    {
        std::size_t total = 0;
        for (const std::vector<std::size_t>& perThread : hits)
            total += perThread[k];
        if (total != 0 && total != sampling.samples)
            continue;
        const BodyPair& pair = self.pairs()[k];
        result.pairs.push_back(
            {world.body(pair.first).name, world.body(pair.second).name,
             total == 0 ? AllowedReason::NeverCollide : AllowedReason::AlwaysCollide});
    }
    return result;
}

} // namespace simox::collision
