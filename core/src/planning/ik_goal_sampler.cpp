#include <simox/planning/ik_goal_sampler.hpp>

#include <simox/core/exception.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/model/kinematics.hpp>

#include <algorithm>
#include <limits>
#include <numeric>

namespace simox::planning
{

IkGoalSampler::IkGoalSampler(std::shared_ptr<const ik::IkSolverPlugin> solver,
                             std::shared_ptr<const model::RobotModel> model,
                             model::RobotData reference, std::vector<model::NodeIndex> joints,
                             model::NodeIndex tcp, std::vector<IkGoalTarget> targets,
                             std::shared_ptr<const StateValidityChecker> checker,
                             IkGoalSamplerOptions options)
    : solver_(std::move(solver)), model_(std::move(model)), reference_(std::move(reference)),
      joints_(std::move(joints)), tcp_(tcp), targets_(std::move(targets)),
      checker_(std::move(checker)), options_(options)
{
    if (!solver_ || !model_ || !checker_)
        throw Exception("IkGoalSampler: expected an IK solver, a model and a checker, got null");
    if (targets_.empty())
        throw Exception("IkGoalSampler: expected at least one target pose, got none");
    if (tcp_ < 0 || static_cast<std::size_t>(tcp_) >= model_->numberOfNodes())
        throw Exception("IkGoalSampler: expected a TCP node of robot '" + model_->name() +
                        "', got index " + std::to_string(tcp_));
    for (model::NodeIndex node : joints_)
        if (node < 0 || static_cast<std::size_t>(node) >= model_->numberOfNodes())
            throw Exception("IkGoalSampler: expected nodes of robot '" + model_->name() +
                            "', got index " + std::to_string(node));
    reference_.enforceJointLimits = false;
    reset();
}

void IkGoalSampler::reset()
{
    GoalSampler::reset();
    remaining_.resize(targets_.size());
    std::iota(remaining_.begin(), remaining_.end(), std::size_t{0});
    failures_.assign(targets_.size(), 0);
    sampledTargets_.clear();
}

Pose IkGoalSampler::tcpPoseAt(const State& state) const
{
    model::RobotData data = reference_;
    model::setJointValues(*model_, data, joints_, state);
    return data.globalPose(tcp_);
}

double IkGoalSampler::distanceTo(const State& state) const
{
    const Pose reached = tcpPoseAt(state);
    double best = std::numeric_limits<double>::infinity();
    for (const IkGoalTarget& target : targets_)
    {
        const double position = (reached.translation() - target.tcpPose.translation()).norm();
        const double angle = math::rotationAngleBetween(reached.linear(), target.tcpPose.linear());
        // Simox's pose distance: mm + 3 x rad.
        best = std::min(best, position + 3.0 * angle);
    }
    return best;
}

bool IkGoalSampler::isSatisfied(const State& state) const
{
    const Pose reached = tcpPoseAt(state);
    for (const IkGoalTarget& target : targets_)
        if ((reached.translation() - target.tcpPose.translation()).norm() <=
                2.0 * options_.positionTolerance &&
            math::rotationAngleBetween(reached.linear(), target.tcpPose.linear()) <=
                2.0 * options_.orientationTolerance)
            return true;
    return false;
}

std::optional<State> IkGoalSampler::doSampleGoal(Rng& rng)
{
    if (remaining_.empty())
        return std::nullopt;
    const std::size_t slot = static_cast<std::size_t>(rng() % remaining_.size());
    const std::size_t target = remaining_[slot];
    ik::IkProblem problem =
        ik::makeIkProblem(*model_, reference_, joints_, tcp_, targets_[target].tcpPose);
    problem.positionTolerance = options_.positionTolerance;
    problem.orientationTolerance = options_.orientationTolerance;
    problem.maxRestarts = options_.restarts;
    problem.randomSeed = rng();
    for (Eigen::Index i = 0; i < problem.seed.size(); ++i)
        problem.seed[i] = problem.lowerLimits[i] +
                          (problem.upperLimits[i] - problem.lowerLimits[i]) * uniformUnit(rng);
    problem.isValid = [this](const Eigen::VectorXd& q) { return checker_->isValid(q); };
    const ik::IkResult result = solver_->solve(problem);
    if (!result.success || !checker_->isValid(result.q))
    {
        if (++failures_[target] >= options_.attemptsPerTarget)
            remaining_.erase(remaining_.begin() + static_cast<long>(slot));
        return std::nullopt;
    }
    remaining_.erase(remaining_.begin() + static_cast<long>(slot));
    sampledTargets_.push_back(target);
    return result.q;
}

} // namespace simox::planning
