#pragma once
// The Paden-Kahan subproblems: the closed-form pieces that analytic IK of revolute chains is
// built from. Vectors are relative to a point on the rotation axis; axes are unit vectors.
// Every function returns the exact solutions when there are some, else the one angle that comes
// closest (least squares), flagged as not exact, so that callers near a workspace boundary can
// still try it (the solver verifies every candidate by forward kinematics).

#include <simox/plugins/ik_analytic/export.hpp>

#include <Eigen/Core>

#include <array>

namespace simox::ik::subproblems
{

/// Up to two angles. `count` is 1 or 2; `exact` is false when no angle solves the equation and
/// angles[0] is the least-squares one.
struct Angles
{
    std::array<double, 2> angles{0.0, 0.0};
    int count = 0;
    bool exact = false;
};

/// Up to two angle pairs, as Angles.
struct AnglePairs
{
    std::array<std::array<double, 2>, 2> pairs{};
    int count = 0;
    bool exact = false;
};

/// Rot(k, theta) = cos(theta) I + sin(theta) [k]x + (1 - cos(theta)) k k^T (right-handed).
SIMOX_IK_ANALYTIC_EXPORT Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& k, double theta);

/// Subproblem 1: theta with Rot(k, theta) p = q. Exact when p and q have the same component
/// along k and the same distance from the axis; otherwise the angle that minimises the error.
/// When p lies on the axis every angle solves it and 0 is returned (exact if q = p).
SIMOX_IK_ANALYTIC_EXPORT Angles rotationOnto(const Eigen::Vector3d& k, const Eigen::Vector3d& p,
                                             const Eigen::Vector3d& q);

/// Subproblem 4: theta with h . Rot(k, theta) p = d (h a unit vector).
SIMOX_IK_ANALYTIC_EXPORT Angles rotationToPlane(const Eigen::Vector3d& h, const Eigen::Vector3d& k,
                                                const Eigen::Vector3d& p, double d);

/// Subproblem 3: theta with |Rot(k, theta) p - q| = d (d >= 0).
SIMOX_IK_ANALYTIC_EXPORT Angles rotationToDistance(const Eigen::Vector3d& k, const Eigen::Vector3d& p,
                                                   const Eigen::Vector3d& q, double d);

/// Subproblem 2: (theta1, theta2) with Rot(k1, theta1) p1 = Rot(k2, theta2) p2, for
/// non-parallel axes k1, k2. Exact solutions need |p1| = |p2|.
SIMOX_IK_ANALYTIC_EXPORT AnglePairs twoRotationsMeet(const Eigen::Vector3d& k1, const Eigen::Vector3d& p1,
                                                     const Eigen::Vector3d& k2, const Eigen::Vector3d& p2);

} // namespace simox::ik::subproblems
