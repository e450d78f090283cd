#include <simox/model/joint_configuration.hpp>

#include <simox/core/exception.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <string>

namespace simox::model
{
namespace
{

// The rotation vector of a unit quaternion, angle in [0, pi] (q and -q give the same vector).
Eigen::Vector3d rotationVector(Eigen::Quaterniond q)
{
    if (q.w() < 0.0)
        q.coeffs() = -q.coeffs();
    const double s = q.vec().norm();
    if (s < 1e-12) // small angles: 2 asin(s) / s -> 2
        return 2.0 * q.vec();
    const double angle = 2.0 * std::atan2(s, q.w());
    return q.vec() * (angle / s);
}

Eigen::Quaterniond quaternionOfRotationVector(const Eigen::Vector3d& phi)
{
    const double angle = phi.norm();
    if (angle < 1e-12)
        return Eigen::Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}

void writeVector(const Eigen::Vector3d& v, double* out)
{
    out[0] = v.x(), out[1] = v.y(), out[2] = v.z();
}

void writeQuaternion(const Eigen::Quaterniond& r, double* wxyz)
{
    wxyz[0] = r.w(), wxyz[1] = r.x(), wxyz[2] = r.y(), wxyz[3] = r.z();
}

void normalizeQuaternion(const Joint& joint, double* wxyz)
{
    const std::string what = std::string("the quaternion of ") + toString(joint.type) + " joint" +
                             (joint.name.empty() ? std::string() : " '" + joint.name + "'");
    double norm2 = 0.0;
    for (int i = 0; i < 4; ++i)
    {
        SIMOX_THROW_IF(!std::isfinite(wxyz[i]), what + " is not finite");
        norm2 += wxyz[i] * wxyz[i];
    }
    SIMOX_THROW_IF(norm2 < 1e-24, what + " is zero (expected a unit quaternion w x y z)");
    const double inv = 1.0 / std::sqrt(norm2);
    for (int i = 0; i < 4; ++i)
        wxyz[i] *= inv;
}

} // namespace

void planarBasis(const Eigen::Vector3d& axis, Eigen::Vector3d& e1, Eigen::Vector3d& e2)
{
    const Eigen::Vector3d a = axis.normalized();
    Eigen::Index least = 0;
    a.cwiseAbs().minCoeff(&least);
    const Eigen::Vector3d u = Eigen::Vector3d::Unit(least);
    e1 = (u - u.dot(a) * a).normalized();
    e2 = a.cross(e1);
}

void neutralConfiguration(const Joint& joint, double* q)
{
    switch (joint.type)
    {
    case JointType::Fixed:
        return;
    case JointType::Revolute:
    case JointType::Prismatic:
        q[0] = 0.0;
        return;
    case JointType::Planar:
        q[0] = q[1] = q[2] = 0.0;
        return;
    case JointType::Spherical:
        q[0] = 1.0, q[1] = q[2] = q[3] = 0.0;
        return;
    case JointType::Free:
        q[0] = q[1] = q[2] = 0.0;
        q[3] = 1.0, q[4] = q[5] = q[6] = 0.0;
        return;
    }
}

Pose jointMotion(const Joint& joint, const double* q)
{
    Pose m = Pose::Identity();
    switch (joint.type)
    {
    case JointType::Fixed:
        break;
    case JointType::Revolute:
        m.linear() = Eigen::AngleAxisd(q[0] + joint.offset, joint.axis).toRotationMatrix();
        break;
    case JointType::Prismatic:
        m.translation() = joint.axis * (q[0] + joint.offset);
        break;
    case JointType::Planar:
    {
        Eigen::Vector3d e1, e2;
        planarBasis(joint.axis, e1, e2);
        m.translation() = q[0] * e1 + q[1] * e2;
        m.linear() = Eigen::AngleAxisd(q[2], joint.axis.normalized()).toRotationMatrix();
        break;
    }
    case JointType::Spherical:
        m.linear() = quaternionOf(q).normalized().toRotationMatrix();
        break;
    case JointType::Free:
        m.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
        m.linear() = quaternionOf(q + 3).normalized().toRotationMatrix();
        break;
    }
    return m;
}

void normalizeConfiguration(const Joint& joint, double* q)
{
    if (joint.type == JointType::Spherical)
        normalizeQuaternion(joint, q);
    else if (joint.type == JointType::Free)
    {
        for (int i = 0; i < 3; ++i)
            SIMOX_THROW_IF(!std::isfinite(q[i]), std::string("the translation of free joint") +
                                                     (joint.name.empty() ? "" : " '" + joint.name + "'") +
                                                     " is not finite");
        normalizeQuaternion(joint, q + 3);
    }
    else if (joint.type == JointType::Planar)
        for (int i = 0; i < 3; ++i)
            SIMOX_THROW_IF(!std::isfinite(q[i]), std::string("a value of planar joint") +
                                                     (joint.name.empty() ? "" : " '" + joint.name + "'") +
                                                     " is not finite");
}

void configurationToChart(JointType type, const double* q, double* chart)
{
    switch (type)
    {
    case JointType::Fixed:
        return;
    case JointType::Revolute:
    case JointType::Prismatic:
        chart[0] = q[0];
        return;
    case JointType::Planar:
        chart[0] = q[0], chart[1] = q[1], chart[2] = q[2];
        return;
    case JointType::Spherical:
        writeVector(rotationVector(quaternionOf(q).normalized()), chart);
        return;
    case JointType::Free:
        chart[0] = q[0], chart[1] = q[1], chart[2] = q[2];
        writeVector(rotationVector(quaternionOf(q + 3).normalized()), chart + 3);
        return;
    }
}

void chartToConfiguration(JointType type, const double* chart, double* q)
{
    switch (type)
    {
    case JointType::Fixed:
        return;
    case JointType::Revolute:
    case JointType::Prismatic:
        q[0] = chart[0];
        return;
    case JointType::Planar:
        q[0] = chart[0], q[1] = chart[1], q[2] = chart[2];
        return;
    case JointType::Spherical:
        writeQuaternion(quaternionOfRotationVector(Eigen::Map<const Eigen::Vector3d>(chart)), q);
        return;
    case JointType::Free:
        q[0] = chart[0], q[1] = chart[1], q[2] = chart[2];
        writeQuaternion(quaternionOfRotationVector(Eigen::Map<const Eigen::Vector3d>(chart + 3)), q + 3);
        return;
    }
}

Eigen::Matrix3d so3LeftJacobian(const Eigen::Vector3d& phi)
{
    Eigen::Matrix3d hat;
    hat << 0.0, -phi.z(), phi.y(), phi.z(), 0.0, -phi.x(), -phi.y(), phi.x(), 0.0;
    const double angle = phi.norm();
    double a, b; // J = I + a hat + b hat^2
    if (angle < 1e-5)
        a = 0.5 - angle * angle / 24.0, b = 1.0 / 6.0 - angle * angle / 120.0;
    else
    {
        const double a2 = angle * angle;
        a = (1.0 - std::cos(angle)) / a2;
        b = (angle - std::sin(angle)) / (a2 * angle);
    }
    return Eigen::Matrix3d::Identity() + a * hat + b * hat * hat;
}

} // namespace simox::model
