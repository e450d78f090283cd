#pragma once
// Iterative differential IK over (model, data): Simox's computeSteps (spec 1.4) with a
// backtracking step instead of giving up on the first step that makes the error grow, and the
// search around it (random restarts). The one damped step loop of the library: the facade's
// DifferentialIK and GenericIKSolver and the built-in "jacobian" ik-solver plugin all run it.

#include <simox/kinematics/jacobian.hpp>
#include <simox/kinematics/pseudo_inverse.hpp>

#include <functional>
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
    /// When a step does not decrease the error (mean position error + 100 mm/rad x mean rotation
    /// error), undo it and halve the step; stop when the step shrinks below 1/64 of stepSize.
    bool checkImprovements = true;
    /// Stop after this many steps in a row that did not lower the error by 0.1 % (0: never).
    int stallSteps = 0;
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

/// What the damped loop moves: joint values within limits, and the poses of the goals' TCPs
/// that follow from them. ModelIkChain is the engine's (model, data, group); ik::IkChain's view
/// of an IkProblem given only by its forward kinematics is another.
class SIMOX_CORE_EXPORT DifferentialIkChain
{
  public:
    virtual ~DifferentialIkChain();
    virtual void getValues(Eigen::VectorXd& q) const = 0;
    /// Moves the joints to q (within limits: the loop clamps first) and updates the poses.
    virtual void setValues(const Eigen::VectorXd& q) = 0;
    /// The pose of a goal's TCP at the last setValues.
    virtual const Pose& pose(NodeIndex tcp) const = 0;
    /// The stacked Jacobian of `targets` at the last setValues, rows as computeJacobian's.
    virtual void jacobian(const std::vector<JacobianTarget>& targets, JacobianWorkspace& workspace,
                          Eigen::MatrixXd& out) = 0;
    /// Into the limits (JointGroup::clampToLimits: wrapping joints move by whole turns).
    virtual void clampToLimits(Eigen::VectorXd& q) const = 0;
};

/// The joints of `group` in (model, data): setValues applies data.enforceJointLimits.
class SIMOX_CORE_EXPORT ModelIkChain final : public DifferentialIkChain
{
  public:
    ModelIkChain(const model::RobotModel& model, model::RobotData& data, const JointGroup& group)
        : model_(model), data_(data), group_(group)
    {
    }
    void getValues(Eigen::VectorXd& q) const override { group_.getValues(data_, q); }
    void setValues(const Eigen::VectorXd& q) override { group_.setValues(model_, data_, q); }
    const Pose& pose(NodeIndex tcp) const override { return data_.globalPose(tcp); }
    void jacobian(const std::vector<JacobianTarget>& targets, JacobianWorkspace& workspace,
                  Eigen::MatrixXd& out) override
    {
        computeJacobian(model_, data_, group_, targets, workspace, out);
    }
    void clampToLimits(Eigen::VectorXd& q) const override { group_.clampToLimits(q); }

  private:
    const model::RobotModel& model_;
    model::RobotData& data_;
    const JointGroup& group_;
};

/// Largest position (mm) and orientation (rad) error over the goals, selected axes only.
SIMOX_CORE_EXPORT void goalErrors(const model::RobotData& data, const std::vector<PoseGoal>& goals,
                                  double& positionError, double& orientationError);

/// Stacked selected error rows of all goals (resized when needed).
SIMOX_CORE_EXPORT void stackedError(const model::RobotData& data, const std::vector<PoseGoal>& goals,
                                    Eigen::VectorXd& out);

/// One attempt: damped (pseudo-inverse) steps from the chain's current values towards the
/// goals, each clamped into the limits, backtracking as options.checkImprovements says; stops
/// within the tolerances (success), after options.maxSteps steps, when the step shrinks or the
/// error stalls (options.stallSteps), or when a step is not finite or below options.minChange.
/// With checkImprovements the chain is left at the best configuration of the attempt.
SIMOX_CORE_EXPORT DifferentialIkResult solveDifferentialIk(DifferentialIkChain& chain,
                                                           const std::vector<PoseGoal>& goals,
                                                           const DifferentialIkOptions& options,
                                                           DifferentialIkWorkspace& workspace);

/// The same over (model, data, group): moves the group's joints from their current values.
SIMOX_CORE_EXPORT DifferentialIkResult solveDifferentialIk(const model::RobotModel& model, model::RobotData& data,
                                                           const JointGroup& group,
                                                           const std::vector<PoseGoal>& goals,
                                                           const DifferentialIkOptions& options,
                                                           DifferentialIkWorkspace& workspace);

/// How a search repeats solveDifferentialIk from other starts.
struct DifferentialIkSearch
{
    /// Attempts in all: the first from the chain's current values, then from `restart`'s.
    int maxAttempts = 1;
    /// Steps over all attempts, each restart counting as one (< 0: options.maxSteps per attempt
    /// only).
    int maxTotalSteps = -1;
    /// Writes the start of the next attempt (e.g. a random configuration within the limits).
    std::function<void(Eigen::VectorXd& q)> restart;
    /// Called with the chain at a configuration within the tolerances; false refuses it (not
    /// verified by an independent forward kinematics, in collision ...) and the search goes on.
    std::function<bool(const Eigen::VectorXd& q)> accept;
    /// Asked before each restart; true ends the search (a time budget).
    std::function<bool()> stop;
};

struct DifferentialIkSearchResult
{
    bool success = false;
    int steps = 0; ///< over all attempts, restarts included
    int attempts = 0;
    /// The accepted solution, else the configuration with the lowest error at the end of an
    /// attempt (the chain is left at it).
    Eigen::VectorXd q;
};

/// solveDifferentialIk from the chain's current values, then from restarts, until a solution is
/// accepted or the attempts, the step budget or the time (search.stop) run out.
SIMOX_CORE_EXPORT DifferentialIkSearchResult
searchDifferentialIk(DifferentialIkChain& chain, const std::vector<PoseGoal>& goals,
                     const DifferentialIkOptions& options, const DifferentialIkSearch& search,
                     DifferentialIkWorkspace& workspace);

} // namespace simox::kinematics
