#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/PostProcessing/ShortcutProcessor.h>

#include <VirtualRobot/VirtualRobotException.h>

#include <simox/planning/path_shortcutting.hpp>

#include <iostream>

namespace Saba
{

ShortcutProcessor::ShortcutProcessor(CSpacePathPtr path, CSpaceSampledPtr cspace, bool verbose)
    : original_(std::move(path)), cspace_(std::move(cspace)), verbose_(verbose)
{
    THROW_VR_EXCEPTION_IF(!original_ || !cspace_,
                          "ShortcutProcessor: expected a path and a CSpace, got null");
    optimized_ = original_->clone();
}

int ShortcutProcessor::shortenSolutionRandom(int shortenLoops, int maxSolutionPathDist)
{
    simox::planning::ShortcutStatistics stats;
    const simox::planning::Path shortened = simox::planning::shortenSolutionRandom(
        *cspace_->spaceInformation(), optimized_->toEnginePath(), shortenLoops,
        maxSolutionPathDist, cspace_->getSamplingSize(), seed_, &stats);
    optimized_ = CSpacePath::fromEnginePath(cspace_, shortened, optimized_->getName());
    if (verbose_)
        std::cerr << "ShortcutProcessor: " << stats.accepted << " of " << stats.attempts
                  << " shortcuts, length " << stats.lengthBefore << " -> " << stats.lengthAfter
                  << "\n";
    return stats.accepted;
}

void ShortcutProcessor::doPathPruning()
{
    optimized_ = CSpacePath::fromEnginePath(
        cspace_,
        simox::planning::prunePath(*cspace_->spaceInformation(), optimized_->toEnginePath()),
        optimized_->getName());
}

CSpacePathPtr ShortcutProcessor::optimize(int optimizeSteps)
{
    shortenSolutionRandom(optimizeSteps);
    doPathPruning();
    return optimized_;
}

} // namespace Saba
