#include <simox/planning/path.hpp>

#include <simox/core/exception.hpp>

#include "bisection_order.hpp"

#include <algorithm>
#include <cmath>

namespace simox::planning
{

double pathLength(const StateSpace& space, const Path& path, bool weighted)
{
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        length += weighted ? space.distance(path[i], path[i + 1])
                           : space.unweightedDistance(path[i], path[i + 1]);
    return length;
}

Path densifyPath(const StateSpace& space, const Path& path, double maxStep)
{
    if (!(maxStep > 0.0))
        throw Exception("densifyPath: expected a step > 0, got " + std::to_string(maxStep));
    Path dense;
    if (path.empty())
        return dense;
    dense.push_back(path.front());
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const double length = space.distance(path[i], path[i + 1]);
        const long pieces = std::max(1L, static_cast<long>(std::ceil(length / maxStep - 1e-9)));
        for (long k = 1; k < pieces; ++k)
            dense.push_back(space.interpolate(path[i], path[i + 1],
                                              static_cast<double>(k) / static_cast<double>(pieces)));
        dense.push_back(path[i + 1]);
    }
    return dense;
}

State pathStateAt(const StateSpace& space, const Path& path, double t)
{
    if (path.empty())
        throw Exception("pathStateAt: the path is empty");
    const double total = pathLength(space, path);
    double remaining = std::clamp(t, 0.0, 1.0) * total;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const double length = space.distance(path[i], path[i + 1]);
        if (remaining <= length && length > 0.0)
            return space.interpolate(path[i], path[i + 1], remaining / length);
        remaining -= length;
    }
    return path.back();
}

std::optional<std::size_t> firstInvalidSegment(const SpaceInformation& si, const Path& path,
                                               double step, CheckCounter* counter)
{
    if (!(step > 0.0))
        throw Exception("firstInvalidSegment: expected a step > 0, got " + std::to_string(step));
    if (path.size() == 1 && !si.isValid(path.front(), counter))
        return 0;
    State between;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        const double length = si.space().distance(path[i], path[i + 1]);
        // The same pieces as densifyPath(path, step): its states are the ones checked here.
        const long steps = std::max(1L, static_cast<long>(std::ceil(length / step - 1e-9)));
        auto valid = [&](long k)
        {
            si.space().interpolate(path[i], path[i + 1],
                                   static_cast<double>(k) / static_cast<double>(steps), between);
            return si.isValid(between, counter);
        };
        // The first state, the last, then the ones between coarse to fine: a segment through
        // an obstacle fails after a few checks instead of a walk up to it.
        if ((i == 0 && !valid(0)) || !valid(steps) || !detail::visitInBisectionOrder(steps, valid))
            return i;
    }
    return std::nullopt;
}

} // namespace simox::planning
