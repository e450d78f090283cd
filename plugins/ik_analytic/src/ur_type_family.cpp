// UR-type closed form in product-of-exponentials terms. With G = target * home^-1 = E1 ... E6
// (Ei the rotation by qi about axis i), w the wrist point (on axes 5 and 6, so E5 E6 w = w) and
// h the common direction of axes 2-4 (rotations about h keep h and every point's h component):
//   q1:  h . E1^-1 (G w) = h . w                          (subproblem 4, two solutions)
//   q5:  h . R1^T R06 h6 = h . Rot(h5, q5) h6             (subproblem 4, two solutions)
//   q6:  Rot(h6, -q6) Rot(h5, q5)^T h = (R1^T R06)^T h    (subproblem 1)
//   q2 + q3 + q4 from R234 = R1^T R06 R6^T R5^T           (subproblem 1 about h)
//   q3, q2: the planar arm E2 E3 p4 = E1^-1 G (E5 E6)^-1 p4 (subproblems 3 then 1)
#include <simox/plugins/ik_analytic/ur_type_family.hpp>

#include <simox/plugins/ik_analytic/subproblems.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>

namespace simox::ik
{
namespace
{
namespace sp = simox::ik::subproblems;

// A joint whose lever (mm, or unitless for directions) is below this is free: every value
// solves its equation and the seed's value is taken.
constexpr double kFreeLever = 1e-9;
// A subproblem with no exact solution (a target at a workspace boundary, where rounding pushes
// a double root just out of reach) still gives its closest angle when it misses by less than
// this (mm, or unitless for directions); farther misses are not solutions at all.
constexpr double kNearlyExact = 1e-6;
// Axis 6 counts as along h (wrist singularity) when the sine of their angle is below this: q5
// comes from an acos at a double root there, accurate to about 1e-8 only, which would leave q6
// to rounding noise.
constexpr double kWristSingular = 1e-6;

std::string formatNumber(double value)
{
    char text[32];
    std::snprintf(text, sizeof(text), "%.3g", value);
    return text;
}

/// Angle between two axes as lines (0 for parallel and anti-parallel directions).
double lineAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

/// Distance of point `p` from the line through `point` along unit `axis`.
double distanceFromLine(const Eigen::Vector3d& p, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& axis)
{
    const Eigen::Vector3d v = p - point;
    return (v - axis * axis.dot(v)).norm();
}

/// The component of v perpendicular to unit h.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& h)
{
    return v - h * h.dot(v);
}

double wrapAngle(double angle)
{
    return std::remainder(angle, 2.0 * M_PI);
}

/// What the closed form needs from a matching chain.
struct UrGeometry
{
    Eigen::Vector3d h; ///< direction of axis 2; axes 3 and 4 are sign3 h and sign4 h
    double sign3 = 1.0, sign4 = 1.0;
    Eigen::Vector3d wrist; ///< the point shared by axes 5 and 6 (at q = 0)
};

UrGeometry geometryOf(const ScrewChain& chain)
{
    UrGeometry g;
    g.h = chain.axes[1];
    g.sign3 = chain.axes[2].dot(g.h) >= 0.0 ? 1.0 : -1.0;
    g.sign4 = chain.axes[3].dot(g.h) >= 0.0 ? 1.0 : -1.0;
    // Closest points of axes 5 and 6 (they meet within the tolerance): their midpoint.
    const Eigen::Vector3d &h5 = chain.axes[4], &h6 = chain.axes[5];
    const Eigen::Vector3d offset = chain.points[4] - chain.points[5];
    const double cosine = h5.dot(h6), along5 = h5.dot(offset), along6 = h6.dot(offset);
    const double denominator = 1.0 - cosine * cosine;
    const double s = (cosine * along6 - along5) / denominator;
    const double t = (along6 - cosine * along5) / denominator;
    g.wrist = 0.5 * ((chain.points[4] + s * h5) + (chain.points[5] + t * h6));
    return g;
}

double seedValue(const ClosedFormRequest& request, Eigen::Index joint)
{
    return request.seed.size() == 6 ? request.seed[joint] : 0.0;
}
} // namespace

std::string UrTypeFamily::description() const
{
    return "6 revolute joints; axes 2, 3, 4 parallel and distinct; axes 5 and 6 intersect; axis 1 "
           "and axis 5 not parallel to axis 2";
}

std::string UrTypeFamily::mismatch(const ScrewChain& chain, double tolerance) const
{
    if (chain.dof() != 6)
        return "expected 6 revolute joints, got " + std::to_string(chain.dof());
    const auto& a = chain.axes;
    const auto& p = chain.points;
    for (std::size_t i : {1u, 2u})
    {
        const double angle = lineAngle(a[i], a[i + 1]);
        const std::string pair = "axes " + std::to_string(i + 1) + " and " + std::to_string(i + 2);
        if (angle > tolerance)
            return pair + " are not parallel (" + formatNumber(angle) + " rad)";
        if (distanceFromLine(p[i + 1], p[i], a[i]) <= tolerance)
            return pair + " coincide (the planar arm needs distinct parallel axes)";
    }
    if (lineAngle(a[0], a[1]) <= tolerance)
        return "axis 1 is parallel to axes 2-4";
    if (lineAngle(a[4], a[3]) <= tolerance)
        return "axis 5 is parallel to axes 2-4";
    const Eigen::Vector3d normal = a[4].cross(a[5]);
    if (std::asin(std::min(1.0, normal.norm())) <= tolerance)
        return "axes 5 and 6 are parallel (they must intersect in one point)";
    const double distance = std::abs((p[5] - p[4]).dot(normal)) / normal.norm();
    if (distance > tolerance)
        return "axes 5 and 6 do not intersect (distance " + formatNumber(distance) + " mm)";
    return {};
}

void UrTypeFamily::solve(const ScrewChain& chain, const ClosedFormRequest& request,
                         ClosedFormCandidates& out) const
{
    out.iterations = 1;
    const UrGeometry g = geometryOf(chain);
    const Eigen::Vector3d& h = g.h;
    const Eigen::Vector3d &h1 = chain.axes[0], &h5 = chain.axes[4], &h6 = chain.axes[5];
    const Eigen::Vector3d &p1 = chain.points[0], &p2 = chain.points[1], &p3 = chain.points[2],
                          &p4 = chain.points[3];

    const Pose motion = request.target * chain.home.inverse(); // G = E1 ... E6
    const Eigen::Matrix3d& r06 = motion.linear();
    const Eigen::Vector3d wristTarget = motion * g.wrist;

    // q1: E1^-1 moves the target wrist point back into the plane h . x = h . w.
    const Eigen::Vector3d wristFromAxis1 = wristTarget - p1;
    const double height = h.dot(g.wrist - p1);
    sp::Angles q1s;
    if (perpendicular(wristFromAxis1, h1).norm() < kFreeLever)
    {
        q1s.count = 1; // wrist point on axis 1: q1 free
        q1s.angles[0] = seedValue(request, 0);
    }
    else
    {
        q1s = sp::rotationToPlane(h, h1, wristFromAxis1, height);
        for (int i = 0; i < q1s.count; ++i)
            q1s.angles[static_cast<std::size_t>(i)] = -q1s.angles[static_cast<std::size_t>(i)];
    }
    const Eigen::Vector3d closest = sp::rotationAbout(h1, -q1s.angles[0]) * wristFromAxis1;
    if (std::abs(h.dot(closest) - height) > kNearlyExact)
        return; // the wrist point is out of the arm's reach around axis 1

    // A direction perpendicular to h, to read the angle of R234 about h.
    const Eigen::Vector3d across = h.unitOrthogonal();
    const Eigen::Vector3d armReach = perpendicular(p4 - p3, h),
                          upperArm = perpendicular(p2 - p3, h);
    const double shortestReach = std::abs(armReach.norm() - upperArm.norm());
    const double longestReach = armReach.norm() + upperArm.norm();

    // q3 then q2 put p4 at its target (relative to axis 2, perpendicular to h); q4 completes
    // q2 + q3 + q4.
    const auto appendPlanarArmSolutions =
        [&](double q1, double q234, double q5, double q6, const Eigen::Vector3d& shoulderToWrist)
    {
        const double reach = shoulderToWrist.norm();
        const sp::Angles elbows = sp::rotationToDistance(h, armReach, upperArm, reach);
        if (!elbows.exact &&
            std::abs((sp::rotationAbout(h, elbows.angles[0]) * armReach - upperArm).norm() -
                     reach) > kNearlyExact)
            return; // the planar arm cannot reach p4's target
        for (int i3 = 0; i3 < elbows.count; ++i3)
        {
            const double elbow = elbows.angles[static_cast<std::size_t>(i3)]; // about h
            const Eigen::Vector3d reached = sp::rotationAbout(h, elbow) * armReach - upperArm;
            double q2 = seedValue(request, 1); // p4 on axis 2: q2 free
            if (reached.norm() >= kFreeLever)
                q2 = sp::rotationOnto(h, reached, shoulderToWrist).angles[0];
            const double wrist1 = q234 - q2 - elbow; // about h

            Eigen::VectorXd q(6);
            q << q1, q2, g.sign3 * elbow, g.sign4 * wrist1, q5, q6;
            for (Eigen::Index j = 0; j < 6; ++j)
                q[j] = wrapAngle(q[j]);
            out.solutions.push_back(std::move(q));
        }
    };

    for (int i1 = 0; i1 < q1s.count; ++i1)
    {
        const double q1 = q1s.angles[static_cast<std::size_t>(i1)];
        const Eigen::Matrix3d r1 = sp::rotationAbout(h1, q1);
        const Eigen::Matrix3d m = r1.transpose() * r06; // = R234 R5 R6

        const double tilt = h.dot(m * h6);
        const sp::Angles q5s = sp::rotationToPlane(h, h5, h6, tilt);
        if (!q5s.exact &&
            std::abs(h.dot(sp::rotationAbout(h5, q5s.angles[0]) * h6) - tilt) > kNearlyExact)
            continue; // no q5 tilts axis 6 as the target needs
        // Where E1 E2 E3 E4 puts the wrist point, in the frame before E1.
        const Eigen::Vector3d wristInArm = p1 + r1.transpose() * (wristTarget - p1);
        for (int i5 = 0; i5 < q5s.count; ++i5)
        {
            const double q5 = q5s.angles[static_cast<std::size_t>(i5)];
            const Eigen::Matrix3d r5 = sp::rotationAbout(h5, q5);
            // E2 E3 must put p4 (E4 keeps it) at E1^-1 G (E5 E6)^-1 p4, E5 E6 fixing w: the
            // wrist point plus M R6^T R5^T (p4 - w).
            const auto p4TargetFor = [&](double q6)
            {
                const Eigen::Matrix3d r56 = r5 * sp::rotationAbout(h6, q6);
                return Eigen::Vector3d(wristInArm + m * (r56.transpose() * (p4 - g.wrist)));
            };
            const auto reachFor = [&](double q6)
            { return perpendicular(p4TargetFor(q6) - p2, h).norm(); };

            const Eigen::Vector3d hInWrist = r5.transpose() * h;
            std::array<double, 2> q6s{0.0, 0.0};
            int q6Count = 1;
            if (h6.cross(hInWrist).norm() >= kWristSingular)
            {
                q6s[0] = -sp::rotationOnto(h6, hInWrist, m.transpose() * h).angles[0];
            }
            else
            {
                // Wrist singularity: axis 6 along h, so axes 2, 3, 4, 6 form a planar arm with one
                // free joint. q6 swings p4's target around the wrist point,
                // p4(q6) = wrist + Rot(h, -sign q6) swing; the seed's q6 when the arm reaches that,
                // else the two q6 that put p4 mid-way in the reachable part of that circle.
                q6s[0] = seedValue(request, 5);
                const double seedReach = reachFor(q6s[0]);
                if (seedReach < shortestReach - kNearlyExact ||
                    seedReach > longestReach + kNearlyExact)
                {
                    const double sign = h.dot(m * h6) >= 0.0 ? 1.0 : -1.0;
                    const Eigen::Vector3d swing = perpendicular(p4TargetFor(0.0) - wristInArm, h);
                    const Eigen::Vector3d shoulder = perpendicular(p2 - wristInArm, h);
                    const double lowest =
                        std::max(shortestReach, std::abs(shoulder.norm() - swing.norm()));
                    const double highest = std::min(longestReach, shoulder.norm() + swing.norm());
                    if (lowest > highest)
                        continue; // no q6 brings p4 within the arm's reach
                    const sp::Angles swings =
                        sp::rotationToDistance(h, swing, shoulder, 0.5 * (lowest + highest));
                    q6Count = swings.count;
                    for (int i = 0; i < swings.count; ++i)
                        q6s[static_cast<std::size_t>(i)] =
                            -sign * swings.angles[static_cast<std::size_t>(i)];
                }
            }

            for (int i6 = 0; i6 < q6Count; ++i6)
            {
                const double q6 = q6s[static_cast<std::size_t>(i6)];
                const Eigen::Matrix3d r56 = r5 * sp::rotationAbout(h6, q6);
                const Eigen::Matrix3d r234 = m * r56.transpose();
                const double q234 = sp::rotationOnto(h, across, r234 * across).angles[0];
                const Eigen::Vector3d shoulderToWrist = perpendicular(p4TargetFor(q6) - p2, h);
                appendPlanarArmSolutions(q1, q234, q5, q6, shoulderToWrist);
            }
        }
    }
}

} // namespace simox::ik
