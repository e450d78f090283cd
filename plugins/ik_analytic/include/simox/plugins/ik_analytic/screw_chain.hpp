#pragma once
// A revolute chain in product-of-exponentials form: each joint's axis and a point on it in the
// world frame with every chain joint at zero, and the controlled frame's pose there. Closed-form
// IK reads the chain's geometry from this, whatever frames the robot file used (DH or not).
//
//   T(q) = Rot(axis_1, point_1, q_1) ... Rot(axis_n, point_n, q_n) * home

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/math/pose.hpp>
#include <simox/plugins/ik_analytic/export.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace simox::ik
{

struct SIMOX_IK_ANALYTIC_EXPORT ScrewChain
{
    std::vector<Eigen::Vector3d> axes;   ///< unit, world frame, chain at q = 0
    std::vector<Eigen::Vector3d> points; ///< a point on each axis (the joint's origin), world frame
    Pose home = Pose::Identity();        ///< the controlled frame at q = 0, world frame
    Eigen::VectorXd lowerLimits, upperLimits;

    Eigen::Index dof() const { return static_cast<Eigen::Index>(axes.size()); }

    /// The controlled frame for joint values q (product of exponentials).
    Pose forward(const Eigen::VectorXd& q) const;

    /// Shifts each angle of q by a multiple of 2 pi (the same joint position) into the limits,
    /// choosing among several fits the one closest to `near`, and reports whether all of q then
    /// lies within the limits. A value outside by at most `tolerance` rad is clamped.
    bool fitIntoLimits(Eigen::VectorXd& q, const Eigen::VectorXd& near, double tolerance = 1e-9) const;
};

/// The chain of an IkProblem that carries an engine view (model, data, jointNodes, tcp); joints
/// outside the chain keep their values in problem.data. Throws simox::Exception when the
/// problem has no model, or a chain joint is not revolute or propagates its value.
SIMOX_IK_ANALYTIC_EXPORT ScrewChain extractScrewChain(const IkProblem& problem);

} // namespace simox::ik
