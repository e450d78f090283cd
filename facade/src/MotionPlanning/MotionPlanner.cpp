#include <MotionPlanning/CSpace/CSpace.h>
#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/Planner/MotionPlanner.h>

#include <VirtualRobot/VirtualRobotException.h>

#include <iostream>
#include <limits>

namespace Saba
{

MotionPlanner::MotionPlanner(CSpacePtr cspace, std::shared_ptr<simox::planning::Planner> planner)
    : cspace_(std::move(cspace)), planner_(std::move(planner))
{
    THROW_VR_EXCEPTION_IF(!cspace_, "MotionPlanner: expected a CSpace, got null");
}

MotionPlanner::~MotionPlanner() = default;

bool MotionPlanner::setStart(const Eigen::VectorXf& config)
{
    hasStart_ = cspace_->isConfigValid(config);
    if (hasStart_)
        start_ = config;
    return hasStart_;
}

bool MotionPlanner::setGoal(const Eigen::VectorXf& config)
{
    hasGoal_ = cspace_->isConfigValid(config);
    if (hasGoal_)
        goal_ = config;
    return hasGoal_;
}

bool MotionPlanner::isInitialized() const { return hasStart_ && (hasGoal_ || !needsGoal()); }

void MotionPlanner::reset()
{
    solution_.reset();
    result_ = {};
}

simox::planning::ProblemDefinition MotionPlanner::problem() const
{
    const auto& space = cspace_->spaceInformation()->space();
    return simox::planning::ProblemDefinition::between(space, cspace_->toState(start_),
                                                       cspace_->toState(goal_));
}

bool MotionPlanner::plan(bool quiet)
{
    reset();
    if (!isInitialized())
    {
        result_.status = {simox::planning::PlannerStatus::Code::InvalidRequest,
                          needsGoal() ? "set a valid start and goal first"
                                      : "set a valid start first"};
        if (!quiet)
            std::cerr << "Saba: " << result_.status.toString() << "\n";
        return false;
    }
    planner_->setup(cspace_->spaceInformation());
    planner_->setParam("seed", static_cast<std::int64_t>(cspace_->getRandomSeed()));
    simox::planning::TerminationCondition termination;
    termination.maxIterations = maxCycles_;
    if (timeoutMs_ > 0)
        termination.timeLimitSeconds = timeoutMs_ / 1000.0;
    result_ = planner_->solve(problem(), termination);
    if (!result_.status.solved())
    {
        if (!quiet)
            std::cerr << "Saba: planning failed: " << result_.status.toString() << "\n";
        return false;
    }
    solution_ = CSpacePath::fromEnginePath(cspace_, result_.path, "Solution");
    return true;
}

} // namespace Saba
