#include <simox/plugins/ik_analytic/subproblems.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace simox::ik::subproblems
{
namespace
{
// Below this (squared, mm^2 or unitless) a vector counts as zero: p on the axis, axes parallel.
constexpr double kTinySquared = 1e-20;
}

Eigen::Matrix3d rotationAbout(const Eigen::Vector3d& k, double theta)
{
    return Eigen::AngleAxisd(theta, k).toRotationMatrix();
}

// Rot(k, t) p = k (k.p) + cos(t) p_perp + sin(t) (k x p), with p_perp = p - k (k.p).
Angles rotationOnto(const Eigen::Vector3d& k, const Eigen::Vector3d& p, const Eigen::Vector3d& q)
{
    const Eigen::Vector3d kxp = k.cross(p);
    const Eigen::Vector3d pPerp = p - k * k.dot(p);
    Angles out;
    out.count = 1;
    out.angles[0] = kxp.squaredNorm() < kTinySquared ? 0.0 : std::atan2(kxp.dot(q), pPerp.dot(q));
    const Eigen::Vector3d reached = rotationAbout(k, out.angles[0]) * p;
    out.exact = (reached - q).norm() <= 1e-9 * std::max(1.0, q.norm());
    return out;
}

// h . Rot(k, t) p = (h.k)(k.p) + cos(t) h.p_perp + sin(t) h.(k x p) = d, i.e.
// a sin(t) + b cos(t) = c = r cos(t - phi) with phi = atan2(a, b).
Angles rotationToPlane(const Eigen::Vector3d& h, const Eigen::Vector3d& k, const Eigen::Vector3d& p, double d)
{
    const double a = h.dot(k.cross(p));
    const double b = h.dot(p - k * k.dot(p));
    const double c = d - h.dot(k) * k.dot(p);
    const double r = std::hypot(a, b);
    const double phi = std::atan2(a, b);
    Angles out;
    if (r * r < kTinySquared || std::abs(c) > r)
    {
        // No angle reaches d: the closest is the extreme towards c's sign.
        out.count = 1;
        out.exact = r * r >= kTinySquared ? false : std::abs(c) <= 1e-9 * std::max(1.0, std::abs(d));
        out.angles[0] = c >= 0.0 ? phi : phi + M_PI;
        return out;
    }
    const double spread = std::acos(std::clamp(c / r, -1.0, 1.0));
    out.count = 2;
    out.exact = true;
    out.angles = {phi + spread, phi - spread};
    return out;
}

// |Rot p - q|^2 = |p|^2 + |q|^2 - 2 q . Rot p = d^2: subproblem 4 with h = q / |q|.
Angles rotationToDistance(const Eigen::Vector3d& k, const Eigen::Vector3d& p, const Eigen::Vector3d& q, double d)
{
    const double qNorm = q.norm();
    if (qNorm * qNorm < kTinySquared)
    {
        // Every angle gives |p|: exact only when |p| = d.
        Angles out;
        out.count = 1;
        out.exact = std::abs(p.norm() - d) <= 1e-9 * std::max(1.0, d);
        return out;
    }
    return rotationToPlane(q / qNorm, k, p, (p.squaredNorm() + q.squaredNorm() - d * d) / (2.0 * qNorm));
}

// The common vector v = Rot(k1, t1) p1 = Rot(k2, t2) p2 satisfies k1.v = k1.p1, k2.v = k2.p2 and
// |v| = |p1|: two planes and a sphere. Write v = x k1 + y k2 + z (k1 x k2).
AnglePairs twoRotationsMeet(const Eigen::Vector3d& k1, const Eigen::Vector3d& p1, const Eigen::Vector3d& k2,
                            const Eigen::Vector3d& p2)
{
    AnglePairs out;
    const Eigen::Vector3d n = k1.cross(k2);
    const double nn = n.squaredNorm();
    if (nn < kTinySquared)
        return out; // parallel axes: not this subproblem
    const double c = k1.dot(k2);
    const double e1 = k1.dot(p1), e2 = k2.dot(p2);
    const double x = (e1 - c * e2) / nn;
    const double y = (e2 - c * e1) / nn;
    const Eigen::Vector3d inPlanes = x * k1 + y * k2;
    // Least squares over both spheres when |p1| != |p2|: aim at their mean radius.
    const double radius2 = 0.5 * (p1.squaredNorm() + p2.squaredNorm());
    const double z2 = (radius2 - inPlanes.squaredNorm()) / nn;
    const double sameLength = std::abs(p1.norm() - p2.norm());
    std::array<double, 2> zs{0.0, 0.0};
    if (z2 > 0.0)
    {
        zs = {std::sqrt(z2), -std::sqrt(z2)};
        out.count = 2;
    }
    else
    {
        out.count = 1;
    }
    out.exact = z2 >= -1e-9 * std::max(1.0, radius2) && sameLength <= 1e-9 * std::max(1.0, p1.norm());
    for (int i = 0; i < out.count; ++i)
    {
        const Eigen::Vector3d v = inPlanes + zs[static_cast<std::size_t>(i)] * n;
        out.pairs[static_cast<std::size_t>(i)] = {rotationOnto(k1, p1, v).angles[0], rotationOnto(k2, p2, v).angles[0]};
    }
    return out;
}

} // namespace simox::ik::subproblems
