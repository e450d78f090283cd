#include <simox/math/pose.hpp>

#include <algorithm>
#include <cmath>

namespace simox::math
{

Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw)
{
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& r)
{
    // R = Rz(y) Ry(p) Rx(r): r(2,0) = -sin(p).
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    double roll, yaw;
    if (std::abs(std::cos(pitch)) > 1e-9)
    {
        roll = std::atan2(r(2, 1), r(2, 2));
        yaw = std::atan2(r(1, 0), r(0, 0));
    }
    else
    {
        // Gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all into roll.
        yaw = 0.0;
        roll = std::atan2(-r(1, 2), r(1, 1));
    }
    return {roll, pitch, yaw};
}

Pose dhTransform(double theta, double d, double a, double alpha)
{
    Pose p = Pose::Identity();
    p.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
    p.translate(Eigen::Vector3d(0.0, 0.0, d));
    p.translate(Eigen::Vector3d(a, 0.0, 0.0));
    p.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
    return p;
}

Pose translation(const Eigen::Vector3d& t)
{
    Pose p = Pose::Identity();
    p.translation() = t;
    return p;
}

Pose rotation(const Eigen::Matrix3d& r)
{
    Pose p = Pose::Identity();
    p.linear() = r;
    return p;
}

Eigen::Matrix4f toMatrix4f(const Pose& pose) { return pose.matrix().cast<float>(); }

Pose fromMatrix4f(const Eigen::Matrix4f& m)
{
    Pose p = Pose::Identity();
    p.linear() = m.block<3, 3>(0, 0).cast<double>();
    p.translation() = m.block<3, 1>(0, 3).cast<double>();
    return p;
}

double rotationAngleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
    // atan2 of |sin| and cos (half angles, from the quaternion) is accurate at both ends, unlike
    // acos of the trace.
    const Eigen::Quaterniond q(Eigen::Matrix3d(a.transpose() * b));
    return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& rotation)
{
    const Eigen::AngleAxisd aa(rotation);
    return aa.axis() * aa.angle();
}

} // namespace simox::math
