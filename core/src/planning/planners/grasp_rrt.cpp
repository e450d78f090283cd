#include <simox/planning/planners/grasp_rrt.hpp>

#include "rrt_tree.hpp"

#include <cmath>
#include <utility>

namespace simox::planning
{

GraspGoal::GraspGoal(std::shared_ptr<GraspHypothesisEvaluator> evaluator, double minScore)
    : evaluator_(std::move(evaluator)), minScore_(minScore)
{
    if (!evaluator_)
        throw Exception("GraspGoal: expected a grasp hypothesis evaluator, got null");
    if (!std::isfinite(minScore_))
        throw Exception("GraspGoal: expected a finite minimum score, got " +
                        std::to_string(minScore_));
}

void GraspGoal::reset()
{
    grasps_.clear();
    evaluator_->reset();
}

double GraspGoal::distanceTo(const State& state) const
{
    return evaluator_->distanceToObject(state);
}

bool GraspGoal::isSatisfied(const State& state) const
{
    for (const FoundGrasp& grasp : grasps_)
        if (accepts(grasp) && grasp.state.size() == state.size() &&
            (grasp.state - state).norm() <= 1e-9)
            return true;
    return false;
}

GraspRrt::GraspRrt()
{
    declareParam("grasp_probability",
                 "probability of a grasp hypothesis from a node near the object per iteration",
                 graspProbability_, {0.0, 1.0});
    declareParam("candidate_radius",
                 "nodes whose grasp centre is within this distance of the object (mm) are tried",
                 candidateRadius_, {0.0, 1e12});
    declareParam("max_approach_steps", "Cartesian steps of one approach at most",
                 maxApproachSteps_);
    declareParam("mode",
                 "how the tree grows towards random states: extend, connect or "
                 "connect-complete",
                 mode_);
    declareParam("step_size", "longest tree edge (the space's metric)", stepSize_, {1e-9, 1e9});
    declareParam("seed", "seed of the random states, for repeatable runs", seed_);
    declareParam("max_iterations", "give up after this many iterations (0: no limit)",
                 maxIterations_);
}

GraspRrt::~GraspRrt() = default;

void GraspRrt::getPlannerData(PlannerData& data) const
{
    if (tree_)
        tree_->exportTo(data);
}

PlannerResult GraspRrt::doSolve(const ProblemDefinition& problem, Termination& termination)
{
    using Code = PlannerStatus::Code;
    auto* goal = dynamic_cast<GraspGoal*>(problem.goal.get());
    if (!goal)
        return {{Code::InvalidRequest, "grasp-rrt takes a GraspGoal"}, {}, {}};
    const rrt::GrowMode mode = rrt::growModeFromName(mode_, "mode");
    goal->reset();
    GraspHypothesisEvaluator& evaluator = goal->evaluator();

    Rng rng(seed_);
    tree_ = std::make_unique<rrt::Tree>(space(), 0);
    hypotheses_ = 0;
    // Nodes near the object not yet tried (Simox keeps them per face of an approach sphere and
    // takes one of the least used face; here one at random).
    std::vector<long> candidates;
    const auto registerNode = [&](long node)
    {
        if (evaluator.distanceToObject(tree_->state(node)) <= candidateRadius_)
            candidates.push_back(node);
    };
    registerNode(tree_->add(problem.start, -1));

    PlannerResult result;
    for (std::uint64_t iteration = 0;; ++iteration)
    {
        if (termination.shouldStop(iteration) ||
            (maxIterations_ != 0 && iteration >= maxIterations_))
        {
            result.status = {Code::Timeout,
                             (termination.reason().empty()
                                  ? std::string("iteration limit (max_iterations) reached")
                                  : termination.reason()) +
                                 "; " + std::to_string(hypotheses_) + " grasp hypotheses, " +
                                 std::to_string(goal->grasps().size()) + " graspable poses"};
            result.stats.iterations = iteration;
            break;
        }
        if (!candidates.empty() && uniformUnit(rng) < graspProbability_)
        {
            // A grasp hypothesis from a random candidate, which is then used up.
            const std::size_t pick =
                std::min(candidates.size() - 1,
                         static_cast<std::size_t>(uniformUnit(rng) *
                                                  static_cast<double>(candidates.size())));
            const long from = candidates[pick];
            candidates[pick] = candidates.back();
            candidates.pop_back();
            ++hypotheses_;
            std::unique_ptr<GraspApproach> approach = evaluator.beginApproach(tree_->state(from));
            if (!approach)
                continue;
            long current = from;
            bool scoreIt = false;
            State next;
            for (std::uint64_t step = 0; step < maxApproachSteps_; ++step)
            {
                const ApproachStep done = approach->step(tree_->state(current), next);
                if (done == ApproachStep::Trapped)
                    break;
                if (!space().satisfiesBounds(next))
                    break; // trapped at a joint limit
                if (!checkMotion(tree_->state(current), next))
                {
                    scoreIt = true; // a collision: the last free state is scored
                    break;
                }
                current = tree_->add(next, current);
                if (done == ApproachStep::Reached)
                {
                    scoreIt = true;
                    break;
                }
            }
            if (!scoreIt || current == from)
                continue;
            const GraspScore rated = evaluator.score(tree_->state(current));
            if (!(rated.score > 0.0))
                continue;
            FoundGrasp grasp{tree_->state(current),
                             rated.score,
                             rated.forceClosure,
                             evaluator.distanceToObject(tree_->state(current)),
                             current,
                             rated.record};
            const bool accepted = goal->accepts(grasp);
            goal->add(std::move(grasp));
            if (!accepted)
                continue;
            const rrt::TreePath path = rrt::branchPath(*tree_, current);
            if (const auto segment = firstFailingSegment(path.states))
            {
                // The approach clipped an obstacle between checked states: not this grasp.
                path.killSegment(*segment);
                continue;
            }
            result.status = {Code::ExactSolution, std::to_string(iteration + 1) + " iterations, " +
                                                      std::to_string(hypotheses_) +
                                                      " grasp hypotheses"};
            result.path = path.states;
            result.stats.iterations = iteration + 1;
            break;
        }
        const State target = space().sampleUniform(rng);
        const long near = tree_->nearest(target);
        const rrt::Growth growth =
            rrt::grow(spaceInformation(), counter(), *tree_, near, target, mode, stepSize_);
        if (growth.result != rrt::GrowResult::Failed)
            for (long node = growth.firstAdded; node < static_cast<long>(tree_->size()); ++node)
                registerNode(node);
    }
    result.stats.vertices = tree_->size();
    return result;
}

} // namespace simox::planning
