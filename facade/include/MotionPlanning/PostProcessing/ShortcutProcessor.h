#pragma once
// Saba::ShortcutProcessor (spec/simox-algorithms.md 2.6): random shortcuts and pruning.

#include <MotionPlanning/Saba.h>
#include <VirtualRobot/export.h>

#include <cstdint>

namespace Saba
{

class SIMOX_FACADE_EXPORT ShortcutProcessor
{
  public:
    /// Works on a copy of `path`. Throws VirtualRobotException for a null path or space.
    ShortcutProcessor(CSpacePathPtr path, CSpaceSampledPtr cspace, bool verbose = false);

    /// `optimizeSteps` random shortcuts (shortenSolutionRandom), then pruning; the result.
    CSpacePathPtr optimize(int optimizeSteps);
    /// Simox's random shortcuts over state indices (loops, maxSolutionPathDist); the number of
    /// shortcuts taken.
    int shortenSolutionRandom(int shortenLoops = 300, int maxSolutionPathDist = 30);
    /// Removes states whose neighbours connect directly. Works on the current (shortened) path;
    /// Simox re-cloned the original first, discarding earlier shortcuts.
    void doPathPruning();
    CSpacePathPtr getOptimizedPath() const { return optimized_; }
    void setSeed(std::uint64_t seed) { seed_ = seed; }

  private:
    CSpacePathPtr original_;
    CSpacePathPtr optimized_;
    CSpaceSampledPtr cspace_;
    bool verbose_;
    std::uint64_t seed_ = 0;
};

} // namespace Saba
