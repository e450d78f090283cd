#pragma once
// Finding the robot's pairs that never (or always) collide by sampling configurations, computed
// once and saved, as MoveIt's setup assistant does.

#include <simox/collision/allowed_collision_matrix.hpp>
#include <simox/collision/collision_world.hpp>
#include <simox/core/export.hpp>

#include <cstdint>
#include <functional>

namespace simox::collision
{

struct AllowedPairSampling
{
    /// Configurations drawn uniformly within the joint limits (limitless joints over a turn).
    std::size_t samples = 10000;
    std::uint64_t seed = 1;
    /// Threads to sample with; 0: every core.
    unsigned threads = 0;
    /// Called now and then with (samples done, samples in all), from the calling thread.
    std::function<void(std::size_t, std::size_t)> progress;
};

/// The self pairs of `world`'s robot that collided at none of the samples (NeverCollide) or at
/// every one (AlwaysCollide). The result depends only on the world, samples and seed, not on
/// the number of threads. Throws simox::Exception when the world has no robot.
SIMOX_CORE_EXPORT SampledAllowedPairs sampleAllowedPairs(const CollisionWorld& world,
                                                         const AllowedPairSampling& sampling = {});

} // namespace simox::collision
