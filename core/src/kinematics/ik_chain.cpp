#include <simox/ik/ik_chain.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace simox::ik
{

IkChain::IkChain(const IkProblem& problem) : problem_(problem)
{
    const auto n = static_cast<Eigen::Index>(problem.dof);
    SIMOX_THROW_IF(problem.lowerLimits.size() != n || problem.upperLimits.size() != n,
                          "IK problem: expected " + std::to_string(n) + " limits, got " +
                              std::to_string(problem.lowerLimits.size()) + " / " +
                              std::to_string(problem.upperLimits.size()));
    SIMOX_THROW_IF(problem.seed.size() != 0 && problem.seed.size() != n,
                          "IK problem: expected a seed of " + std::to_string(n) + " values, got " +
                              std::to_string(problem.seed.size()));
    if (problem.model)
    {
        SIMOX_THROW_IF(!problem.data || problem.tcp == model::kNoIndex,
                       "IK problem: the engine view needs data and a tcp");
        group_ = kinematics::JointGroup(*problem.model, problem.jointNodes);
        SIMOX_THROW_IF(group_.size() != n, "IK problem: the engine view needs joint nodes with " + std::to_string(n) +
                                               " values (one per revolute or prismatic joint, nv per multi-DoF "
                                               "joint), got " + std::to_string(group_.size()));
        data_ = *problem.data;
        data_.enforceJointLimits = false; // the solvers clamp themselves
        wraps_ = group_.wraps;
    }
    else
    {
        SIMOX_THROW_IF(!problem.forwardKinematics, "IK problem: no forwardKinematics and no model");
        wraps_.assign(problem.dof, false);
    }
}

Eigen::VectorXd IkChain::seed() const
{
    if (problem_.seed.size() == dof())
        return problem_.seed;
    Eigen::VectorXd middle = 0.5 * (problem_.lowerLimits + problem_.upperLimits);
    for (Eigen::Index i = 0; i < middle.size(); ++i)
        if (!std::isfinite(middle[i])) // an unbounded value (a free joint's translation) starts at 0
            middle[i] = 0.0;
    return middle;
}

void IkChain::setQ(const Eigen::VectorXd& q)
{
    q_ = q;
    if (problem_.model)
    {
        group_.setValues(*problem_.model, data_, q);
        pose_ = data_.globalPose(problem_.tcp);
    }
    else
    {
        pose_ = problem_.forwardKinematics(q);
    }
}

void IkChain::jacobian(Eigen::MatrixXd& out)
{
    if (out.rows() != 6 || out.cols() != dof())
        out.resize(6, dof());
    if (problem_.model)
    {
        kinematics::computeJacobian(*problem_.model, data_, group_, problem_.tcp, out);
        return;
    }
    constexpr double h = 1e-6;
    Eigen::VectorXd q = q_;
    for (Eigen::Index i = 0; i < dof(); ++i)
    {
        q[i] = q_[i] + h;
        const Pose plus = problem_.forwardKinematics(q);
        q[i] = q_[i] - h;
        const Pose minus = problem_.forwardKinematics(q);
        q[i] = q_[i];
        out.col(i).head<3>() = (plus.translation() - minus.translation()) / (2.0 * h);
        out.col(i).tail<3>() =
            math::rotationVector(plus.linear() * minus.linear().transpose()) / (2.0 * h);
    }
}

void IkChain::clampToLimits(Eigen::VectorXd& q) const
{
    if (problem_.model)
        group_.wrapRotationVectors(q);
    for (Eigen::Index i = 0; i < dof(); ++i)
        q[i] = model::limitJointValue(q[i], problem_.lowerLimits[i], problem_.upperLimits[i],
                                      wraps_[static_cast<std::size_t>(i)]);
}

void verifySolution(const IkProblem& problem, const Eigen::VectorXd& q, IkResult& result)
{
    result.q = q;
    Pose pose;
    if (problem.forwardKinematics)
    {
        pose = problem.forwardKinematics(q);
    }
    else
    {
        model::RobotData data = *problem.data;
        data.enforceJointLimits = false;
        kinematics::JointGroup(*problem.model, problem.jointNodes).setValues(*problem.model, data, q);
        pose = data.globalPose(problem.tcp);
    }
    result.positionError = (pose.translation() - problem.target.translation()).norm();
    result.orientationError = kinematics::rotationAngle(pose.linear(), problem.target.linear());
    bool inLimits = q.size() == static_cast<Eigen::Index>(problem.dof) && q.allFinite();
    for (Eigen::Index i = 0; inLimits && i < q.size(); ++i)
        inLimits = q[i] >= problem.lowerLimits[i] - 1e-12 && q[i] <= problem.upperLimits[i] + 1e-12;
    result.success = inLimits && result.positionError < problem.positionTolerance &&
                     result.orientationError < problem.orientationTolerance &&
                     (!problem.isValid || problem.isValid(q));
}

} // namespace simox::ik
