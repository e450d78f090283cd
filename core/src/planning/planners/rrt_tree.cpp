#include "rrt_tree.hpp"

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace simox::planning::rrt
{

bool stopRequested(Termination& termination, std::uint64_t iteration,
                   std::uint64_t maxIterations, PlannerResult& result)
{
    const bool overLimit = maxIterations != 0 && iteration >= maxIterations;
    if (!overLimit && !termination.shouldStop(iteration))
        return false;
    result.status = {PlannerStatus::Code::Timeout,
                     overLimit ? "iteration limit (max_iterations) reached" : termination.reason()};
    result.stats.iterations = iteration;
    return true;
}

GrowMode growModeFromName(const std::string& name, const std::string& parameter)
{
    if (name == "extend")
        return GrowMode::Extend;
    if (name == "connect")
        return GrowMode::Connect;
    if (name == "connect-complete")
        return GrowMode::ConnectComplete;
    throw Exception("parameter '" + parameter +
                    "': expected extend, connect or connect-complete, got '" + name + "'");
}

Tree::Tree(const StateSpace& space, int id) : space_(&space), id_(id)
{
    for (Eigen::Index i = 0; i < space.weights().size(); ++i)
        squaredWeights_.push_back(space.weights()[i] * space.weights()[i]);
}

long Tree::add(const State& state, long parent)
{
    flat_.insert(flat_.end(), state.data(), state.data() + state.size());
    states_.push_back(state);
    parents_.push_back(parent);
    dead_.push_back(0);
    return static_cast<long>(states_.size()) - 1;
}

void Tree::clear()
{
    states_.clear();
    parents_.clear();
    dead_.clear();
    flat_.clear();
}

void Tree::kill(long node)
{
    if (parent(node) < 0)
        return; // a root has no edge into it to blame
    dead_[static_cast<std::size_t>(node)] = 1;
    // Children come after their parents: one pass marks the subtree.
    for (std::size_t i = static_cast<std::size_t>(node) + 1; i < states_.size(); ++i)
        if (parents_[i] >= 0 && dead_[static_cast<std::size_t>(parents_[i])])
            dead_[i] = 1;
}

std::vector<long> Tree::branchNodes(long node) const
{
    std::vector<long> nodes;
    for (long i = node; i >= 0; i = parent(i))
        nodes.push_back(i);
    std::reverse(nodes.begin(), nodes.end());
    return nodes;
}

long Tree::nearest(const State& target) const
{
    if (space_->anyWraps())
    {
        long best = -1;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < states_.size(); ++i)
        {
            if (dead_[i])
                continue;
            const double d = space_->distance(states_[i], target);
            if (d < bestDistance)
            {
                bestDistance = d;
                best = static_cast<long>(i);
            }
        }
        return best;
    }
    // Without wrapping dimensions: squared weighted distances over contiguous rows, a row given
    // up as soon as its partial sum exceeds the best (the same order as the metric's minimum).
    const std::size_t n = static_cast<std::size_t>(target.size());
    const double* goal = target.data();
    const double* weights = squaredWeights_.data();
    long best = -1;
    double bestSquared = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < states_.size(); ++i)
    {
        if (dead_[i])
            continue;
        const double* row = flat_.data() + i * n;
        double sum = 0.0;
        std::size_t k = 0;
        for (; k < n && sum < bestSquared; ++k)
        {
            const double d = row[k] - goal[k];
            sum += weights[k] * d * d;
        }
        if (k == n && sum < bestSquared)
        {
            bestSquared = sum;
            best = static_cast<long>(i);
        }
    }
    return best;
}

std::vector<State> Tree::branch(long node) const
{
    std::vector<State> states;
    for (long i = node; i >= 0; i = parent(i))
        states.push_back(state(i));
    std::reverse(states.begin(), states.end());
    return states;
}

void Tree::exportTo(PlannerData& data) const
{
    const long offset = static_cast<long>(data.vertices.size());
    for (std::size_t i = 0; i < states_.size(); ++i)
        data.vertices.push_back({states_[i], parents_[i] < 0 ? -1 : parents_[i] + offset, id_});
}

