#pragma once
// A family of kinematic chains with a closed-form inverse (e.g. the UR arms, the Franka Panda),
// recognised from the chain's geometry, not its name.

#include <simox/math/pose.hpp>
#include <simox/plugins/ik_analytic/export.hpp>
#include <simox/plugins/ik_analytic/screw_chain.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace simox::ik
{

struct ClosedFormRequest
{
    Pose target = Pose::Identity(); ///< world frame, like the chain
    Eigen::VectorXd seed;           ///< picks the free parameter of redundant chains, and the branch
    int maxIterations = 500;        ///< redundant chains: most values of the free parameter to try
};

struct ClosedFormCandidates
{
    /// Solutions of the chain's equations (each verified by the caller); angles are not yet
    /// shifted into the limits, except where the family says so.
    std::vector<Eigen::VectorXd> solutions;
    int iterations = 0; ///< free-parameter values tried (1 for non-redundant chains)
};

class SIMOX_IK_ANALYTIC_EXPORT ClosedFormFamily
{
  public:
    virtual ~ClosedFormFamily() = default;
    /// Short name, e.g. "ur-type".
    virtual std::string name() const = 0;
    /// The geometry the closed form needs, for humans.
    virtual std::string description() const = 0;
    /// Empty when the chain has that geometry (within `tolerance` mm / rad), else the first
    /// condition that fails, e.g. "axes 2 and 3 are not parallel (angle 0.3 rad)".
    virtual std::string mismatch(const ScrewChain& chain, double tolerance = 1e-6) const = 0;
    /// Appends the candidate solutions for the request. Only called when mismatch() is empty.
    /// Const and free of shared state: one family serves many threads.
    virtual void solve(const ScrewChain& chain, const ClosedFormRequest& request, ClosedFormCandidates& out) const = 0;
};

/// The families the analytic solver tries, in order.
SIMOX_IK_ANALYTIC_EXPORT std::vector<std::unique_ptr<ClosedFormFamily>> makeClosedFormFamilies();

} // namespace simox::ik
