#include <simox/planning/path_shortcutting.hpp>

#include <simox/core/exception.hpp>
#include <simox/planning/goal.hpp>

#include <algorithm>
#include <vector>

namespace simox::planning
{

namespace
{

/// Cumulative lengths: entry i is the length from the first state to state i.
std::vector<double> cumulativeLengths(const StateSpace& space, const Path& path)
{
    std::vector<double> lengths(path.size(), 0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
        lengths[i] = lengths[i - 1] + space.distance(path[i - 1], path[i]);
    return lengths;
}

/// The segment holding arc length s and the state there.
std::pair<std::size_t, State> locate(const StateSpace& space, const Path& path,
                                     const std::vector<double>& lengths, double s)
{
    std::size_t segment = static_cast<std::size_t>(
        std::upper_bound(lengths.begin(), lengths.end(), s) - lengths.begin());
    segment = std::clamp<std::size_t>(segment, 1, path.size() - 1) - 1;
    const double length = lengths[segment + 1] - lengths[segment];
    const double t = length > 0.0 ? (s - lengths[segment]) / length : 0.0;
    return {segment, space.interpolate(path[segment], path[segment + 1], std::clamp(t, 0.0, 1.0))};
}

/// A replacement motion must pass what the planners' paths passed: the motion validator, then the
/// final re-check's states, so that post-processing never returns a path the re-check refuses.
bool motionAccepted(const SpaceInformation& si, const State& from, const State& to,
                    CheckCounter* counter)
{
    return si.checkMotion(from, to, counter) &&
           !firstInvalidSegment(si, {from, to}, si.recheckResolution(), counter);
}

} // namespace

Path prunePath(const SpaceInformation& si, const Path& path, CheckCounter* counter)
{
    if (path.size() <= 2)
        return path;
    Path pruned{path.front()};
    std::size_t from = 0;
    while (from + 1 < path.size())
    {
        // The farthest state visible from `from`; the next state always is (it is the path).
        std::size_t to = path.size() - 1;
        while (to > from + 1 && !motionAccepted(si, path[from], path[to], counter))
            --to;
        pruned.push_back(path[to]);
        from = to;
    }
    return pruned;
}

Path shortcutPath(const SpaceInformation& si, const Path& path, const ShortcutOptions& options,
                  ShortcutStatistics* statistics)
{
    const StateSpace& space = si.space();
    CheckCounter counter;
    ShortcutStatistics stats;
    stats.lengthBefore = pathLength(space, path);
    Path current = options.prune ? prunePath(si, path, &counter) : path;
    Rng rng(options.seed);
    for (int attempt = 0; attempt < options.attempts && current.size() >= 2; ++attempt)
    {
        ++stats.attempts;
        const std::vector<double> lengths = cumulativeLengths(space, current);
        const double total = lengths.back();
        if (total <= 0.0)
            break;
        double s1 = uniformUnit(rng) * total;
        double s2 = uniformUnit(rng) * total;
        if (s1 > s2)
            std::swap(s1, s2);
        auto [first, a] = locate(space, current, lengths, s1);
        auto [last, b] = locate(space, current, lengths, s2);
        if (first == last)
            continue; // a straight segment cannot get shorter
        const double straight = space.distance(a, b);
        if (straight >= (s2 - s1) - 1e-9)
            continue;
        if (!motionAccepted(si, a, b, &counter))
            continue;
        Path shortened(current.begin(), current.begin() + static_cast<long>(first) + 1);
        if (space.distance(shortened.back(), a) > 0.0)
            shortened.push_back(a);
        if (space.distance(b, current[last + 1]) > 0.0)
            shortened.push_back(b);
        shortened.insert(shortened.end(), current.begin() + static_cast<long>(last) + 1,
                         current.end());
        current = std::move(shortened);
        ++stats.accepted;
    }
    if (options.prune)
        current = prunePath(si, current, &counter);
    stats.statesChecked = counter.states;
    stats.lengthAfter = pathLength(space, current);
    if (statistics)
        *statistics = stats;
    return current;
}

Path shortenSolutionRandom(const SpaceInformation& si, const Path& path, int loops,
                           int maxSegment, double samplingSize, std::uint64_t seed,
                           ShortcutStatistics* statistics)
{
    if (maxSegment < 1)
        throw Exception("shortenSolutionRandom: expected a maximum segment >= 1, got " +
                        std::to_string(maxSegment));
    const StateSpace& space = si.space();
    CheckCounter counter;
    ShortcutStatistics stats;
    stats.lengthBefore = pathLength(space, path);
    Path current = path;
    Rng rng(seed);
    for (int loop = 0; loop < loops && current.size() >= 3; ++loop)
    {
        ++stats.attempts;
        const std::size_t n = current.size();
        const std::size_t start = static_cast<std::size_t>(rng() % (n - 2));
        const std::size_t remaining = n - start - 2;
        const std::size_t end =
            start + 2 +
            static_cast<std::size_t>(rng() % std::min<std::size_t>(
                                               remaining, static_cast<std::size_t>(maxSegment)));
        double replaced = 0.0;
        for (std::size_t i = start; i < end; ++i)
            replaced += space.distance(current[i], current[i + 1]);
        if (!(space.distance(current[start], current[end]) < 0.99 * replaced))
            continue;
        if (!motionAccepted(si, current[start], current[end], &counter))
            continue;
        const Path straight = densifyPath(space, {current[start], current[end]}, samplingSize);
        Path shortened(current.begin(), current.begin() + static_cast<long>(start));
        shortened.insert(shortened.end(), straight.begin(), straight.end());
        shortened.insert(shortened.end(), current.begin() + static_cast<long>(end) + 1,
                         current.end());
        current = std::move(shortened);
        ++stats.accepted;
    }
    stats.statesChecked = counter.states;
    stats.lengthAfter = pathLength(space, current);
    if (statistics)
        *statistics = stats;
    return current;
}

} // namespace simox::planning
