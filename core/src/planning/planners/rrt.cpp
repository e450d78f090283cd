#include <simox/planning/planners/rrt.hpp>

#include "rrt_tree.hpp"

namespace simox::planning
{

Rrt::Rrt()
{
    declareParam("mode", "how the tree grows: extend, connect or connect-complete", mode_);
    declareParam("goal_bias", "probability of growing towards the goal instead of a random state",
                 goalBias_, {0.0, 1.0});
    declareParam("step_size", "longest tree edge (the space's metric)", stepSize_, {1e-9, 1e9});
    declareParam("seed", "seed of the random states, for repeatable runs", seed_);
    declareParam("max_iterations", "give up after this many iterations (0: no limit)",
                 maxIterations_);
}

Rrt::~Rrt() = default;

void Rrt::getPlannerData(PlannerData& data) const
{
    if (tree_)
        tree_->exportTo(data);
}

PlannerResult Rrt::doSolve(const ProblemDefinition& problem, Termination& termination)
{
    using Code = PlannerStatus::Code;
    const rrt::GrowMode mode = rrt::growModeFromName(mode_, "mode");
    const auto* goalState = dynamic_cast<const GoalState*>(problem.goal.get());
    const bool isRegion = dynamic_cast<const GoalRegion*>(problem.goal.get()) != nullptr;
    if (!goalState && !isRegion)
        return {{Code::InvalidRequest, "rrt takes a goal state or a goal region"}, {}, {}};

    Rng rng(seed_);
    tree_ = std::make_unique<rrt::Tree>(space(), 0);
    tree_->add(problem.start, -1);
    PlannerResult result;
    for (std::uint64_t iteration = 0;; ++iteration)
    {
        if (rrt::stopRequested(termination, iteration, maxIterations_, result))
            break;
        const bool towardsGoal = goalState && uniformUnit(rng) < goalBias_;
        const State target = towardsGoal ? goalState->state() : space().sampleUniform(rng);
        const long near = tree_->nearest(target);
        const rrt::Growth growth =
            rrt::grow(spaceInformation(), counter(), *tree_, near, target, mode, stepSize_);
        // The first new node that satisfies the goal (for a goal state: the one grown onto it).
        long reached = -1;
        for (long node = growth.firstAdded; node < static_cast<long>(tree_->size()) && reached < 0;
             ++node)
            if (problem.goal->isSatisfied(tree_->state(node)))
                reached = node;
        if (reached >= 0)
        {
            const rrt::TreePath path = rrt::branchPath(*tree_, reached);
            if (const auto segment = firstFailingSegment(path.states))
            {
                path.killSegment(*segment);
                continue;
            }
            result.status = {Code::ExactSolution,
                             std::to_string(iteration + 1) + " iterations"};
            result.path = path.states;
            result.stats.iterations = iteration + 1;
            break;
        }
    }
    result.stats.vertices = tree_->size();
    return result;
}

} // namespace simox::planning
