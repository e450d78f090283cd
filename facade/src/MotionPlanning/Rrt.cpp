#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>
#include <MotionPlanning/Planner/BiRrt.h>
#include <MotionPlanning/Planner/Rrt.h>

#include <simox/planning/planners/birrt.hpp>
#include <simox/planning/planners/rrt.hpp>

namespace Saba
{

std::string Rrt::methodName(RrtMethod mode)
{
    switch (mode)
    {
    case eExtend:
        return "extend";
    case eConnect:
        return "connect";
    case eConnectCompletePath:
        return "connect-complete";
    }
    return "connect";
}

Rrt::Rrt(CSpaceSampledPtr cspace, RrtMethod mode, float probabilityExtendToGoal,
         float samplingSize)
    : MotionPlanner(cspace, std::make_shared<simox::planning::Rrt>())
{
    // Simox's clamp, kept for its callers; the engine planner refuses values outside [0, 1].
    if (probabilityExtendToGoal <= 0.0f)
        probabilityExtendToGoal = 0.1f;
    if (probabilityExtendToGoal >= 1.0f)
        probabilityExtendToGoal = 0.9f;
    planner_->setParam("mode", methodName(mode));
    planner_->setParam("goal_bias", static_cast<double>(probabilityExtendToGoal));
    if (samplingSize > 0.0f)
        planner_->setParam("step_size", static_cast<double>(samplingSize));
    else
        planner_->setParam("step_size", static_cast<double>(cspace->getSamplingSize()));
}

bool Rrt::plan(bool quiet) { return MotionPlanner::plan(quiet); }

CSpaceTreePtr Rrt::getTree() const
{
    return CSpaceTree::fromPlannerData(cspace_, planner_->plannerData(), 0);
}

BiRrt::BiRrt(CSpaceSampledPtr cspace, Rrt::RrtMethod modeA, Rrt::RrtMethod modeB)
    : MotionPlanner(cspace, std::make_shared<simox::planning::BiRrt>())
{
    planner_->setParam("mode_a", Rrt::methodName(modeA));
    planner_->setParam("mode_b", Rrt::methodName(modeB));
    planner_->setParam("step_size", static_cast<double>(cspace->getSamplingSize()));
}

BiRrt::BiRrt(CSpaceSampledPtr cspace, std::shared_ptr<simox::planning::Planner> planner)
    : MotionPlanner(cspace, std::move(planner))
{
    planner_->setParam("step_size", static_cast<double>(cspace->getSamplingSize()));
}

bool BiRrt::plan(bool quiet) { return MotionPlanner::plan(quiet); }

CSpaceTreePtr BiRrt::getTree() const
{
    return CSpaceTree::fromPlannerData(cspace_, planner_->plannerData(), 0);
}

CSpaceTreePtr BiRrt::getTree2() const
{
    return CSpaceTree::fromPlannerData(cspace_, planner_->plannerData(), 1);
}

} // namespace Saba
