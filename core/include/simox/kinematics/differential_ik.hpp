#pragma once
// Iterative differential IK over (model, data): Simox's computeSteps (spec 1.4) with a
// backtracking step instead of giving up on the first step that makes the error grow.

#include <simox/kinematics/jacobian.hpp>
#include <simox/kinematics/pseudo_inverse.hpp>

#include <vector>

namespace simox::kinematics
{

/// A goal pose for one TCP; only the selected rows count.
struct PoseGoal
{
    NodeIndex tcp = model::kNoIndex;
    Pose goal = Pose::Identity();
    unsigned selection = All;
};

struct DifferentialIkOptions
{
    InverseMethod method = InverseMethod::SVDDamped;
    double inverseParameter = 0.0; ///< <= 0: the method's default
    double stepSize = 0.3;
    int maxSteps = 50;
    double minChange = 0.0; ///< stop when |dq| falls below this
    double positionTolerance = 1.0;     ///< mm, per TCP
    double orientationTolerance = 0.02; ///< rad, per TCP
    /// When a step increases the error (mean position error + 100 mm/rad x mean rotation error),
    /// undo it and halve the step; stop when the step shrinks below 1/64 of stepSize.
    bool checkImprovements = true;
};

struct DifferentialIkResult
{
    bool success = false;
    int steps = 0;
    double positionError = 0.0;    ///< largest over the TCPs, mm
    double orientationError = 0.0; ///< largest over the TCPs, rad
};

/// Buffers of one solve, kept by the caller for repeated solves.
struct DifferentialIkWorkspace
{
    JacobianWorkspace jacobian;
    PseudoInverse inverse;
    Eigen::MatrixXd J, Jinv;
    Eigen::VectorXd error, dq, q, candidate;
    std::vector<JacobianTarget> targets;
};

/// Largest position (mm) and orientation (rad) error over the goals, selected axes only.
SIMOX_CORE_EXPORT void goalErrors(const model::RobotData& data, const std::vector<PoseGoal>& goals,
                                  double& positionError, double& orientationError);

/// Stacked selected error rows of all goals (resized when needed).
SIMOX_CORE_EXPORT void stackedError(const model::RobotData& data, const std::vector<PoseGoal>& goals,
                                    Eigen::VectorXd& out);

/// Moves the group's joints from their current values towards the goals. On failure the data
/// holds the best configuration seen.
SIMOX_CORE_EXPORT DifferentialIkResult solveDifferentialIk(const model::RobotModel& model, model::RobotData& data,
                                                           const JointGroup& group,
                                                           const std::vector<PoseGoal>& goals,
                                                           const DifferentialIkOptions& options,
                                                           DifferentialIkWorkspace& workspace);

} // namespace simox::kinematics
