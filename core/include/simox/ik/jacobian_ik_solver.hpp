#pragma once
// The built-in "jacobian" IK solver: GenericIKSolver's damped pseudo-inverse gradient descent
// (spec/simox-algorithms.md 1.4-1.5) on an IkProblem.

#include <simox/core/export.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/kinematics/pseudo_inverse.hpp>

namespace simox::ik
{

class SIMOX_CORE_EXPORT JacobianIkSolver : public IkSolverPlugin
{
  public:
    /// Parameters ([ik-solver.jacobian]): step_size, stall_steps, and max_iterations,
    /// position_tolerance, orientation_tolerance over the problem's (declareProblemParams).
    JacobianIkSolver()
    {
        declareParam("step_size", "largest fraction of the pose error corrected per step", stepSize,
                     {1e-6, 1.0});
        declareParam("stall_steps", "steps without progress before an attempt restarts", stallSteps,
                     {1.0, 1e9});
        declareProblemParams();
    }

    std::string name() const override { return "jacobian"; }

    kinematics::InverseMethod method = kinematics::InverseMethod::SVDDamped;
    double stepSize = 0.3;
    /// Steps without progress before an attempt counts as stuck (and restarts, if allowed).
    int stallSteps = 50;

  protected:
    IkResult doSolve(const IkProblem& problem) const override;
};

} // namespace simox::ik
