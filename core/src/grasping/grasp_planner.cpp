#include <simox/core/exception.hpp>
#include <simox/grasping/close_actors.hpp>
#include <simox/grasping/grasp_planner.hpp>
#include <simox/model/kinematics.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

namespace simox::grasping
{

namespace
{

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The generator of attempt `attempt`: a function of (seed, attempt) only (splitmix64 mixing).
std::mt19937_64 attemptGenerator(std::uint64_t seed, std::size_t attempt)
{
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(attempt) + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return std::mt19937_64(z ^ (z >> 31));
}

} // namespace

const char* toString(CandidateVerdict verdict)
{
    switch (verdict)
    {
    case CandidateVerdict::Valid:
        return "valid";
    case CandidateVerdict::NoApproach:
        return "no approach";
    case CandidateVerdict::Collision:
        return "collision";
    case CandidateVerdict::FewContacts:
        return "fewer than 2 contacts";
    case CandidateVerdict::NoForceClosure:
        return "no force closure";
    case CandidateVerdict::LowQuality:
        return "quality below the minimum";
    }
    return "?";
}

GraspPlanner::GraspPlanner(SurfaceNormalApproach approach, GraspObjectPtr object,
                           std::shared_ptr<const GraspQualityMeasure> quality,
                           GraspPlannerSettings settings)
    : approach_(std::move(approach)), object_(std::move(object)), quality_(std::move(quality)),
      settings_(std::move(settings))
{
    SIMOX_THROW_IF(!object_, "grasp planner: expected a grasp object, got null");
    SIMOX_THROW_IF(!quality_, "grasp planner: expected a quality measure, got null");
    if (settings_.creationMethod.empty())
        settings_.creationMethod = "Simox - GraspStudio - " + quality_->name();
}

GraspCandidate GraspPlanner::rateClosed(model::RobotData& data, const Eigen::Vector3d& approachDirection,
                                        collision::WorldScratch& scratch) const
{
    const HandWorld& hand = approach_.hand();
    GraspCandidate candidate;
    CloseActorsResult closed = closeActors(hand, data, settings_.closingStep, scratch);
    addStaticPartContacts(hand, data, 0, approachDirection, closed.contacts,
                          settings_.staticContactDistance);
    const Pose objectPose = hand.target(0).pose;
    Grasp& grasp = candidate.grasp;
    grasp.robotType = hand.model().type();
    grasp.endEffector = hand.endEffector().name;
    grasp.preshape = approach_.settings().preshape;
    grasp.creationMethod = settings_.creationMethod;
    // Relative to the end effector's TCP, as Simox stores grasps (not the preshape's TCP).
    grasp.objectInTcp = data.globalPose(hand.endEffector().tcp).inverse(Eigen::Isometry) * objectPose;
    for (const model::ActorSpec& actor : hand.endEffector().actors)
        for (const model::ActorNodeSpec& n : actor.nodes)
            if (hand.model().node(n.node).joint.isMovable())
                grasp.configuration.emplace_back(hand.model().node(n.node).name,
                                                 model::jointValue(hand.model(), data, n.node));
    grasp.contacts = toGraspContacts(closed.contacts, objectPose);
    if (!hand.handAgainstObstacles().empty() &&
        hand.world().inCollision(data, &hand.handAgainstObstacles(), scratch))
    {
        candidate.verdict = CandidateVerdict::Collision;
        return candidate;
    }
    if (grasp.contacts.size() < 2)
    {
        candidate.verdict = CandidateVerdict::FewContacts;
        return candidate;
    }
    GraspQualityInput input;
    input.contacts = grasp.contacts;
    input.object = object_.get();
    const GraspQualityResult rated = quality_->evaluate(input);
    grasp.quality = rated.quality;
    grasp.forceClosure = rated.forceClosure;
    candidate.qualityReason = rated.reason;
    if (settings_.forceClosure && !rated.forceClosure)
        candidate.verdict = CandidateVerdict::NoForceClosure;
    else if (rated.quality < settings_.minQuality)
        candidate.verdict = CandidateVerdict::LowQuality;
    else
        candidate.verdict = CandidateVerdict::Valid;
    return candidate;
}

GraspCandidate GraspPlanner::evaluate(std::uint64_t seed, std::size_t attempt, model::RobotData& data,
                                      collision::WorldScratch& scratch) const
{
    const Clock::time_point start = Clock::now();
    const HandWorld& hand = approach_.hand();
    std::mt19937_64 random = attemptGenerator(seed, attempt);
    const Approach approach = approach_.sample(data, random, scratch);
    GraspCandidate candidate;
    if (!approach.found)
        candidate.verdict = CandidateVerdict::NoApproach;
    else if (!hand.handAgainstObstacles().empty() &&
             hand.world().inCollision(data, &hand.handAgainstObstacles(), scratch))
        candidate.verdict = CandidateVerdict::Collision;
    else
    {
        candidate = rateClosed(data, -approach.normal, scratch);
        if (candidate.verdict == CandidateVerdict::FewContacts && settings_.retreatOnLowContacts)
        {
            // Back off in steps, reopening before each close, until the hand closes with two
            // contacts or backing off makes it touch the object (a concave object).
            Pose gcpPose = approach.gcpPose;
            for (int step = 0; step < settings_.retreatSteps; ++step)
            {
                approach_.openHand(data);
                gcpPose.translation() += approach.normal * settings_.retreatStep;
                approach_.placeNode(data, approach_.gcp(), gcpPose);
                if (approach_.touchesObject(data, scratch))
                    break;
                GraspCandidate retried = rateClosed(data, -approach.normal, scratch);
                candidate = std::move(retried);
                if (candidate.verdict != CandidateVerdict::FewContacts)
                    break;
            }
        }
    }
    candidate.attempt = attempt;
    candidate.grasp.name = settings_.namePrefix + std::to_string(attempt);
    candidate.evaluationMs = msSince(start);
    return candidate;
}

GraspPlanResult GraspPlanner::plan(const GraspPlanRequest& request, const model::RobotData& start) const
{
    SIMOX_THROW_IF(!(request.timeoutSeconds >= 0.0),
                   "grasp planner: expected a timeout >= 0 s, got " +
                       std::to_string(request.timeoutSeconds));
    SIMOX_THROW_IF(start.q.size() != approach_.hand().model().nq(),
                   "grasp planner: expected " + std::to_string(approach_.hand().model().nq()) +
                       " joint values, got " + std::to_string(start.q.size()));
    const Clock::time_point began = Clock::now();
    const std::size_t maxAttempts = request.maxAttempts ? request.maxAttempts : 1000 * std::max<std::size_t>(request.grasps, 1);
    const unsigned threads = request.threads ? request.threads : std::max(1u, std::thread::hardware_concurrency());
    // Make the object wrench space now, not inside the first attempts' timings.
    object_->preparation(*quality_);

    GraspPlanResult result;
    std::mutex mutex;
    std::map<std::size_t, Grasp> valid; // by attempt: the first ones are the result
    std::map<std::size_t, std::pair<CandidateVerdict, double>> made; // verdict, ms by attempt
    GraspPlannerStatistics running;      // what progress() sees while the threads work
    std::atomic<std::size_t> next{request.firstAttempt};
    std::atomic<bool> stop{request.grasps == 0};
    auto count = [](GraspPlannerStatistics& s, CandidateVerdict verdict, double ms)
    {
        ++s.generated;
        s.evaluationMs += ms;
        switch (verdict)
        {
        case CandidateVerdict::Valid:
            ++s.valid;
            break;
        case CandidateVerdict::NoApproach:
            ++s.rejectedNoApproach;
            break;
        case CandidateVerdict::Collision:
            ++s.rejectedCollision;
            break;
        case CandidateVerdict::FewContacts:
            ++s.rejectedContacts;
            break;
        case CandidateVerdict::NoForceClosure:
            ++s.rejectedForceClosure;
            break;
        case CandidateVerdict::LowQuality:
            ++s.rejectedQuality;
            break;
        }
    };
    auto worker = [&]
    {
        model::RobotData data = start;
        collision::WorldScratch scratch;
        while (!stop.load())
        {
            const std::size_t attempt = next.fetch_add(1);
            if (attempt >= request.firstAttempt + maxAttempts)
                break;
            // Every attempt starts from `start`: its result must not depend on which attempt
            // this thread made before (a preshape need not set every hand joint).
            data = start;
            GraspCandidate candidate = evaluate(request.seed, attempt, data, scratch);
            std::lock_guard<std::mutex> lock(mutex);
            made[attempt] = {candidate.verdict, candidate.evaluationMs};
            count(running, candidate.verdict, candidate.evaluationMs);
            if (candidate.verdict == CandidateVerdict::Valid)
                valid.emplace(attempt, std::move(candidate.grasp));
            // Enough: every attempt below the ones still running is done, so the first
            // `grasps` valid ones by attempt are those a single thread would find.
            if (running.valid >= request.grasps)
                stop = true;
            if (request.timeoutSeconds > 0.0 && msSince(began) > 1000.0 * request.timeoutSeconds)
            {
                result.stats.timedOut = true;
                stop = true;
            }
            running.wallMs = msSince(began);
            if (request.progress && !request.progress(running))
                stop = true;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool)
        t.join();
    result.nextAttempt = made.empty() ? request.firstAttempt : made.rbegin()->first + 1;
    for (auto& [attempt, grasp] : valid)
    {
        if (result.grasps.size() == request.grasps)
            break;
        result.grasps.push_back(std::move(grasp));
        // Satisfied: go on after the last grasp kept, whichever attempts other threads made.
        if (result.grasps.size() == request.grasps)
            result.nextAttempt = attempt + 1;
    }
    // The statistics of the attempts the result stands on (those before nextAttempt), so they
    // too are the same on any number of threads; later attempts other threads made are dropped.
    for (const auto& [attempt, record] : made)
        if (attempt < result.nextAttempt)
            count(result.stats, record.first, record.second);
    result.stats.wallMs = msSince(began);
    return result;
}

} // namespace simox::grasping
