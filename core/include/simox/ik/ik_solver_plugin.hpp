#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/plugin/parameters.hpp>
#include <string>
#include <vector>

namespace simox::ik
{

/// An inverse kinematics problem over any kinematic chain, described by functions so solvers
/// need not know the robot model.
struct IkProblem
{
    std::size_t dof = 0;
    Eigen::VectorXd lowerLimits;
    Eigen::VectorXd upperLimits;
    /// The pose (mm) of the controlled frame for joint values q (size dof). Must be thread-safe
    /// if the solver says it runs in parallel.
    std::function<Eigen::Isometry3d(const Eigen::VectorXd& q)> forwardKinematics;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    /// Where to start; empty means the middle of the limits.
    Eigen::VectorXd seed;
    double positionTolerance = 1.0;     // mm
    double orientationTolerance = 0.01; // rad
    int maxIterations = 200;

    /// Optional engine view of the same chain, for solvers with analytic Jacobians
    /// (simox/kinematics): `data` gives the base pose and the joints outside the chain (solvers
    /// work on a copy), `jointNodes` the chain's nodes in q order, `tcp` the controlled frame.
    /// With `model` null, solvers use forwardKinematics only.
    const simox::model::RobotModel* model = nullptr;
    const simox::model::RobotData* data = nullptr;
    std::vector<simox::model::NodeIndex> jointNodes;
    simox::model::NodeIndex tcp = simox::model::kNoIndex;
    /// Random restarts after the attempt from the seed (0: one attempt, the benchmark's rule);
    /// maxIterations counts all attempts together.
    int maxRestarts = 0;
    /// Stop restarting after this many microseconds (<= 0: no time limit). Solvers may count the
    /// calling thread's CPU time (the lm plugin does), so that preemption does not end a solve.
    double timeBudgetUs = 0.0;
    std::uint64_t randomSeed = 0;
    /// Optional check of a candidate (e.g. collision free); a solution must pass it.
    std::function<bool(const Eigen::VectorXd& q)> isValid;
};

struct IkResult
{
    bool success = false;
    Eigen::VectorXd q;
    double positionError = 0.0;    // mm
    double orientationError = 0.0; // rad
    int iterations = 0;
    int attempts = 0;
    /// Why the solver stopped, for humans.
    std::string message;
};

/// Limits a config may impose on every problem a solver gets, over the problem's own values
/// (declared by solvers that iterate with declareProblemParams). 0 keeps the problem's value.
struct IkProblemOverrides
{
    /// Replaces IkProblem::maxIterations when > 0.
    int maxIterations = 0;
    /// Replace IkProblem::positionTolerance (mm) / orientationTolerance (rad) when > 0.
    double positionTolerance = 0.0;
    double orientationTolerance = 0.0;

    bool any() const
    {
        return maxIterations > 0 || positionTolerance > 0.0 || orientationTolerance > 0.0;
    }
};

/// Plugin kind "ik-solver": solves an IkProblem. Solving is const: one solver may serve many
/// threads; set parameters (plugin::Parameterized) before sharing it.
class IkSolverPlugin : public plugin::Parameterized<IkSolverPlugin>
{
  public:
    static constexpr const char* kPluginKind = "ik-solver";

    IkSolverPlugin() = default;
    virtual ~IkSolverPlugin() = default;

    virtual std::string name() const = 0;

    IkResult solve(const IkProblem& problem) const
    {
        if (!overrides_.any())
            return plugin::guardedCall(kPluginKind, name(), [&] { return doSolve(problem); });
        IkProblem limited = problem;
        if (overrides_.maxIterations > 0)
            limited.maxIterations = overrides_.maxIterations;
        if (overrides_.positionTolerance > 0.0)
            limited.positionTolerance = overrides_.positionTolerance;
        if (overrides_.orientationTolerance > 0.0)
            limited.orientationTolerance = overrides_.orientationTolerance;
        return plugin::guardedCall(kPluginKind, name(), [&] { return doSolve(limited); });
    }

    const IkProblemOverrides& problemOverrides() const { return overrides_; }

  protected:
    virtual IkResult doSolve(const IkProblem& problem) const = 0;

    /// Declares max_iterations, position_tolerance and orientation_tolerance, which replace the
    /// problem's values when set (> 0); for solvers that iterate towards a tolerance.
    void declareProblemParams()
    {
        declareParam("max_iterations",
                     "iteration budget of every solve over all attempts (0: the problem's)",
                     overrides_.maxIterations, {0.0, 1e9});
        declareParam("position_tolerance",
                     "position error (mm) that counts as reached (0: the problem's)",
                     overrides_.positionTolerance, {0.0, 1e9});
        declareParam("orientation_tolerance",
                     "orientation error (rad) that counts as reached (0: the problem's)",
                     overrides_.orientationTolerance, {0.0, 3.2});
    }

  private:
    IkProblemOverrides overrides_;
};

} // namespace simox::ik
