#include <simox/kinematics/differential_ik.hpp>

#include <cmath>

namespace simox::kinematics
{
namespace
{
constexpr double kMillimetresPerRadian = 100.0; // weighs rotation against position errors

double combinedError(const model::RobotData& data, const std::vector<PoseGoal>& goals)
{
    double sum = 0.0;
    for (const PoseGoal& g : goals)
    {
        const Vector6d e = poseError(data.globalPose(g.tcp), g.goal);
        double p2 = 0.0;
        for (int axis = 0; axis < 3; ++axis)
            if (g.selection & (1u << axis))
                p2 += e[axis] * e[axis];
        sum += std::sqrt(p2);
        if (g.selection & Orientation)
            sum += kMillimetresPerRadian * e.tail<3>().norm();
    }
    return goals.empty() ? 0.0 : sum / static_cast<double>(goals.size());
}
} // namespace

void goalErrors(const model::RobotData& data, const std::vector<PoseGoal>& goals, double& positionError,
                double& orientationError)
{
    positionError = 0.0;
    orientationError = 0.0;
    for (const PoseGoal& g : goals)
    {
        const Pose& current = data.globalPose(g.tcp);
        const Eigen::Vector3d d = g.goal.translation() - current.translation();
        double p2 = 0.0;
        for (int axis = 0; axis < 3; ++axis)
            if (g.selection & (1u << axis))
                p2 += d[axis] * d[axis];
        positionError = std::max(positionError, std::sqrt(p2));
        if (g.selection & Orientation)
            orientationError = std::max(orientationError, rotationAngle(current.linear(), g.goal.linear()));
    }
}

void stackedError(const model::RobotData& data, const std::vector<PoseGoal>& goals, Eigen::VectorXd& out)
{
    Eigen::Index rows = 0;
    for (const PoseGoal& g : goals)
        rows += selectedRowCount(g.selection);
    if (out.size() != rows)
        out.resize(rows);
    Eigen::Index row = 0;
    for (const PoseGoal& g : goals)
    {
        const int n = selectedRowCount(g.selection);
        selectRows(poseError(data.globalPose(g.tcp), g.goal), g.selection, out.segment(row, n));
        row += n;
    }
}

DifferentialIkResult solveDifferentialIk(const model::RobotModel& model, model::RobotData& data,
                                         const JointGroup& group, const std::vector<PoseGoal>& goals,
                                         const DifferentialIkOptions& options, DifferentialIkWorkspace& ws)
{
    DifferentialIkResult result;
    ws.targets.resize(goals.size());
    for (std::size_t i = 0; i < goals.size(); ++i)
        ws.targets[i] = {goals[i].tcp, goals[i].selection};
    group.getValues(data, ws.q);
    double current = combinedError(data, goals);
    double step = options.stepSize;
    for (result.steps = 0; result.steps < options.maxSteps; ++result.steps)
    {
        goalErrors(data, goals, result.positionError, result.orientationError);
        if (result.positionError <= options.positionTolerance &&
            result.orientationError <= options.orientationTolerance)
        {
            result.success = true;
            return result;
        }
        computeJacobian(model, data, group, ws.targets, ws.jacobian, ws.J);
        stackedError(data, goals, ws.error);
        ws.inverse.compute(ws.J, options.method, options.inverseParameter, ws.Jinv);
        ws.dq.noalias() = ws.Jinv * (step * ws.error);
        if (!ws.dq.allFinite() || ws.dq.norm() < options.minChange)
            break;
        ws.candidate = ws.q + ws.dq;
        group.clampToLimits(ws.candidate);
        group.setValues(model, data, ws.candidate);
        const double next = combinedError(data, goals);
        if (options.checkImprovements && next > current)
        {
            group.setValues(model, data, ws.q); // undo, retry with a shorter step
            step *= 0.5;
            if (step < options.stepSize / 64.0)
                break;
            continue;
        }
        current = next;
        ws.q = ws.candidate;
        step = std::min(options.stepSize, step * 2.0);
    }
    goalErrors(data, goals, result.positionError, result.orientationError);
    result.success = result.positionError <= options.positionTolerance &&
                     result.orientationError <= options.orientationTolerance;
    return result;
}

} // namespace simox::kinematics
