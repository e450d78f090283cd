// RRT-Connect (Kuffner and LaValle, 2000): two trees, one from the start and one from the goal,
// grown towards random samples and towards each other until they meet.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <simox/planning/planner.hpp>
#include <simox/plugin/plugin_descriptor.hpp>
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
        declareParam("resolution", "distance between states checked along an edge", resolution_);
        declareParam("max_iterations", "give up after this many samples (0: only the time limit)",
                     maxIterations_);
        declareParam("seed", "seed of the random sampler, for repeatable runs", seed_);
    }

    std::string name() const override { return "rrt-connect"; }

  protected:
    PlannerResult doSolve(const State& start, const State& goal, double timeLimitSeconds) override
    {
        using Clock = std::chrono::steady_clock;
        const auto deadline = Clock::now() + std::chrono::duration<double>(timeLimitSeconds);
        std::mt19937_64 generator(static_cast<std::uint64_t>(seed_));

        Tree fromStart;
        fromStart.nodes.push_back(Node{start, -1});
        Tree fromGoal;
        fromGoal.nodes.push_back(Node{goal, -1});
        if (motionValid(start, goal))
            return {{PlannerStatus::Code::ExactSolution, "direct connection"}, {start, goal}};

        Tree* growing = &fromStart;
        Tree* other = &fromGoal;
        for (long iteration = 0; maxIterations_ <= 0 || iteration < maxIterations_; ++iteration)
        {
            if (Clock::now() > deadline)
                return {{PlannerStatus::Code::Timeout, std::to_string(iteration) + " iterations"},
                        {}};
            const State sample = space().sampleUniform(generator);
            const int added = extend(*growing, sample);
            if (added >= 0)
            {
                const int met =
                    connect(*other, growing->nodes[static_cast<std::size_t>(added)].state);
                if (met >= 0)
                {
                    // `added` is in the growing tree, `met` in the other; the path runs start tree
                    // first.
                    const bool growingIsStart = growing == &fromStart;
                    return {{PlannerStatus::Code::ExactSolution,
                             std::to_string(iteration + 1) + " iterations"},
                            joinPaths(fromStart, growingIsStart ? added : met, fromGoal,
                                      growingIsStart ? met : added)};
                }
            }
            std::swap(growing, other);
        }
        return {{PlannerStatus::Code::Timeout, "iteration limit reached"}, {}};
    }

  private:
    struct Node
    {
        State state;
        int parent;
    };
    struct Tree
    {
        std::vector<Node> nodes;
    };

    int nearest(const Tree& tree, const State& target) const
    {
        int best = 0;
        double bestDistance = space().distance(tree.nodes[0].state, target);
        for (std::size_t i = 1; i < tree.nodes.size(); ++i)
        {
            const double distance = space().distance(tree.nodes[i].state, target);
            if (distance < bestDistance)
            {
                bestDistance = distance;
                best = static_cast<int>(i);
            }
        }
        return best;
    }

    bool motionValid(const State& from, const State& to) const
    {
        const double length = space().distance(from, to);
        const int steps = std::max(1, static_cast<int>(std::ceil(length / resolution_)));
        for (int i = 1; i <= steps; ++i)
            if (!checker().isValid(space().interpolate(from, to, static_cast<double>(i) / steps)))
                return false;
        return true;
    }

    /// One step from the nearest node towards `target`; the new node's index, or -1 if blocked.
    int extend(Tree& tree, const State& target) const
    {
        const int near = nearest(tree, target);
        const State& from = tree.nodes[static_cast<std::size_t>(near)].state;
        const double distance = space().distance(from, target);
        const State to = distance <= stepSize_
                             ? target
                             : space().interpolate(from, target, stepSize_ / distance);
        if (!motionValid(from, to))
            return -1;
        tree.nodes.push_back({to, near});
        return static_cast<int>(tree.nodes.size() - 1);
    }

    /// Extends `tree` towards `target` until it reaches it (returns that node) or is blocked (-1).
    int connect(Tree& tree, const State& target) const
    {
        while (true)
        {
            const int added = extend(tree, target);
            if (added < 0)
                return -1;
            if (space().distance(tree.nodes[static_cast<std::size_t>(added)].state, target) < 1e-12)
                return added;
        }
    }

    static std::vector<State> joinPaths(const Tree& startTree, int startNode, const Tree& goalTree,
                                        int goalNode)
    {
        std::vector<State> path;
        for (int i = startNode; i >= 0; i = startTree.nodes[static_cast<std::size_t>(i)].parent)
            path.push_back(startTree.nodes[static_cast<std::size_t>(i)].state);
        std::reverse(path.begin(), path.end());
        // Both trees hold the meeting state; keep one copy.
        for (int i = goalTree.nodes[static_cast<std::size_t>(goalNode)].parent; i >= 0;
             i = goalTree.nodes[static_cast<std::size_t>(i)].parent)
            path.push_back(goalTree.nodes[static_cast<std::size_t>(i)].state);
        return path;
    }

    double stepSize_ = 0.5;
    double resolution_ = 0.01;
    long maxIterations_ = 0;
    long seed_ = 1;
};

} // namespace

SIMOX_PLUGIN(simox::planning::Planner, RrtConnect, "rrt-connect",
             "RRT-Connect (SDK example): two trees that meet");
