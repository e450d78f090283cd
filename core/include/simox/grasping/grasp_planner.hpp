#pragma once
// Simox's GenericGraspPlanner over the engine: approach, close, rate, keep. Attempt k draws its
// randomness from (seed, k) alone, so a seed gives the same grasps whatever the thread count;
// candidates are evaluated on several threads at once, each with its own RobotData.

#include <simox/core/export.hpp>
#include <simox/grasping/grasp.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/grasping/surface_normal_approach.hpp>
#include <simox/model/robot_data.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace simox::grasping
{

struct GraspPlannerSettings
{
    /// Grasps rated below this are rejected.
    double minQuality = 0.0;
    /// Reject grasps without force closure.
    bool forceClosure = true;
    /// With fewer than 2 contacts, back off along the approach normal and close again.
    bool retreatOnLowContacts = true;
    double retreatStep = 5.0; ///< mm
    int retreatSteps = 10;
    /// closeActors' step (rad or mm).
    double closingStep = 0.02;
    /// Static parts within this distance (mm) of the object become contacts.
    double staticContactDistance = 3.0;
    /// Grasp names are namePrefix + index ("Grasp 0", ...).
    std::string namePrefix = "Grasp ";
    /// The grasps' creation string; "" : "Simox - GraspStudio - <measure name>".
    std::string creationMethod;
};

enum class CandidateVerdict
{
    Valid,
    NoApproach,   ///< backing off never freed the hand
    Collision,    ///< the hand touches an obstacle
    FewContacts,  ///< fewer than 2 contacts
    NoForceClosure,
    LowQuality
};

SIMOX_CORE_EXPORT const char* toString(CandidateVerdict verdict);

/// One evaluated attempt.
struct GraspCandidate
{
    std::size_t attempt = 0;
    CandidateVerdict verdict = CandidateVerdict::NoApproach;
    /// Filled for every candidate that got as far as closing.
    Grasp grasp;
    std::string qualityReason;
    double evaluationMs = 0.0;
};

struct GraspPlanRequest
{
    /// Valid grasps wanted.
    std::size_t grasps = 1;
    /// Wall-clock limit in seconds; 0: none (Simox treated 0 as already expired).
    double timeoutSeconds = 0.0;
    /// Attempts before giving up; 0: 1000 per wanted grasp.
    std::size_t maxAttempts = 0;
    std::uint64_t seed = 0;
    /// The first attempt's index: a later plan() with the same seed can go on where an earlier
    /// one stopped instead of repeating its attempts.
    std::size_t firstAttempt = 0;
    /// Threads evaluating candidates; 0: one per core.
    unsigned threads = 1;
    /// Called after each attempt (from the thread that made it, serialised) with the
    /// statistics so far; return false to stop.
    std::function<bool(const struct GraspPlannerStatistics&)> progress;
};

struct GraspPlannerStatistics
{
    std::size_t generated = 0;
    std::size_t valid = 0;
    std::size_t rejectedNoApproach = 0;
    std::size_t rejectedCollision = 0;
    std::size_t rejectedContacts = 0;
    std::size_t rejectedForceClosure = 0;
    std::size_t rejectedQuality = 0;
    double wallMs = 0.0;
    /// Summed over every attempt (all threads).
    double evaluationMs = 0.0;
    double msPerAttempt() const { return generated ? evaluationMs / generated : 0.0; }
    /// Wall-clock time per valid grasp.
    double msPerGrasp() const { return valid ? wallMs / valid : 0.0; }
    bool timedOut = false;
};

struct GraspPlanResult
{
    /// The first `grasps` valid candidates in attempt order (fewer on timeout or attempt limit).
    std::vector<Grasp> grasps;
    /// One past the last attempt made (the next plan's firstAttempt).
    std::size_t nextAttempt = 0;
    GraspPlannerStatistics stats;
};

class SIMOX_CORE_EXPORT GraspPlanner
{
  public:
    /// `obstacles` of the approach's hand world make an attempt invalid when touched. Throws
    /// simox::Exception for a null measure or object.
    GraspPlanner(SurfaceNormalApproach approach, GraspObjectPtr object,
                 std::shared_ptr<const GraspQualityMeasure> quality, GraspPlannerSettings settings = {});

    const SurfaceNormalApproach& approach() const { return approach_; }
    const GraspObject& object() const { return *object_; }
    const GraspQualityMeasure& quality() const { return *quality_; }
    const GraspPlannerSettings& settings() const { return settings_; }

    /// Attempt `attempt` of a plan with `seed`, evaluated in `data` (left at the closed grasp).
    GraspCandidate evaluate(std::uint64_t seed, std::size_t attempt, model::RobotData& data,
                            collision::WorldScratch& scratch) const;
    /// Rates the hand as it is in `data` (contacts on the object, quality, force closure): the
    /// closing and rating part of evaluate(), for grasps given by pose. `approachDirection`:
    /// where the palm moves towards the object (for static-part contacts).
    GraspCandidate rateClosed(model::RobotData& data, const Eigen::Vector3d& approachDirection,
                              collision::WorldScratch& scratch) const;

    /// Runs attempts until request.grasps are valid, the time or attempt limit is reached, or
    /// progress says stop. `start` gives the robot's data (its joint values outside the hand).
    GraspPlanResult plan(const GraspPlanRequest& request, const model::RobotData& start) const;

  private:
    SurfaceNormalApproach approach_;
    GraspObjectPtr object_;
    std::shared_ptr<const GraspQualityMeasure> quality_;
    GraspPlannerSettings settings_;
};

} // namespace simox::grasping
