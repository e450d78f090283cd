#pragma once
// Rigid transforms as the engine uses them: Eigen::Isometry3d, millimetres and radians.
// The manual's API speaks Eigen::Matrix4f; toMatrix4f/fromMatrix4f convert at the facade.

#include <simox/core/export.hpp>

#include <Eigen/Geometry>

namespace simox
{

using Pose = Eigen::Isometry3d;

namespace math
{

/// R = Rz(yaw) * Ry(pitch) * Rx(roll): fixed axes X, then Y, then Z (Simox and URDF `rpy`).
SIMOX_CORE_EXPORT Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw);
/// The inverse of rpyToRotation; pitch in [-pi/2, pi/2].
SIMOX_CORE_EXPORT Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& rotation);

/// The constant DH link matrix as Simox applies it inside <Transform>: Rz(theta) Tz(d) Tx(a) Rx(alpha).
SIMOX_CORE_EXPORT Pose dhTransform(double theta, double d, double a, double alpha);

/// Pure translation / rotation poses.
SIMOX_CORE_EXPORT Pose translation(const Eigen::Vector3d& t);
SIMOX_CORE_EXPORT Pose rotation(const Eigen::Matrix3d& r);

/// Conversions to and from the manual's float matrices.
SIMOX_CORE_EXPORT Eigen::Matrix4f toMatrix4f(const Pose& pose);
/// Takes rotation and translation of `m`; the bottom row is ignored (it is (0 0 0 1) for poses).
SIMOX_CORE_EXPORT Pose fromMatrix4f(const Eigen::Matrix4f& m);

/// Angle of the rotation R_a^T R_b, in [0, pi], accurate near 0 and near pi. The library's one
/// measure of an orientation error (the IK solvers, kinematics::rotationAngle, the tests).
SIMOX_CORE_EXPORT double rotationAngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

/// The rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix: its logarithm.
SIMOX_CORE_EXPORT Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation);

} // namespace math
} // namespace simox
