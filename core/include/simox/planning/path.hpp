#pragma once
// A path: states joined by straight motions of the space. Lengths, resampling and a dense check.

#include <simox/core/export.hpp>
#include <simox/planning/space_information.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace simox::planning
{

using Path = std::vector<State>;

/// The sum of the segments' lengths in the space's (weighted) metric, or unweighted.
SIMOX_CORE_EXPORT double pathLength(const StateSpace& space, const Path& path,
                                    bool weighted = true);

/// The same path with states added so that no segment is longer than `maxStep` (Simox's
/// createPath); the original states are kept. Throws simox::Exception for maxStep <= 0.
SIMOX_CORE_EXPORT Path densifyPath(const StateSpace& space, const Path& path, double maxStep);

/// The state a fraction t in [0, 1] of the path's length along it.
SIMOX_CORE_EXPORT State pathStateAt(const StateSpace& space, const Path& path, double t);

/// The first segment (index of its first state) on which a state checked every `step` is
/// invalid; nothing when the whole path is valid. The states checked are those of
/// densifyPath(path, step), with si.isValid; segment by segment, each one's ends first, then the
/// states between coarse to fine (bisection order), so a segment through an obstacle fails after
/// a few checks.
SIMOX_CORE_EXPORT std::optional<std::size_t> firstInvalidSegment(const SpaceInformation& si,
                                                                 const Path& path, double step,
                                                                 CheckCounter* counter = nullptr);

} // namespace simox::planning
