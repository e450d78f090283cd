#pragma once
// Simox's GraspEvaluationPoseUncertainty: how well a grasp survives an object that is not quite
// where it was thought to be. The hand goes to the grasp's TCP pose for the object moved by a
// random offset, closes, and is rated; the result is the force-closure rate and mean quality.

#include <simox/core/export.hpp>
#include <simox/grasping/grasp_planner.hpp>

#include <cstdint>

namespace simox::grasping
{

struct PoseUncertaintySettings
{
    /// Position offset (mm) and rotation offset (rad) per axis: the standard deviations with
    /// normal sampling, else the bounds of a uniform one (Simox: 10 mm, 5 degrees, normal).
    double position = 10.0;
    double angle = 5.0 * M_PI / 180.0;
    bool normalDistribution = true;
    std::size_t samples = 100;
    std::uint64_t seed = 0;
};

struct PoseUncertaintyResult
{
    std::size_t samples = 0;
    std::size_t forceClosure = 0;
    /// Samples where the open hand already touched the moved object (rated as failures).
    std::size_t openHandCollisions = 0;
    double forceClosureRate = 0.0;
    /// Mean quality over every sample (a failed one counts 0), and over the force-closure ones.
    double averageQuality = 0.0;
    double averageForceClosureQuality = 0.0;
};

/// Rates `grasp` (its transform and preshape) under `settings.samples` random object offsets,
/// with the planner's approach (hand world, object), quality measure and settings. `start`: the
/// robot's data (its joint values outside the hand). Seeded: the same seed, the same result.
SIMOX_CORE_EXPORT PoseUncertaintyResult evaluatePoseUncertainty(const GraspPlanner& planner,
                                                                const Grasp& grasp,
                                                                const model::RobotData& start,
                                                                const PoseUncertaintySettings& settings = {});

} // namespace simox::grasping
