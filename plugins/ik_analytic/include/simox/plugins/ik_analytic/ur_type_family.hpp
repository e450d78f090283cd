#pragma once
// The UR-type closed form: 6 revolute joints, axes 2, 3 and 4 parallel (the planar arm), axes 5
// and 6 intersecting (the wrist point), axis 1 not parallel to axis 2 and axis 5 not parallel to
// axis 4. The UR3/5/10 and their e-series have it. Up to 8 solutions: shoulder (q1), wrist (q5)
// and elbow (q3) each take one of two values.

#include <simox/plugins/ik_analytic/closed_form_family.hpp>
#include <simox/plugins/ik_analytic/export.hpp>

namespace simox::ik
{

class SIMOX_IK_ANALYTIC_EXPORT UrTypeFamily : public ClosedFormFamily
{
  public:
    std::string name() const override { return "ur-type"; }
    std::string description() const override;
    std::string mismatch(const ScrewChain& chain, double tolerance = 1e-6) const override;
    /// Where a joint is free it takes the seed's value and the others follow: q1 when the wrist
    /// point lies on axis 1, q2 when p4 lies on axis 2. At a wrist singularity (axis 6 along
    /// axes 2-4) axes 2, 3, 4, 6 form a planar arm with one free joint: q6 is the seed's when the
    /// arm then reaches, else the two values that put the arm mid-way in its reach.
    void solve(const ScrewChain& chain, const ClosedFormRequest& request,
               ClosedFormCandidates& out) const override;
};

} // namespace simox::ik
