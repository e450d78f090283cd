#pragma once
// The tree of the RRT planners and the ways it grows towards a target (Simox's extend, connect
// and connect-complete). Internal to the built-in planners.

#include <simox/planning/planner.hpp>
#include <simox/planning/planner_data.hpp>
#include <simox/planning/space_information.hpp>

#include <string>
#include <vector>

namespace simox::planning::rrt
{

/// How a tree grows towards a target (Simox's RrtMethod).
enum class GrowMode
{
    Extend,          ///< one step of at most the step size
    Connect,         ///< as far as valid towards the target, a node every step size
    ConnectComplete, ///< the whole way or not at all
};

/// "extend", "connect", "connect-complete" -> the mode; throws simox::Exception naming the
/// accepted values otherwise.
GrowMode growModeFromName(const std::string& name, const std::string& parameter);

enum class GrowResult
{
    Failed,  ///< no node added
    Partial, ///< nodes added, the target not reached
    Reached, ///< the last node added is the target
};

struct Growth
{
    GrowResult result = GrowResult::Failed;
    /// The last node added (the node grown from when none was).
    long last = -1;
    /// The first node added; == size() before growing when none was.
    long firstAdded = -1;
};

class Tree
{
  public:
    Tree(const StateSpace& space, int id);

    long add(const State& state, long parent);
    std::size_t size() const { return states_.size(); }
    bool empty() const { return states_.empty(); }
    const State& state(long node) const { return states_[static_cast<std::size_t>(node)]; }
    long parent(long node) const { return parents_[static_cast<std::size_t>(node)]; }
    void clear();

    /// The live node nearest `target` in the space's metric (a linear scan); -1 for an empty
    /// tree.
    long nearest(const State& target) const;
    /// The states from the node's root to the node.
    std::vector<State> branch(long node) const;
    /// The nodes from the node's root to the node.
    std::vector<long> branchNodes(long node) const;
    /// Takes `node` and its subtree out of the search (the edge into it failed the planner's
    /// final re-check): nearest() no longer returns them.
    void kill(long node);
    void exportTo(PlannerData& data) const;

  private:
    const StateSpace* space_;
    int id_;
    std::vector<State> states_;
    std::vector<long> parents_;
    std::vector<char> dead_;
    /// The states again, row after row, for the nearest-neighbour scan (contiguous memory).
    std::vector<double> flat_;
    std::vector<double> squaredWeights_;
};

/// Grows `tree` from node `from` towards `target` in `mode`, a node at most `stepSize` from the
/// previous one. Motions are checked by the space information's motion validator.
Growth grow(const SpaceInformation& si, CheckCounter& counter, Tree& tree, long from,
            const State& target, GrowMode mode, double stepSize);
/// The same with motions checked by `motion` (e.g. a coarser validator of a lazy search, whose
/// paths the final re-check completes).
Growth grow(const SpaceInformation& si, const MotionValidator& motion, CheckCounter& counter,
            Tree& tree, long from, const State& target, GrowMode mode, double stepSize);

/// Whether the search ends before iteration `iteration`: the termination condition or the
/// planner's own max_iterations (0: none). When it does, `result` says why (a Timeout).
bool stopRequested(Termination& termination, std::uint64_t iteration,
                   std::uint64_t maxIterations, PlannerResult& result);

/// A path through one or two trees, with the tree node of each state.
struct TreePath
{
    std::vector<State> states;
    struct Owner
    {
        Tree* tree;
        long node;
    };
    std::vector<Owner> owners;

    /// Kills the tree node below the edge that segment `segment` follows (the child; for the
    /// step from the start tree into the goal tree, the start tree's leaf).
    void killSegment(std::size_t segment) const;
};

/// The branch from the tree's root to `node`.
TreePath branchPath(Tree& tree, long node);

/// The start tree's branch to `startNode`, then the goal tree's branch from `goalNode` back to
/// its root; when both nodes hold the same state it appears once.
TreePath joinBranches(Tree& startTree, long startNode, Tree& goalTree, long goalNode);

} // namespace simox::planning::rrt
