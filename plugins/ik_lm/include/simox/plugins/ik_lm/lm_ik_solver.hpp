#pragma once
// Levenberg-Marquardt IK: damped Gauss-Newton steps on the weighted 6D pose error, Nielsen's
// damping schedule driven by the gain ratio, a bounded step (joints at a limit that the step
// would push further out are frozen and the system is solved again without them), and, when the
// problem allows it, deterministic random restarts as soon as an attempt stagnates.

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/plugins/ik_lm/export.hpp>

namespace simox::ik
{

class SIMOX_IK_LM_EXPORT LmIkSolver : public IkSolverPlugin
{
  public:
    /// Parameters ([ik-solver.lm]): radian_weight, initial_damping, stall_iterations,
    /// stall_factor, and max_iterations, position_tolerance, orientation_tolerance over the
    /// problem's (declareProblemParams).
    LmIkSolver()
    {
        declareParam("radian_weight", "millimetres that weigh like one radian of orientation error",
                     radianWeight, {1e-9, 1e9});
        declareParam("initial_damping",
                     "initial damping relative to the largest diagonal entry of J^T J",
                     initialDamping, {1e-12, 1e6});
        declareParam("stall_iterations",
                     "iterations without a cost decrease by stall_factor before a restart",
                     stallIterations, {1.0, 1e9});
        declareParam("stall_factor", "cost ratio that counts as progress", stallFactor,
                     {1e-6, 1.0});
        declareProblemParams();
    }

    std::string name() const override { return "lm"; }

    /// Millimetres that count like one radian of orientation error. 100 is the tolerance ratio
    /// of the benchmark (0.1 mm vs 1e-3 rad), so both tolerances weigh the same.
    double radianWeight = 100.0;
    /// Initial damping relative to the largest diagonal entry of J^T J (Nielsen's tau).
    double initialDamping = 1e-2;
    /// An attempt stagnates when the cost has not fallen by `stallFactor` in this many iterations.
    int stallIterations = 10;
    double stallFactor = 0.9;

  protected:
    IkResult doSolve(const IkProblem& problem) const override;
};

} // namespace simox::ik
