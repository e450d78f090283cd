#pragma once
// Closed-form IK of Panda-type arms: 7 revolute joints, the first three meeting in one point (a
// spherical shoulder S), the 5th and 6th meeting in one point (the wrist point W), the 4th (the
// elbow) changing the distance |W - S|. The 7th joint is the free parameter: for each of its
// values the first six joints have up to 8 solutions. The Franka Panda and arms like it
// (elbow offset, wrist offset) have this geometry; it is recognised from the ScrewChain only.

#include <simox/plugins/ik_analytic/closed_form_family.hpp>
#include <simox/plugins/ik_analytic/export.hpp>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace simox::ik
{

class SIMOX_IK_ANALYTIC_EXPORT PandaTypeFamily : public ClosedFormFamily
{
  public:
    std::string name() const override { return "panda-type"; }
    std::string description() const override;
    std::string mismatch(const ScrewChain& chain, double tolerance = 1e-6) const override;
    /// Sweeps q7 outwards from the seed's value (coarse steps first, then finer ones in the gaps)
    /// until one solution fits the limits; returns the solutions of that q7, or of the q7 that
    /// came closest to the limits when none fits within request.maxIterations values.
    void solve(const ScrewChain& chain, const ClosedFormRequest& request,
               ClosedFormCandidates& out) const override;

    /// Every exact solution (up to 8) of the first six joints for a fixed q7, appended to `out`
    /// as full 7-joint configurations (angles in [-pi, pi], not shifted into the limits). `seed`
    /// picks the split of degenerate cases (e.g. joints 1 and 3 aligned). Only for chains
    /// without a mismatch().
    void solveAtQ7(const ScrewChain& chain, const Pose& target, double q7,
                   const Eigen::VectorXd& seed, std::vector<Eigen::VectorXd>& out) const;
};

} // namespace simox::ik
