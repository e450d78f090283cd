#include <simox/planning/motion_validator.hpp>

#include <simox/core/exception.hpp>

#include "bisection_order.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace simox::planning
{

DiscreteMotionValidator::DiscreteMotionValidator(std::shared_ptr<const StateSpace> space,
                                                 std::shared_ptr<const StateValidityChecker> checker,
                                                 double resolution)
    : space_(std::move(space)), checker_(std::move(checker)), resolution_(resolution)
{
    if (!space_ || !checker_)
        throw Exception("DiscreteMotionValidator: expected a space and a checker, got null");
    if (!(resolution_ > 0.0) || !std::isfinite(resolution_))
        throw Exception("DiscreteMotionValidator: expected a resolution > 0, got " +
                        std::to_string(resolution_));
}

bool DiscreteMotionValidator::valid(const State& state, CheckCounter* counter) const
{
    if (counter)
        ++counter->states;
    return checker_->isValid(state);
}

long DiscreteMotionValidator::segments(double length) const
{
    if (length <= 1.001 * resolution_)
        return 1;
    return std::max(2L, static_cast<long>(std::ceil(length / resolution_ - 1e-9)));
}

bool DiscreteMotionValidator::checkMotion(const State& from, const State& to,
                                          CheckCounter* counter) const
{
    if (!valid(to, counter))
        return false;
    const long parts = segments(space_->distance(from, to));
    if (parts <= 1)
        return true;
    // The states k / parts, k = 1 .. parts - 1, coarse to fine: the middle of the index range
    // first, then the middles of its halves, breadth first.
    State between(from.size());
    return detail::visitInBisectionOrder(
        parts,
        [&](long k)
        {
            space_->interpolate(from, to, static_cast<double>(k) / static_cast<double>(parts),
                                between);
            return valid(between, counter);
        });
}

MotionProgress DiscreteMotionValidator::walkMotion(const State& from, const State& to,
                                                   CheckCounter* counter) const
{
    MotionProgress progress;
    progress.lastValid = from;
    const double length = space_->distance(from, to);
    const long steps = std::max(1L, static_cast<long>(std::ceil(length / resolution_ - 1e-9)));
    State next(from.size());
    for (long i = 1; i <= steps; ++i)
    {
        const double t = static_cast<double>(i) / static_cast<double>(steps);
        if (i == steps)
            next = to;
        else
            space_->interpolate(from, to, t, next);
        if (!valid(next, counter))
            return progress;
        progress.lastValid = next;
        progress.fraction = t;
    }
    progress.reachedEnd = true;
    return progress;
}

} // namespace simox::planning
