#pragma once
// The values of one joint in RobotData::q and what they mean, for every joint type: the rest
// configuration, the motion, normalisation, and the Euclidean chart that Jacobians and IK
// solvers move in. One place, so that FK, Jacobians, readers and writers agree.
//
// Layout (Joint::nq() values; angles in rad, lengths in mm, quaternions w, x, y, z):
//   revolute q | prismatic q | planar x, y, angle | spherical qw qx qy qz | free x y z qw qx qy qz
// Chart (Joint::nv() values, Euclidean, what a Jacobian column is a derivative by):
//   revolute, prismatic, planar: the configuration itself; spherical: the rotation vector
//   (axis * angle) of the quaternion; free: x, y, z, then the rotation vector.

#include <simox/core/export.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/joint.hpp>

#include <Eigen/Core>

namespace simox::model
{

/// The plane of a planar joint: unit e1, e2 with e1 x e2 = axis. e1 is the coordinate axis least
/// aligned with `axis`, made orthogonal to it (x for a z normal, so e1 = x, e2 = y).
SIMOX_CORE_EXPORT void planarBasis(const Eigen::Vector3d& axis, Eigen::Vector3d& e1, Eigen::Vector3d& e2);

/// Writes joint.nq() values: the rest configuration (0 for scalar joints, the identity rotation).
SIMOX_CORE_EXPORT void neutralConfiguration(const Joint& joint, double* q);

/// The motion of a joint at configuration q (joint.nq() values; the offset of scalar joints
/// included): Trans(t) * Rot for every type (planar: Trans(x e1 + y e2) * Rot(axis, angle)).
SIMOX_CORE_EXPORT Pose jointMotion(const Joint& joint, const double* q);

/// Multi-DoF joints: scales the quaternion to unit length in place. Throws simox::Exception
/// ("... is not finite", "... has a zero quaternion") for values that describe no pose.
/// Scalar joints are left alone (their rule is applyJointLimits).
SIMOX_CORE_EXPORT void normalizeConfiguration(const Joint& joint, double* q);

/// joint.nv() chart values of a configuration; the rotation vector has an angle in [0, pi].
SIMOX_CORE_EXPORT void configurationToChart(JointType type, const double* q, double* chart);
/// The configuration (joint.nq() values, unit quaternion) of chart values; any rotation vector.
SIMOX_CORE_EXPORT void chartToConfiguration(JointType type, const double* chart, double* q);

/// The unit quaternion's rotation of a configuration slice (w, x, y, z).
inline Eigen::Quaterniond quaternionOf(const double* wxyz)
{
    return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// Exp(phi) = Exp(J phi d) Exp(phi) to first order: the left Jacobian of SO(3), mapping a change
/// of the rotation vector to the angular velocity it causes (in the frame the rotation acts in).
SIMOX_CORE_EXPORT Eigen::Matrix3d so3LeftJacobian(const Eigen::Vector3d& phi);

} // namespace simox::model