namespace
{

/// Adds nodes from `from` along the straight motion to `to` up to `fraction` of it, at most
/// `stepSize` apart; the last one exactly at `end` (the state at `fraction`).
long addAlong(Tree& tree, const StateSpace& space, long from, const State& to, double fraction,
              const State& end, double stepSize)
{
    const State origin = tree.state(from);
    const double length = space.distance(origin, to) * fraction;
    const long pieces = std::max(1L, static_cast<long>(std::ceil(length / stepSize - 1e-9)));
    long parent = from;
    for (long k = 1; k < pieces; ++k)
        parent = tree.add(space.interpolate(origin, to, fraction * static_cast<double>(k) /
                                                            static_cast<double>(pieces)),
                          parent);
    return tree.add(end, parent);
}

} // namespace

Growth grow(const SpaceInformation& si, CheckCounter& counter, Tree& tree, long from,
            const State& target, GrowMode mode, double stepSize)
{
    return grow(si, si.motionValidator(), counter, tree, from, target, mode, stepSize);
}

Growth grow(const SpaceInformation& si, const MotionValidator& motion, CheckCounter& counter,
            Tree& tree, long from, const State& target, GrowMode mode, double stepSize)
{
    const StateSpace& space = si.space();
    Growth growth;
    growth.last = from;
    growth.firstAdded = static_cast<long>(tree.size());
    const double distance = space.distance(tree.state(from), target);
    if (distance <= 0.0)
    {
        growth.result = GrowResult::Reached;
        return growth;
    }
    switch (mode)
    {
    case GrowMode::Extend:
    {
        const bool reaches = distance <= stepSize;
        const State to =
            reaches ? target : space.interpolate(tree.state(from), target, stepSize / distance);
        if (!motion.checkMotion(tree.state(from), to, &counter))
            return growth;
        growth.last = tree.add(to, from);
        growth.result = reaches ? GrowResult::Reached : GrowResult::Partial;
        return growth;
    }
    case GrowMode::Connect:
    {
        const MotionProgress progress = motion.walkMotion(tree.state(from), target, &counter);
        if (progress.fraction <= 0.0)
            return growth;
        growth.last = addAlong(tree, space, from, target, progress.fraction,
                               progress.reachedEnd ? target : progress.lastValid, stepSize);
        growth.result = progress.reachedEnd ? GrowResult::Reached : GrowResult::Partial;
        return growth;
    }
    case GrowMode::ConnectComplete:
        if (!motion.checkMotion(tree.state(from), target, &counter))
            return growth;
        growth.last = addAlong(tree, space, from, target, 1.0, target, stepSize);
        growth.result = GrowResult::Reached;
        return growth;
    }
    return growth;
}

void TreePath::killSegment(std::size_t segment) const
{
    const Owner& from = owners[segment];
    const Owner& to = owners[segment + 1];
    if (from.tree != to.tree)
        from.tree->kill(from.node); // the step between the trees: drop the start tree's leaf
    else if (from.tree->parent(to.node) == from.node)
        to.tree->kill(to.node); // down a branch (the start tree)
    else
        from.tree->kill(from.node); // up a branch (the goal tree)
}

TreePath branchPath(Tree& tree, long node)
{
    TreePath path;
    for (long id : tree.branchNodes(node))
    {
        path.states.push_back(tree.state(id));
        path.owners.push_back({&tree, id});
    }
    return path;
}

TreePath joinBranches(Tree& startTree, long startNode, Tree& goalTree, long goalNode)
{
    TreePath path = branchPath(startTree, startNode);
    std::vector<long> toGoal = goalTree.branchNodes(goalNode);
    std::reverse(toGoal.begin(), toGoal.end());
    const bool same = (startTree.state(startNode) - goalTree.state(goalNode)).norm() == 0.0;
    for (std::size_t i = same ? 1 : 0; i < toGoal.size(); ++i)
    {
        path.states.push_back(goalTree.state(toGoal[i]));
        path.owners.push_back({&goalTree, toGoal[i]});
    }
    return path;
}

} // namespace simox::planning::rrt
