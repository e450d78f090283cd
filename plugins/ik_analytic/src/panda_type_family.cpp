#include <simox/plugins/ik_analytic/panda_type_family.hpp>

#include <simox/plugins/ik_analytic/subproblems.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace simox::ik
{
namespace
{
using Vec7 = Eigen::Matrix<double, 7, 1>;
using subproblems::rotationAbout;

// Below this length (mm, or unitless for directions) a vector counts as zero.
constexpr double kTiny = 1e-10;
constexpr double kTurn = 2.0 * M_PI;
// As ScrewChain::fitIntoLimits: a value this far outside a limit still fits (clamped).
constexpr double kLimitTolerance = 1e-9;

/// The closest points of two lines (point, unit direction): the midpoint and their distance.
/// False when the lines are parallel.
bool closestPoint(const Eigen::Vector3d& pa, const Eigen::Vector3d& ha, const Eigen::Vector3d& pb,
                  const Eigen::Vector3d& hb, Eigen::Vector3d& midpoint, double& distance)
{
    const Eigen::Vector3d n = ha.cross(hb);
    const double nn = n.squaredNorm();
    if (nn < kTiny * kTiny)
        return false;
    // pa + s ha and pb + t hb with the connecting segment normal to both lines.
    const Eigen::Vector3d d = pb - pa;
    const double s = d.cross(hb).dot(n) / nn;
    const double t = d.cross(ha).dot(n) / nn;
    const Eigen::Vector3d a = pa + s * ha, b = pb + t * hb;
    midpoint = 0.5 * (a + b);
    distance = (a - b).norm();
    return true;
}

double distanceToLine(const Eigen::Vector3d& x, const Eigen::Vector3d& p, const Eigen::Vector3d& h)
{
    return (x - p).cross(h).norm();
}

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// A unit vector perpendicular to the unit vector h.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& h)
{
    const Eigen::Vector3d other =
        std::abs(h.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    return h.cross(other).normalized();
}

std::string number(double value)
{
    std::ostringstream text;
    text.precision(3);
    text << value;
    return text.str();
}

/// What the closed form needs of the chain, derived once per solve.
struct PandaGeometry
{
    std::array<Eigen::Vector3d, 7> h, p; ///< axes and points at q = 0
    Eigen::Vector3d shoulder = Eigen::Vector3d::Zero(), wrist = Eigen::Vector3d::Zero();
    double cos56 = 0.0;               ///< h5 . h6, kept by every configuration
    Eigen::Vector3d across3, across6; ///< perpendicular to h3, h6 (for their angles)
    Pose homeInverse = Pose::Identity();
    std::string mismatch; ///< empty when the chain has this geometry

    PandaGeometry(const ScrewChain& chain, double tolerance)
    {
        if (chain.dof() != 7 || chain.points.size() != 7)
        {
            mismatch = "expected 7 revolute joints, got " + std::to_string(chain.dof());
            return;
        }
        for (std::size_t i = 0; i < 7; ++i)
        {
            h[i] = chain.axes[i].normalized();
            p[i] = chain.points[i];
        }
        double gap = 0.0;
        if (!closestPoint(p[0], h[0], p[1], h[1], shoulder, gap))
        {
            mismatch = "axes 1 and 2 are parallel (no shoulder point)";
            return;
        }
        if (gap > tolerance)
        {
            mismatch =
                "axes 1 and 2 do not meet (" + number(gap) + " mm apart): no spherical shoulder";
            return;
        }
        if (const double miss = distanceToLine(shoulder, p[2], h[2]); miss > tolerance)
        {
            mismatch = "axis 3 misses the meeting point of axes 1 and 2 by " + number(miss) +
                       " mm: no spherical shoulder";
            return;
        }
        if (angleBetween(h[1], h[2]) < tolerance || angleBetween(h[1], -h[2]) < tolerance)
        {
            mismatch = "axes 2 and 3 are parallel: no spherical shoulder";
            return;
        }
        if (!closestPoint(p[4], h[4], p[5], h[5], wrist, gap))
        {
            mismatch = "axes 5 and 6 are parallel (no wrist point)";
            return;
        }
        if (gap > tolerance)
        {
            mismatch = "axes 5 and 6 do not meet (" + number(gap) + " mm apart)";
            return;
        }
        // Joint 4 must move the wrist point's distance from the shoulder.
        if (const double off = distanceToLine(shoulder, p[3], h[3]); off <= tolerance)
        {
            mismatch = "the shoulder point lies on axis 4 (the elbow would not change the reach)";
            return;
        }
        if (const double off = distanceToLine(wrist, p[3], h[3]); off <= tolerance)
        {
            mismatch = "the wrist point of axes 5 and 6 lies on axis 4 (the elbow would not change "
                       "the reach)";
            return;
        }
        cos56 = h[4].dot(h[5]);
        across3 = perpendicular(h[2]);
        across6 = perpendicular(h[5]);
        homeInverse = chain.home.inverse();
    }
};

/// Solutions for one value of q7; `exact` says the subproblems met their equations (else the
/// angles only come closest).
struct SolutionsAtQ7
{
    std::array<Vec7, 8> q;
    std::array<bool, 8> exact{};
    int count = 0;
};

/// How far `angle` lies outside joint i's limits (rad) after its best 2 pi shift; 0 exactly
/// when ScrewChain::fitIntoLimits accepts it.
double jointViolation(const ScrewChain& chain, Eigen::Index i, double angle)
{
    const double lo = chain.lowerLimits[i], hi = chain.upperLimits[i];
    if (angle >= lo && angle <= hi)
        return 0.0;
    const double kMin = std::ceil((lo - kLimitTolerance - angle) / kTurn);
    const double kMax = std::floor((hi + kLimitTolerance - angle) / kTurn);
    if (kMin <= kMax)
        return 0.0;
    return std::min(lo - (angle + kMax * kTurn), angle + kMin * kTurn - hi);
}

/// Subproblem 1 without its exactness check, for rotations known to exist: the angle about k
/// that takes p to q.
double angleOnto(const Eigen::Vector3d& k, const Eigen::Vector3d& p, const Eigen::Vector3d& q)
{
    return std::atan2(k.cross(p).dot(q), (p - k * k.dot(p)).dot(q));
}

/// Fills `out` with the solutions for q7 and returns the smallest limit violation (rad, summed
/// over the joints) among the exact ones, infinity when none is exact. With a finite `bound`
/// the branches that already exceed it (they cannot beat the best q7 so far) and the inexact
/// ones are dropped as soon as they show it.
double solveSixForQ7(const PandaGeometry& g, const ScrewChain& chain, const Pose& target, double q7,
                     const Eigen::VectorXd& seed, SolutionsAtQ7& out,
                     double bound = std::numeric_limits<double>::infinity())
{
    out.count = 0;
    const bool pruning = bound < std::numeric_limits<double>::infinity();
    double best = std::numeric_limits<double>::infinity();
    // The first six joints must reach G = target * (E7(q7) * home)^-1.
    Pose e7 = Pose::Identity();
    e7.linear() = rotationAbout(g.h[6], q7);
    e7.translation() = g.p[6] - e7.linear() * g.p[6];
    const Pose goal = target * g.homeInverse * e7.inverse();
    const Eigen::Matrix3d& goalRotation = goal.linear();

    // Joints 5 and 6 keep W: the elbow sets |E4 W - S| = |G W - S|.
    const Eigen::Vector3d reach = goal * g.wrist - g.shoulder;
    const double reachLength = reach.norm();
    const subproblems::Angles elbow =
        subproblems::rotationToDistance(g.h[3], g.wrist - g.p[3], g.shoulder - g.p[3], reachLength);
    if (pruning && !elbow.exact)
        return best;
    // The current axis 6 (E6 leaves its own axis alone).
    const Eigen::Vector3d axis6 = goalRotation * g.h[5];

    for (int i4 = 0; i4 < elbow.count; ++i4)
    {
        const double q4 = elbow.angles[static_cast<std::size_t>(i4)];
        const double violation4 = jointViolation(chain, 3, q4);
        if (violation4 > bound)
            continue;
        const Eigen::Matrix3d r4 = rotationAbout(g.h[3], q4);
        const Eigen::Vector3d elbowReach = g.p[3] + r4 * (g.wrist - g.p[3]) - g.shoulder;
        // R123 = Rot(reach, phi) * align, align any rotation taking the elbow's reach onto the
        // goal's.
        Eigen::Matrix3d align = Eigen::Matrix3d::Identity();
        Eigen::Vector3d spin =
            reachLength > kTiny ? Eigen::Vector3d(reach / reachLength) : Eigen::Vector3d::UnitZ();
        if (reachLength > kTiny && elbowReach.norm() > kTiny)
            align = Eigen::Quaterniond::FromTwoVectors(elbowReach, reach).toRotationMatrix();
        else if (elbowReach.norm() > kTiny)
            spin = elbowReach.normalized();
        // The current axis 5 keeps its angle to the current axis 6.
        const subproblems::Angles spins =
            subproblems::rotationToPlane(axis6, spin, align * r4 * g.h[4], g.cos56);
        if (pruning && !spins.exact)
            continue;
        for (int iphi = 0; iphi < spins.count; ++iphi)
        {
            const Eigen::Matrix3d r123 =
                rotationAbout(spin, spins.angles[static_cast<std::size_t>(iphi)]) * align;
            // R1 R2 h3 = R123 h3, i.e. Rot(h1, -q1) R123 h3 = Rot(h2, q2) h3.
            const Eigen::Vector3d axis3 = r123 * g.h[2];
            subproblems::AnglePairs shoulder;
            if (g.h[0].cross(axis3).norm() < 1e-12)
            {
                // Axis 3 lies on axis 1: only q1 + q3 counts; q1 keeps the seed's value.
                shoulder.count = 1;
                const double q2 = subproblems::rotationOnto(g.h[1], g.h[2], axis3).angles[0];
                shoulder.pairs[0] = {-seed[0], q2};
                shoulder.exact = (rotationAbout(g.h[1], q2) * g.h[2] - axis3).norm() < 1e-9;
            }
            else
            {
                shoulder = subproblems::twoRotationsMeet(g.h[0], axis3, g.h[1], g.h[2]);
            }
            if (pruning && !shoulder.exact)
                continue;
            for (int i12 = 0; i12 < shoulder.count; ++i12)
            {
                const auto& pair = shoulder.pairs[static_cast<std::size_t>(i12)];
                const double q1 = -pair[0], q2 = pair[1];
                const double violation12 =
                    violation4 + jointViolation(chain, 0, q1) + jointViolation(chain, 1, q2);
                if (violation12 > bound)
                    continue;
                const Eigen::Matrix3d r12 = rotationAbout(g.h[0], q1) * rotationAbout(g.h[1], q2);
                const double q3 = angleOnto(g.h[2], g.across3, r12.transpose() * r123 * g.across3);
                const double violation123 = violation12 + jointViolation(chain, 2, q3);
                if (violation123 > bound)
                    continue;
                const Eigen::Matrix3d r1234 = r123 * r4;
                const double q5 = angleOnto(g.h[4], g.h[5], r1234.transpose() * axis6);
                const Eigen::Matrix3d r6 =
                    rotationAbout(g.h[4], q5).transpose() * r1234.transpose() * goalRotation;
                const double q6 = angleOnto(g.h[5], g.across6, r6 * g.across6);
                const double violation = violation123 + jointViolation(chain, 4, q5) +
                                         jointViolation(chain, 5, q6) +
                                         jointViolation(chain, 6, q7);
                if (violation > bound)
                    continue;
                const auto slot = static_cast<std::size_t>(out.count++);
                out.q[slot] << q1, q2, q3, q4, q5, q6, q7;
                out.exact[slot] = elbow.exact && spins.exact && shoulder.exact;
                if (out.exact[slot] && out.q[slot].allFinite())
                    best = std::min(best, violation);
            }
        }
    }
    return best;
}

/// Appends the exact solutions; when there is none, the closest ones (for a target out of reach).
void append(const SolutionsAtQ7& solutions, bool evenIfNoneIsExact,
            std::vector<Eigen::VectorXd>& out)
{
    const bool anyExact =
        std::any_of(solutions.exact.begin(), solutions.exact.begin() + solutions.count,
                    [](bool exact) { return exact; });
    for (int i = 0; i < solutions.count; ++i)
        if (solutions.exact[static_cast<std::size_t>(i)] || (!anyExact && evenIfNoneIsExact))
            out.emplace_back(solutions.q[static_cast<std::size_t>(i)]);
}

// The sweep of q7: a first pass every kFirstStep rad outwards from the seed, alternating sides,
// then passes at the midpoints of the previous ones (half the step each time). On the bench's
// 10,000 Panda queries the seed's q7 is feasible for 37 %; among the first 1,000 the narrowest
// feasible q7 interval was 0.025 rad wide. 0.5 rad first (12 values across the Panda's range)
// needs 4.5 values on average and reaches 1/64 rad spacing within 500 (0.1 rad needed 14.7).
constexpr double kFirstStep = 0.5;
// Finer q7 steps than this change the pose by less than the solver's verification notices.
constexpr double kSmallestStep = 1e-7;

} // namespace

std::string PandaTypeFamily::description() const
{
    return "7 revolute joints: axes 1, 2, 3 meet in one point S (spherical shoulder), axes 5 and 6 "
           "meet in one point W, axis 4 passes through neither (the elbow sets |W - S|); joint 7 "
           "arbitrary, swept as the free parameter";
}

std::string PandaTypeFamily::mismatch(const ScrewChain& chain, double tolerance) const
{
    return PandaGeometry(chain, tolerance).mismatch;
}

void PandaTypeFamily::solveAtQ7(const ScrewChain& chain, const Pose& target, double q7,
                                const Eigen::VectorXd& seed,
                                std::vector<Eigen::VectorXd>& out) const
{
    const PandaGeometry geometry(chain, 1e-6);
    SolutionsAtQ7 solutions;
    solveSixForQ7(geometry, chain, target, q7,
                  seed.size() == 7 ? seed : Eigen::VectorXd(Eigen::VectorXd::Zero(7)), solutions);
    append(solutions, false, out);
}

void PandaTypeFamily::solve(const ScrewChain& chain, const ClosedFormRequest& request,
                            ClosedFormCandidates& out) const
{
    const PandaGeometry geometry(chain, 1e-6);
    const Eigen::VectorXd seed =
        request.seed.size() == 7 ? request.seed
                                 : Eigen::VectorXd(0.5 * (chain.lowerLimits + chain.upperLimits));
    const double lo = chain.lowerLimits[6], hi = chain.upperLimits[6];
    const double start = std::isfinite(seed[6]) ? std::clamp(seed[6], lo, hi) : 0.5 * (lo + hi);
    const int budget = std::max(1, request.maxIterations);

    SolutionsAtQ7 solutions;
    double bestScore = std::numeric_limits<double>::infinity();
    double bestQ7 = start;
    int tried = 0;
    // Evaluates q7 (dropping branches worse than the best so far); true when a solution there
    // fits the limits (the sweep stops).
    const auto tryQ7 = [&](double q7)
    {
        ++tried;
        const double score =
            solveSixForQ7(geometry, chain, request.target, q7, seed, solutions, bestScore);
        if (score < bestScore)
        {
            bestScore = score;
            bestQ7 = q7;
        }
        return score == 0.0;
    };

    bool found = tryQ7(start);
    // Pass k visits offsets (2j + 1) * step for step = kFirstStep / 2^k (k >= 1), and j * step
    // (j >= 1) in the first pass: together every multiple of the finest step, coarse ones first.
    // A pass whose offsets all leave q7's range still leads to finer ones (narrow ranges).
    for (int pass = 0; !found && tried < budget; ++pass)
    {
        const double step = kFirstStep / std::ldexp(1.0, pass);
        if (step < kSmallestStep)
            break;
        for (int j = 0; !found && tried < budget; ++j)
        {
            const double offset = pass == 0 ? (j + 1) * step : (2 * j + 1) * step;
            if (start + offset > hi && start - offset < lo)
                break;
            for (const double q7 : {start + offset, start - offset})
                if (q7 >= lo && q7 <= hi && !found && tried < budget)
                    found = tryQ7(q7);
        }
    }
    out.iterations += tried;
    // Where the sweep stopped, pruning dropped only branches outside the limits; otherwise the
    // closest q7 is solved again in full.
    if (!found)
        solveSixForQ7(geometry, chain, request.target, bestQ7, seed, solutions);
    append(solutions, true, out.solutions);
}

} // namespace simox::ik
