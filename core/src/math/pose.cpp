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
    const Eigen::Matrix3d r = a.transpose() * b;
    const double c = std::clamp((r.trace() - 1.0) * 0.5, -1.0, 1.0);
    // acos loses precision near 0; use the axis-angle magnitude from the skew part there.
    const Eigen::Vector3d skew(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
    return std::atan2(0.5 * skew.norm(), c);
}

} // namespace simox::math
