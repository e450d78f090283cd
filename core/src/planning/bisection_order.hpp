#pragma once
// The coarse-to-fine order in which motions are checked (internal to the planning sources): the
// indices 1 .. parts - 1 of a motion split into `parts` equal pieces, the middle of the range
// first, then the middles of its halves, level by level (Simox's bisection order; OMPL's
// DiscreteMotionValidator visits the same indices in the same order).

namespace simox::planning::detail
{

/// The middles of the ranges `depth` halvings below [low, high], left to right. `reached` is set
/// when any range is that deep.
template <class Visit>
bool visitBisectionLevel(long low, long high, int depth, Visit& visit, bool& reached)
{
    if (low > high)
        return true;
    const long mid = low + (high - low) / 2;
    if (depth == 0)
    {
        reached = true;
        return visit(mid);
    }
    return visitBisectionLevel(low, mid - 1, depth - 1, visit, reached) &&
           visitBisectionLevel(mid + 1, high, depth - 1, visit, reached);
}

/// Calls `visit(k)` for k = 1 .. parts - 1 in bisection order until it returns false; returns
/// whether every call returned true. Level by level without a queue (nothing allocated, no
/// per-thread state); the ranges above a level are walked again for it, a few integer steps per
/// state against a validity check each.
template <class Visit> bool visitInBisectionOrder(long parts, Visit&& visit)
{
    for (int depth = 0;; ++depth)
    {
        bool reached = false;
        if (!visitBisectionLevel(1, parts - 1, depth, visit, reached))
            return false;
        if (!reached)
            return true;
    }
}

} // namespace simox::planning::detail
