#pragma once
// Levenberg-Marquardt IK: damped Gauss-Newton steps on the weighted 6D pose error with an
// adaptive damping, steps projected onto the joint limits, and (when the problem allows it)
// random restarts when an attempt stalls, until the iteration or time budget runs out.

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/plugins/ik_lm/export.hpp>

namespace simox::ik
{

class SIMOX_IK_LM_EXPORT LmIkSolver : public IkSolverPlugin
{
  public:
    std::string name() const override { return "lm"; }

    /// Millimetres that count like one radian of orientation error (the tolerance ratio of the
    /// benchmark: 0.1 mm vs 1e-3 rad).
    double radianWeight = 100.0;
    double initialDamping = 1e-3;
    /// An attempt counts as stalled when the cost has not fallen by 1 % in this many iterations.
    int stallIterations = 12;

  protected:
    IkResult doSolve(const IkProblem& problem) const override;
};

} // namespace simox::ik
