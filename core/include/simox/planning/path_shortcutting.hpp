#pragma once
// Shorter paths after planning (Simox's ShortcutProcessor, OMPL's PathSimplifier): random
// shortcuts between points of the path, and pruning of states whose neighbours see each other.

#include <simox/core/export.hpp>
#include <simox/planning/path.hpp>

#include <cstdint>

namespace simox::planning
{

struct ShortcutOptions
{
    /// Random shortcut attempts.
    int attempts = 100;
    std::uint64_t seed = 0;
    /// Prune before and after the shortcuts (removes states whose neighbours connect).
    bool prune = true;
};

struct ShortcutStatistics
{
    int attempts = 0;
    int accepted = 0;
    std::size_t statesChecked = 0;
    double lengthBefore = 0.0;
    double lengthAfter = 0.0;
};

/// Shortcuts between two random points anywhere on the path (not only its states), each
/// accepted when the straight motion passes the motion validator and the final re-check (so the
/// result passes what the planners' paths passed) and
/// shorter in the space's metric; pruning before and after. The ends stay; the result is never
/// longer. Deterministic for a seed.
SIMOX_CORE_EXPORT Path shortcutPath(const SpaceInformation& si, const Path& path,
                                    const ShortcutOptions& options = {},
                                    ShortcutStatistics* statistics = nullptr);

/// Removes every state whose predecessor connects directly to a later state (greedy: from each
/// kept state, the farthest state it sees). The ends stay.
SIMOX_CORE_EXPORT Path prunePath(const SpaceInformation& si, const Path& path,
                                 CheckCounter* counter = nullptr);

/// Simox's ShortcutProcessor::shortenSolutionRandom, kept for exact comparisons: `loops`
/// times, a start index in [0, n-3] and an end index start + 2 + rand % min(remaining,
/// maxSegment); accepted when the straight motion is valid and its length is below 0.99 x the
/// replaced part's, whose states are then replaced by states every `samplingSize`. Lengths in
/// the space's metric (Simox compared an unweighted straight length with a weighted path length).
SIMOX_CORE_EXPORT Path shortenSolutionRandom(const SpaceInformation& si, const Path& path,
                                             int loops, int maxSegment, double samplingSize,
                                             std::uint64_t seed,
                                             ShortcutStatistics* statistics = nullptr);

} // namespace simox::planning
