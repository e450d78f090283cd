#include <simox/planning/planners/birrt.hpp>

#include "rrt_tree.hpp"

#include <utility>

namespace simox::planning
{

BiRrt::BiRrt() { declareParams(); }

BiRrt::BiRrt(bool requireSampler) : requireSampler_(requireSampler) { declareParams(); }

BiRrt::~BiRrt() = default;

void BiRrt::declareParams()
{
    declareParam("mode_a",
                 "how a tree grows towards a random state: extend, connect or connect-complete",
                 modeA_);
    declareParam("mode_b",
                 "how the other tree grows towards the new node: extend, connect or "
                 "connect-complete",
                 modeB_);
    declareParam("step_size", "longest tree edge (the space's metric)", stepSize_, {1e-9, 1e9});
    declareParam("goal_probability",
                 "with a goal sampler: probability per iteration of sampling a new goal root",
                 goalProbability_, {0.0, 1.0});
    declareParam("lazy_factor",
                 "the trees' motions are checked this many times more coarsely than the motion "
                 "validator's resolution; a path is completed by the final re-check when the "
                 "trees meet, and a failing edge leaves the trees (default 4; 1: every edge "
                 "at the resolution, as Simox)",
                 lazyFactor_, {1.0, 1e6});
    declareParam("seed", "seed of the random states, for repeatable runs", seed_);
    declareParam("max_iterations", "give up after this many iterations (0: no limit)",
                 maxIterations_);
}

void BiRrt::getPlannerData(PlannerData& data) const
{
    if (startTree_)
        startTree_->exportTo(data);
    if (goalTree_)
        goalTree_->exportTo(data);
}

PlannerResult BiRrt::doSolve(const ProblemDefinition& problem, Termination& termination)
{
    using Code = PlannerStatus::Code;
    const rrt::GrowMode modeA = rrt::growModeFromName(modeA_, "mode_a");
    const rrt::GrowMode modeB = rrt::growModeFromName(modeB_, "mode_b");
    const auto* goalState = dynamic_cast<const GoalState*>(problem.goal.get());
    auto* sampler = dynamic_cast<GoalSampler*>(problem.goal.get());
    if (requireSampler_ && !sampler)
        return {{Code::InvalidRequest, name() + " takes a goal sampler (e.g. IK solutions)"}, {}, {}};
    if (!goalState && !sampler)
        return {{Code::InvalidRequest, name() + " takes a goal state or a goal sampler"}, {}, {}};

    // Lazy: the trees check their motions coarsely (a DiscreteMotionValidator of lazy_factor x
    // the resolution); the states between are checked only on a path that joins the trees, by
    // the final re-check (which caches what passed), and a failing edge leaves the trees.
    // Other motion validators (continuous, certified) are used as they are.
    const MotionValidator* motion = &spaceInformation().motionValidator();
    std::unique_ptr<DiscreteMotionValidator> lazyMotion;
    if (lazyFactor_ > 1.0 && dynamic_cast<const DiscreteMotionValidator*>(motion))
    {
        const std::shared_ptr<const StateValidityChecker> checker(
            std::shared_ptr<const StateValidityChecker>(), &spaceInformation().checker());
        lazyMotion = std::make_unique<DiscreteMotionValidator>(
            spaceInformation().spacePtr(), checker, lazyFactor_ * spaceInformation().resolution());
        motion = lazyMotion.get();
    }

    Rng rng(seed_);
    startTree_ = std::make_unique<rrt::Tree>(space(), 0);
    goalTree_ = std::make_unique<rrt::Tree>(space(), 1);
    startTree_->add(problem.start, -1);
    if (goalState)
        goalTree_->add(goalState->state(), -1);

    PlannerResult result;
    // True when the joined path passes the final re-check; otherwise the failing edge leaves
    // the search and it goes on.
    auto finish = [&](long startNode, long goalNode, std::uint64_t iteration)
    {
        const rrt::TreePath path = rrt::joinBranches(*startTree_, startNode, *goalTree_, goalNode);
        if (const auto segment = firstFailingSegment(path.states))
        {
            path.killSegment(*segment);
            return false;
        }
        result.status = {Code::ExactSolution, std::to_string(iteration + 1) + " iterations"};
        result.path = path.states;
        result.stats.iterations = iteration + 1;
        return true;
    };

    // Straight to the goal first (Simox's BiRrt does not try): a free line ends the search in one
    // walk, and a blocked one leaves its valid part in the start tree.
    if (goalState)
    {
        const rrt::Growth direct = rrt::grow(spaceInformation(), *motion, counter(), *startTree_, 0,
                                             goalState->state(), rrt::GrowMode::Connect, stepSize_);
        if (direct.result == rrt::GrowResult::Reached && finish(direct.last, 0, 0))
        {
            result.stats.vertices = startTree_->size() + goalTree_->size();
            return result;
        }
    }

    rrt::Tree* grown = startTree_.get();
    rrt::Tree* other = goalTree_.get();
    for (std::uint64_t iteration = 0;; ++iteration)
    {
        if (rrt::stopRequested(termination, iteration, maxIterations_, result))
            break;
        if (sampler)
        {
            if (goalTree_->empty() && !sampler->canSample())
            {
                result.status = {Code::InvalidGoal, "the goal sampler gave no valid goal"};
                result.stats.iterations = iteration;
                break;
            }
            if (sampler->canSample() &&
                (goalTree_->empty() || uniformUnit(rng) < goalProbability_))
            {
                // A new goal root (Simox: connect it completely to the goal tree, else a new
                // root), then try the start tree towards it directly.
                std::optional<State> goal = sampler->sampleGoal(rng);
                if (!goal || !isValid(*goal))
                    continue;
                long root = -1;
                if (!goalTree_->empty())
                {
                    const long near = goalTree_->nearest(*goal);
                    const rrt::Growth joined =
                        rrt::grow(spaceInformation(), *motion, counter(), *goalTree_, near, *goal,
                                  rrt::GrowMode::ConnectComplete, stepSize_);
                    if (joined.result == rrt::GrowResult::Reached)
                        root = joined.last;
                }
                if (root < 0)
                    root = goalTree_->add(*goal, -1);
                const long near = startTree_->nearest(*goal);
                const rrt::Growth toGoal = rrt::grow(spaceInformation(), *motion, counter(), *startTree_,
                                                     near, *goal, modeB, stepSize_);
                if (toGoal.result == rrt::GrowResult::Reached && finish(toGoal.last, root, iteration))
                    break;
                continue;
            }
        }
        const State sample = space().sampleUniform(rng);
        if (!isValid(sample))
            continue;
        const rrt::Growth a = rrt::grow(spaceInformation(), *motion, counter(), *grown,
                                        grown->nearest(sample), sample, modeA, stepSize_);
        if (a.result != rrt::GrowResult::Failed)
        {
            const State& meet = grown->state(a.last);
            const rrt::Growth b = rrt::grow(spaceInformation(), *motion, counter(), *other,
                                            other->nearest(meet), meet, modeB, stepSize_);
            const bool grownIsStart = grown == startTree_.get();
            if (b.result == rrt::GrowResult::Reached &&
                finish(grownIsStart ? a.last : b.last, grownIsStart ? b.last : a.last, iteration))
                break;
        }
        std::swap(grown, other);
    }
    result.stats.vertices = startTree_->size() + goalTree_->size();
    return result;
}

} // namespace simox::planning
