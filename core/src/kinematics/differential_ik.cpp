#include <simox/kinematics/differential_ik.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace simox::kinematics
{

DifferentialIkChain::~DifferentialIkChain() = default;

namespace
{
constexpr double kMillimetresPerRadian = 100.0; // weighs rotation against position errors
constexpr double kProgress = 0.999;             // a step that lowers the error by less stalls

// The error measures over any source of TCP poses (RobotData, a DifferentialIkChain).
template <class Poses> double combinedError(const Poses& poses, const std::vector<PoseGoal>& goals)
{
    double sum = 0.0;
    for (const PoseGoal& g : goals)
    {
        const Vector6d e = poseError(poses(g.tcp), g.goal);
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

template <class Poses>
void goalErrorsOf(const Poses& poses, const std::vector<PoseGoal>& goals, double& positionError,
                  double& orientationError)
{
    positionError = 0.0;
    orientationError = 0.0;
    for (const PoseGoal& g : goals)
    {
        const Pose& current = poses(g.tcp);
        const Eigen::Vector3d d = g.goal.translation() - current.translation();
        double p2 = 0.0;
        for (int axis = 0; axis < 3; ++axis)
            if (g.selection & (1u << axis))
                p2 += d[axis] * d[axis];
        positionError = std::max(positionError, std::sqrt(p2));
        if (g.selection & Orientation)
            orientationError =
                std::max(orientationError, rotationAngle(current.linear(), g.goal.linear()));
    }
}

template <class Poses>
void stackedErrorOf(const Poses& poses, const std::vector<PoseGoal>& goals, Eigen::VectorXd& out)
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
        selectRows(poseError(poses(g.tcp), g.goal), g.selection, out.segment(row, n));
        row += n;
    }
}

struct ChainPoses
{
    const DifferentialIkChain& chain;
    const Pose& operator()(NodeIndex tcp) const { return chain.pose(tcp); }
};

struct DataPoses
{
    const model::RobotData& data;
    const Pose& operator()(NodeIndex tcp) const { return data.globalPose(tcp); }
};

bool withinTolerances(const ChainPoses& poses, const std::vector<PoseGoal>& goals,
                      const DifferentialIkOptions& options, DifferentialIkResult& result)
{
    goalErrorsOf(poses, goals, result.positionError, result.orientationError);
    return result.positionError <= options.positionTolerance &&
           result.orientationError <= options.orientationTolerance;
}

} // namespace

void goalErrors(const model::RobotData& data, const std::vector<PoseGoal>& goals,
                double& positionError, double& orientationError)
{
    goalErrorsOf(DataPoses{data}, goals, positionError, orientationError);
}

void stackedError(const model::RobotData& data, const std::vector<PoseGoal>& goals,
                  Eigen::VectorXd& out)
{
    stackedErrorOf(DataPoses{data}, goals, out);
}

DifferentialIkResult solveDifferentialIk(DifferentialIkChain& chain,
                                         const std::vector<PoseGoal>& goals,
                                         const DifferentialIkOptions& options,
                                         DifferentialIkWorkspace& ws)
{
    const ChainPoses poses{chain};
    DifferentialIkResult result;
    ws.targets.resize(goals.size());
    for (std::size_t i = 0; i < goals.size(); ++i)
        ws.targets[i] = {goals[i].tcp, goals[i].selection};
    chain.getValues(ws.q);
    double current = combinedError(poses, goals);
    double step = options.stepSize;
    int sinceProgress = 0;
    // A pass that ends the attempt before stepping (within tolerance, stuck) is not counted.
    for (result.steps = 0; result.steps < options.maxSteps; ++result.steps)
    {
        if (withinTolerances(poses, goals, options, result))
        {
            result.success = true;
            return result;
        }
        if (step < options.stepSize / 64.0 ||
            (options.stallSteps > 0 && sinceProgress >= options.stallSteps))
            break;
        chain.jacobian(ws.targets, ws.jacobian, ws.J);
        stackedErrorOf(poses, goals, ws.error);
        ws.inverse.compute(ws.J, options.method, options.inverseParameter, ws.Jinv);
        ws.dq.noalias() = ws.Jinv * (step * ws.error);
        if (!ws.dq.allFinite() || ws.dq.norm() < options.minChange)
            break;
        ws.candidate = ws.q + ws.dq;
        chain.clampToLimits(ws.candidate);
        chain.setValues(ws.candidate);
        const double next = combinedError(poses, goals);
        if (options.checkImprovements && !(next < current))
        {
            chain.setValues(ws.q); // undo, retry with a shorter step
            step *= 0.5;
            ++sinceProgress;
            continue;
        }
        sinceProgress = next < kProgress * current ? 0 : sinceProgress + 1;
        current = next;
        ws.q = ws.candidate;
        step = std::min(options.stepSize, step * 2.0);
    }
    result.success = withinTolerances(poses, goals, options, result);
    return result;
}

DifferentialIkResult solveDifferentialIk(const model::RobotModel& model, model::RobotData& data,
                                         const JointGroup& group,
                                         const std::vector<PoseGoal>& goals,
                                         const DifferentialIkOptions& options,
                                         DifferentialIkWorkspace& ws)
{
    ModelIkChain chain(model, data, group);
    return solveDifferentialIk(chain, goals, options, ws);
}

DifferentialIkSearchResult searchDifferentialIk(DifferentialIkChain& chain,
                                                const std::vector<PoseGoal>& goals,
                                                const DifferentialIkOptions& options,
                                                const DifferentialIkSearch& search,
                                                DifferentialIkWorkspace& ws)
{
    const ChainPoses poses{chain};
    DifferentialIkSearchResult result;
    DifferentialIkOptions attempt = options;
    double bestError = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best;
    for (;;)
    {
        ++result.attempts;
        if (search.maxTotalSteps >= 0)
            attempt.maxSteps = std::min(options.maxSteps, search.maxTotalSteps - result.steps);
        const DifferentialIkResult r = solveDifferentialIk(chain, goals, attempt, ws);
        result.steps += r.steps;
        chain.getValues(result.q);
        if (r.success && (!search.accept || search.accept(result.q)))
        {
            result.success = true;
            return result;
        }
        const double error = combinedError(poses, goals);
        if (error <= bestError) // ties: the later attempt, as the chain is already there
        {
            bestError = error;
            best = result.q;
        }
        const bool budgetLeft = search.maxTotalSteps < 0 || result.steps < search.maxTotalSteps;
        if (result.attempts >= search.maxAttempts || !budgetLeft || !search.restart ||
            (search.stop && search.stop()))
            break;
        Eigen::VectorXd q;
        search.restart(q);
        chain.setValues(q);
        if (search.maxTotalSteps >= 0)
            ++result.steps; // a restart costs one step of the budget
    }
    if (best.size() == result.q.size() && best != result.q)
    {
        chain.setValues(best);
        result.q = best;
    }
    return result;
}

} // namespace simox::kinematics
