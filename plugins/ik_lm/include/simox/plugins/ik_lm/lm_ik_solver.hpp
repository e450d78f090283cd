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
