// RRT-Connect (Kuffner and LaValle, 2000): two trees, one from the start and one from the goal,
// grown towards random samples and towards each other until they meet. An example of a third
// party's planner: it knows nothing of robots and checks states and motions only through the
// base class (isValid, checkMotion), so the same motion validator serves every planner.
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_descriptor.hpp>

#include <algorithm>
#include <vector>

namespace
{

using simox::planning::PlannerResult;
using simox::planning::PlannerStatus;
using simox::planning::State;

class RrtConnect final : public simox::planning::Planner
{
  public:
    RrtConnect()
    {
        declareParam("step_size", "longest edge added in one extension (space distance units)",
                     stepSize_);
        declareParam("max_iterations", "give up after this many samples (0: only the time limit)",
                     maxIterations_);
        declareParam("seed", "seed of the random sampler, for repeatable runs", seed_);
    }

    std::string name() const override { return "rrt-connect"; }

  protected:
    PlannerResult doSolve(const simox::planning::ProblemDefinition& problem,
                          simox::planning::Termination& termination) override
    {
        const auto* goal = dynamic_cast<const simox::planning::GoalState*>(problem.goal.get());
        if (!goal)
            return {{PlannerStatus::Code::InvalidRequest, "rrt-connect takes a goal state"}, {}, {}};
        simox::planning::Rng generator(static_cast<std::uint64_t>(seed_));

        fromStart_ = {{problem.start, -1}};
        fromGoal_ = {{goal->state(), -1}};
        if (checkMotion(problem.start, goal->state()))
            return {{PlannerStatus::Code::ExactSolution, "direct connection"},
                    {problem.start, goal->state()},
                    {}};

        Tree* growing = &fromStart_;
        Tree* other = &fromGoal_;
        for (long iteration = 0;; ++iteration)
        {
            if (termination.shouldStop(static_cast<std::uint64_t>(iteration)) ||
                (maxIterations_ > 0 && iteration >= maxIterations_))
                return {{PlannerStatus::Code::Timeout, termination.reason().empty()
                                                           ? "iteration limit reached"
                                                           : termination.reason()},
                        {},
                        {}};
            const State sample = space().sampleUniform(generator);
            const int added = extend(*growing, sample);
            if (added >= 0)
            {
                const int met = connect(*other, (*growing)[static_cast<std::size_t>(added)].state);
                if (met >= 0)
                {
                    // `added` is in the growing tree, `met` in the other; the path runs start tree
                    // first.
                    const bool growingIsStart = growing == &fromStart_;
                    PlannerResult result{{PlannerStatus::Code::ExactSolution,
                                          std::to_string(iteration + 1) + " iterations"},
                                         joinPaths(growingIsStart ? added : met,
                                                   growingIsStart ? met : added),
                                         {}};
                    result.stats.iterations = static_cast<std::uint64_t>(iteration + 1);
                    result.stats.vertices = fromStart_.size() + fromGoal_.size();
                    return result;
                }
            }
            std::swap(growing, other);
        }
    }

    void getPlannerData(simox::planning::PlannerData& data) const override
    {
        int treeId = 0;
        for (const Tree* tree : {&fromStart_, &fromGoal_})
        {
            const long offset = static_cast<long>(data.vertices.size());
            for (const Node& node : *tree)
                data.vertices.push_back(
                    {node.state, node.parent < 0 ? -1 : node.parent + offset, treeId});
            ++treeId;
        }
    }

  private:
    struct Node
    {
        State state;
        int parent;
    };
    using Tree = std::vector<Node>;

    int nearest(const Tree& tree, const State& target) const
    {
        int best = 0;
        double bestDistance = space().distance(tree[0].state, target);
        for (std::size_t i = 1; i < tree.size(); ++i)
        {
            const double distance = space().distance(tree[i].state, target);
            if (distance < bestDistance)
            {
                bestDistance = distance;
                best = static_cast<int>(i);
            }
        }
        return best;
    }

    /// One step from the nearest node towards `target`; the new node's index, or -1 if blocked.
    int extend(Tree& tree, const State& target)
    {
        const int near = nearest(tree, target);
        const State from = tree[static_cast<std::size_t>(near)].state;
        const double distance = space().distance(from, target);
        const State to = distance <= stepSize_
                             ? target
                             : space().interpolate(from, target, stepSize_ / distance);
        if (!checkMotion(from, to))
            return -1;
        tree.push_back({to, near});
        return static_cast<int>(tree.size() - 1);
    }

    /// Extends `tree` towards `target` until it reaches it (returns that node) or is blocked (-1).
    int connect(Tree& tree, const State& target)
    {
        while (true)
        {
            const int added = extend(tree, target);
            if (added < 0)
                return -1;
            if (space().distance(tree[static_cast<std::size_t>(added)].state, target) <= 0.0)
                return added;
        }
    }

    std::vector<State> joinPaths(int startNode, int goalNode) const
    {
        std::vector<State> path;
        for (int i = startNode; i >= 0; i = fromStart_[static_cast<std::size_t>(i)].parent)
            path.push_back(fromStart_[static_cast<std::size_t>(i)].state);
        std::reverse(path.begin(), path.end());
        // Both trees hold the meeting state; keep one copy.
        for (int i = fromGoal_[static_cast<std::size_t>(goalNode)].parent; i >= 0;
             i = fromGoal_[static_cast<std::size_t>(i)].parent)
            path.push_back(fromGoal_[static_cast<std::size_t>(i)].state);
        return path;
    }

    double stepSize_ = 0.5;
    long maxIterations_ = 0;
    long seed_ = 1;
    Tree fromStart_;
    Tree fromGoal_;
};

} // namespace

SIMOX_PLUGIN(simox::planning::Planner, RrtConnect, "rrt-connect",
             "RRT-Connect (SDK example): two trees that meet");
