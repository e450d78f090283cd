#pragma once
// Closed-form IK for chains whose geometry has one (ClosedFormFamily): all solutions of the
// pose equations, shifted by 2 pi into the limits, the one closest to the seed that passes the
// forward-kinematics check wins. Redundant chains (7 joints) sweep one joint as the free
// parameter, starting at the seed's value. One attempt from the seed, no random restarts: it
// meets the bench's rule. Chains of no known family fail with a message saying why.

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/plugins/ik_analytic/closed_form_family.hpp>
#include <simox/plugins/ik_analytic/export.hpp>

#include <memory>
#include <vector>

namespace simox::ik
{

class SIMOX_IK_ANALYTIC_EXPORT AnalyticIkSolver : public IkSolverPlugin
{
  public:
    AnalyticIkSolver();
    ~AnalyticIkSolver() override;
    std::string name() const override { return "analytic"; }

    /// The family whose closed form applies to the problem's chain, or null (then `why` says
    /// what each family found).
    const ClosedFormFamily* familyFor(const ScrewChain& chain, std::string* why = nullptr) const;

  protected:
    IkResult doSolve(const IkProblem& problem) const override;

  private:
    std::vector<std::unique_ptr<ClosedFormFamily>> families_;
};

} // namespace simox::ik
