#pragma once
// What IK solvers need from an IkProblem: poses and Jacobians of the controlled frame, through
// the engine's analytic Jacobian when the problem carries a model, else by central differences
// of problem.forwardKinematics. One per solve (it holds a copy of the robot data).

#include <simox/core/export.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/kinematics/jacobian.hpp>

#include <Eigen/Core>

#include <cmath>

namespace simox::ik
{

class SIMOX_CORE_EXPORT IkChain
{
  public:
    /// Throws simox::Exception when the problem is inconsistent (sizes, missing FK).
    explicit IkChain(const IkProblem& problem);

    Eigen::Index dof() const { return static_cast<Eigen::Index>(problem_.dof); }
    const IkProblem& problem() const { return problem_; }

    /// Moves the chain to q (no limits applied) and updates the pose.
    void setQ(const Eigen::VectorXd& q);
    const Pose& pose() const { return pose_; }
    /// 6 x dof Jacobian (rows x y z wx wy wz, mm and rad) at the last setQ.
    void jacobian(Eigen::MatrixXd& out);

    /// model::limitJointValue per joint with the problem's limits: joints that cover a full
    /// turn (model::coversFullTurn) wrap first.
    void clampToLimits(Eigen::VectorXd& q) const;
    /// True when joint i is revolute with a full-turn range (clampToLimits wraps it).
    bool wraps(Eigen::Index i) const { return wraps_[static_cast<std::size_t>(i)]; }
    /// A uniform random configuration within the limits (u in [0,1) per joint); a value without
    /// a finite range (a free joint's translation) keeps its seed value.
    template <class Random> Eigen::VectorXd randomConfiguration(Random& random) const
    {
        Eigen::VectorXd q = seed(); // what an unbounded value keeps
        for (Eigen::Index i = 0; i < dof(); ++i)
        {
            const double span = problem_.upperLimits[i] - problem_.lowerLimits[i];
            const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;
            if (std::isfinite(span))
                q[i] = problem_.lowerLimits[i] + span * u;
        }
        return q;
    }
    /// The seed, or the middle of the limits when the problem has none.
    Eigen::VectorXd seed() const;

  private:
    const IkProblem& problem_;
    kinematics::JointGroup group_;
    model::RobotData data_;
    std::vector<bool> wraps_;
    Eigen::VectorXd q_;
    Pose pose_ = Pose::Identity();
};

/// Fills success, q, positionError and orientationError of `result` from an independent
/// forward kinematics pass (problem.forwardKinematics) and the limits: success means errors
/// within the tolerances, within the limits, and problem.isValid (when set) holds.
SIMOX_CORE_EXPORT void verifySolution(const IkProblem& problem, const Eigen::VectorXd& q, IkResult& result);

} // namespace simox::ik
