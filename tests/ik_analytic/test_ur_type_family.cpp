// The UR-type closed form: which chains it recognises, exact round trips on the bench UR5, the
// bench's IK queries through the analytic solver, and singular targets.
#include "analytic_test_support.hpp"

#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>
#include <simox/plugins/ik_analytic/subproblems.hpp>
#include <simox/plugins/ik_analytic/ur_type_family.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace
{
using simox::Pose;
using simox::ik::ClosedFormCandidates;
using simox::ik::ClosedFormRequest;
using simox::ik::ScrewChain;
using simox::ik::UrTypeFamily;
using simox::test::BenchArm;
using simox::test::benchFile;

const std::string kUr5 = "robots/ur5.xml";

double rotationError(const Pose& a, const Pose& b)
{
    return simox::kinematics::rotationAngle(a.linear(), b.linear());
}
double positionError(const Pose& a, const Pose& b)
{
    return (a.translation() - b.translation()).norm();
}

/// Largest difference of two configurations, each angle compared modulo 2 pi.
double angleDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    double worst = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2.0 * M_PI)));
    return worst;
}

Eigen::VectorXd randomConfiguration(const ScrewChain& chain, std::mt19937_64& random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd q(chain.dof());
    for (Eigen::Index j = 0; j < q.size(); ++j)
        q[j] = chain.lowerLimits[j] + (chain.upperLimits[j] - chain.lowerLimits[j]) * unit(random);
    return q;
}

std::vector<Eigen::VectorXd> solveFor(const ScrewChain& chain, const Pose& target,
                                      const Eigen::VectorXd& seed)
{
    ClosedFormRequest request;
    request.target = target;
    request.seed = seed;
    ClosedFormCandidates out;
    UrTypeFamily().solve(chain, request, out);
    return out.solutions;
}

/// The UR5's chain with axis `joint` (0-based) turned by `angle` about the normal of axes 1
/// and 2 (through its point), so that it leaves the family.
ScrewChain tilted(ScrewChain chain, std::size_t joint, double angle)
{
    const Eigen::Vector3d normal = chain.axes[0].cross(chain.axes[1]).normalized();
    chain.axes[joint] = Eigen::AngleAxisd(angle, normal) * chain.axes[joint];
    return chain;
}
} // namespace

TEST(UrTypeFamily, Ur5Matches)
{
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const ScrewChain chain = BenchArm(benchFile(kUr5)).screwChain();
    EXPECT_EQ(UrTypeFamily().mismatch(chain), "");
    const simox::ik::AnalyticIkSolver solver;
    const simox::ik::ClosedFormFamily* family = solver.familyFor(chain);
    ASSERT_NE(family, nullptr);
    EXPECT_EQ(family->name(), "ur-type");
}

TEST(UrTypeFamily, PandaDoesNotMatch)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    const ScrewChain chain = BenchArm(benchFile("robots/panda.xml")).screwChain();
    EXPECT_EQ(UrTypeFamily().mismatch(chain), "expected 6 revolute joints, got 7");
}

TEST(UrTypeFamily, ChainsOutsideTheFamilySayWhy)
{
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const ScrewChain ur5 = BenchArm(benchFile(kUr5)).screwChain();
    const UrTypeFamily family;
    EXPECT_EQ(family.mismatch(tilted(ur5, 2, 0.3)), "axes 2 and 3 are not parallel (0.3 rad)");
    EXPECT_EQ(family.mismatch(tilted(ur5, 3, -0.25)), "axes 3 and 4 are not parallel (0.25 rad)");

    // Axis 6 moved 12 mm along the common normal of axes 5 and 6.
    ScrewChain offsetWrist = ur5;
    offsetWrist.points[5] += 12.0 * ur5.axes[4].cross(ur5.axes[5]).normalized();
    EXPECT_EQ(family.mismatch(offsetWrist), "axes 5 and 6 do not intersect (distance 12 mm)");

    ScrewChain parallelWrist = ur5;
    parallelWrist.axes[5] = ur5.axes[4];
    EXPECT_EQ(family.mismatch(parallelWrist),
              "axes 5 and 6 are parallel (they must intersect in one point)");

    ScrewChain coincidentElbow = ur5;
    coincidentElbow.points[2] = ur5.points[1] + 50.0 * ur5.axes[1];
    EXPECT_EQ(family.mismatch(coincidentElbow),
              "axes 2 and 3 coincide (the planar arm needs distinct parallel axes)");

    ScrewChain parallelBase = ur5;
    parallelBase.axes[0] = ur5.axes[1];
    EXPECT_EQ(family.mismatch(parallelBase), "axis 1 is parallel to axes 2-4");

    // A tilt below the tolerance still matches.
    EXPECT_EQ(family.mismatch(tilted(ur5, 2, 1e-8)), "");
}

TEST(UrTypeFamily, RoundTripsReproduceThePoseAndContainTheOriginal)
{
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const BenchArm arm(benchFile(kUr5));
    const ScrewChain chain = arm.screwChain();
    std::mt19937_64 random(61);
    int withEight = 0;
    for (int trial = 0; trial < 1000; ++trial)
    {
        const Eigen::VectorXd q = randomConfiguration(chain, random);
        const Pose target = chain.forward(q);
        const std::vector<Eigen::VectorXd> solutions =
            solveFor(chain, target, randomConfiguration(chain, random));
        ASSERT_GE(solutions.size(), 1u) << "trial " << trial;
        ASSERT_LE(solutions.size(), 8u) << "trial " << trial;
        withEight += solutions.size() == 8u ? 1 : 0;
        double nearestOriginal = std::numeric_limits<double>::infinity();
        for (const Eigen::VectorXd& s : solutions)
        {
            const Pose screw = chain.forward(s), engine = arm.forward(s);
            EXPECT_LT(positionError(screw, target), 1e-6)
                << "trial " << trial << " q " << s.transpose();
            EXPECT_LT(rotationError(screw, target), 1e-9)
                << "trial " << trial << " q " << s.transpose();
            EXPECT_LT(positionError(engine, target), 1e-6)
                << "trial " << trial << " q " << s.transpose();
            EXPECT_LT(rotationError(engine, target), 1e-9)
                << "trial " << trial << " q " << s.transpose();
            nearestOriginal = std::min(nearestOriginal, angleDistance(s, q));
        }
        EXPECT_LT(nearestOriginal, 1e-7) << "trial " << trial << " original " << q.transpose();
    }
    // The UR5's reach makes all eight branches real for most configurations.
    EXPECT_GT(withEight, 500);
}

TEST(UrTypeFamily, GenericConfigurationHasEightDistinctSolutions)
{
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const BenchArm arm(benchFile(kUr5));
    const ScrewChain chain = arm.screwChain();
    Eigen::VectorXd q(6);
    q << 0.3, -1.2, 1.1, -0.9, 0.8, 0.4;
    const Pose target = arm.forward(q);
    const std::vector<Eigen::VectorXd> solutions =
        solveFor(chain, target, Eigen::VectorXd::Zero(6));
    ASSERT_EQ(solutions.size(), 8u);
    for (std::size_t i = 0; i < solutions.size(); ++i)
    {
        EXPECT_LT(positionError(arm.forward(solutions[i]), target), 1e-6);
        EXPECT_LT(rotationError(arm.forward(solutions[i]), target), 1e-9);
        for (std::size_t j = 0; j < i; ++j)
            EXPECT_GT(angleDistance(solutions[i], solutions[j]), 1e-3)
                << i << " and " << j << " coincide";
    }
}

TEST(UrTypeFamily, BenchQueriesThroughTheAnalyticSolver)
{
    const std::string csv = benchFile("queries/ik_ur5.csv");
    SIMOX_REQUIRE_SHARED("bench/queries/ik_ur5.csv");
    const BenchArm arm(benchFile(kUr5));
    const std::vector<simox::test::BenchIkQuery> queries = simox::test::readBenchIkQueries(csv, 6);
    ASSERT_EQ(queries.size(), 10000u);
    const simox::ik::AnalyticIkSolver solver;
    int successes = 0;
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
        const simox::ik::IkProblem problem = arm.problem(queries[i].target, queries[i].seed);
        const simox::ik::IkResult r = solver.solve(problem);
        if (!r.success)
            continue;
        ++successes;
        // Independent check: the engine's FK and the limits, at the bench's tolerances.
        ASSERT_EQ(r.q.size(), 6);
        const Pose reached = arm.forward(r.q);
        EXPECT_LT(positionError(reached, queries[i].target), 0.1) << "query " << i;
        EXPECT_LT(rotationError(reached, queries[i].target), 1e-3) << "query " << i;
        for (Eigen::Index j = 0; j < 6; ++j)
        {
            EXPECT_GE(r.q[j], problem.lowerLimits[j]) << "query " << i << " joint " << j;
            EXPECT_LE(r.q[j], problem.upperLimits[j]) << "query " << i << " joint " << j;
        }
    }
    const double rate = successes / static_cast<double>(queries.size());
    RecordProperty("success_rate", std::to_string(rate));
    EXPECT_GE(rate, 0.999) << successes << " of " << queries.size();
}

TEST(UrTypeFamily, WristSingularityGivesAVerifiedSolution)
{
    // q5 = 0 or pi puts axis 6 along axes 2-4: axes 2, 3, 4, 6 form a planar arm with one free
    // joint. q6 takes the seed's value when the arm then reaches, else a value that it reaches.
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const BenchArm arm(benchFile(kUr5));
    const ScrewChain chain = arm.screwChain();
    const simox::ik::AnalyticIkSolver solver;
    std::mt19937_64 random(67);
    int keptSeedQ6 = 0, movedQ6 = 0;
    for (int trial = 0; trial < 50; ++trial)
    {
        Eigen::VectorXd q = randomConfiguration(chain, random);
        q[4] = trial % 2 == 0 ? 0.0 : M_PI;
        const Pose target = arm.forward(q);
        const Eigen::VectorXd seed = randomConfiguration(chain, random);
        const std::vector<Eigen::VectorXd> solutions = solveFor(chain, target, seed);
        ASSERT_FALSE(solutions.empty()) << "trial " << trial;
        for (const Eigen::VectorXd& s : solutions)
        {
            ASSERT_TRUE(s.allFinite()) << s.transpose();
            // q5 comes from a double root here (about 1e-8 rad accurate).
            EXPECT_LT(positionError(chain.forward(s), target), 1e-5)
                << "trial " << trial << " q " << s.transpose();
            EXPECT_LT(rotationError(chain.forward(s), target), 1e-7)
                << "trial " << trial << " q " << s.transpose();
        }
        const bool seedKept =
            std::abs(std::remainder(solutions[0][5] - seed[5], 2.0 * M_PI)) < 1e-12;
        (seedKept ? keptSeedQ6 : movedQ6) += 1;

        const simox::ik::IkResult r = solver.solve(arm.problem(target, seed));
        ASSERT_TRUE(r.success) << "trial " << trial << ": " << r.message;
        ASSERT_TRUE(r.q.allFinite());
        EXPECT_LT(positionError(arm.forward(r.q), target), 0.1);
        EXPECT_LT(rotationError(arm.forward(r.q), target), 1e-3);
    }
    // Both ways of picking the free q6 were exercised.
    EXPECT_GT(keptSeedQ6, 0);
    EXPECT_GT(movedQ6, 0);
}

TEST(UrTypeFamily, WristPointOnAxis1IsACleanFailureOnTheUr5)
{
    // The UR5's shoulder offset keeps the wrist point 109.15 mm (d4) from axis 1 at best: a
    // target that puts it on the axis is out of reach.
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const BenchArm arm(benchFile(kUr5));
    const ScrewChain chain = arm.screwChain();
    Eigen::VectorXd q(6);
    q << 0.3, -1.2, 1.1, -0.9, 0.8, 0.4;
    Pose target = arm.forward(q);
    const Eigen::Vector3d wrist =
        chain.points[5]; // axes 5 and 6 meet at joint 6's origin (DH frame 5)
    const Eigen::Vector3d wristTarget = target * chain.home.inverse() * wrist - chain.points[0];
    target.translation() -= wristTarget - chain.axes[0] * chain.axes[0].dot(wristTarget);
    const simox::ik::IkResult r = simox::ik::AnalyticIkSolver().solve(arm.problem(target, q));
    EXPECT_FALSE(r.success);
    EXPECT_FALSE(r.message.empty());
    EXPECT_TRUE(solveFor(chain, target, q).empty());
}

TEST(UrTypeFamily, WristPointOnAxis1TakesTheSeedsQ1WithoutShoulderOffset)
{
    // The UR5 with axes 2-6 shifted along axis 2 so that the shoulder offset vanishes: the
    // wrist point can reach axis 1, and there q1 is free.
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    ScrewChain chain = BenchArm(benchFile(kUr5)).screwChain();
    const Eigen::Vector3d h = chain.axes[1], h1 = chain.axes[0];
    const double offset = h.dot(chain.points[5] - chain.points[0]);
    ASSERT_GT(std::abs(offset), 100.0);
    for (std::size_t i = 1; i < 6; ++i)
        chain.points[i] -= offset * h;
    chain.home.translation() -= offset * h;
    ASSERT_EQ(UrTypeFamily().mismatch(chain), "");

    // q2 chosen so that E2 E3 E4 w lands on axis 1 (zero component along h1 x h).
    Eigen::VectorXd q(6);
    q << 0.7, 0.0, 1.1, -0.9, 0.8, 0.4;
    Eigen::VectorXd upToElbow = q;
    upToElbow[0] = 0.0;
    const Eigen::Vector3d wristAfterElbow =
        chain.forward(upToElbow) * chain.home.inverse() * chain.points[5];
    const Eigen::Vector3d across = h1.cross(h).normalized();
    const auto q2 =
        simox::ik::subproblems::rotationToPlane(across, h, wristAfterElbow - chain.points[1],
                                                across.dot(chain.points[0] - chain.points[1]));
    ASSERT_TRUE(q2.exact);
    q[1] = q2.angles[0];
    const Pose target = chain.forward(q);
    const Eigen::Vector3d wristTarget =
        target * chain.home.inverse() * chain.points[5] - chain.points[0];
    ASSERT_LT((wristTarget - h1 * h1.dot(wristTarget)).norm(), 1e-9);

    Eigen::VectorXd seed(6);
    seed << -1.9, 0.2, 0.3, 0.4, 0.5, 0.6;
    const std::vector<Eigen::VectorXd> solutions = solveFor(chain, target, seed);
    ASSERT_FALSE(solutions.empty());
    for (const Eigen::VectorXd& s : solutions)
    {
        ASSERT_TRUE(s.allFinite()) << s.transpose();
        EXPECT_NEAR(s[0], seed[0], 1e-12);
        EXPECT_LT(positionError(chain.forward(s), target), 1e-6) << s.transpose();
        EXPECT_LT(rotationError(chain.forward(s), target), 1e-9) << s.transpose();
    }
}

TEST(UrTypeFamily, ShoulderDoubleRootGivesVerifiedSolutions)
{
    // The wrist point at exactly the shoulder offset from axis 1 (straight above the shoulder
    // in the arm's plane): both q1 branches merge, q1 from a double root.
    SIMOX_REQUIRE_SHARED("bench/" + std::string(kUr5));
    const BenchArm arm(benchFile(kUr5));
    const ScrewChain chain = arm.screwChain();
    Eigen::VectorXd q(6);
    q << 0.5, -1.4, 0.6, -0.9, 0.8, 0.4;
    Pose target = arm.forward(q);
    const Eigen::Vector3d& h1 = chain.axes[0];
    const Eigen::Vector3d wrist = target * chain.home.inverse() * chain.points[5];
    const Eigen::Vector3d fromAxis1 =
        wrist - chain.points[0] - h1 * h1.dot(wrist - chain.points[0]);
    const Eigen::Vector3d shoulderAxis =
        simox::ik::subproblems::rotationAbout(h1, q[0]) * chain.axes[1];
    const Eigen::Vector3d inArmPlane = fromAxis1 - shoulderAxis * shoulderAxis.dot(fromAxis1);
    ASSERT_GT(inArmPlane.norm(), 1.0); // the move below is a real one
    target.translation() -= inArmPlane;

    const std::vector<Eigen::VectorXd> solutions = solveFor(chain, target, q);
    ASSERT_FALSE(solutions.empty());
    for (const Eigen::VectorXd& s : solutions)
    {
        ASSERT_TRUE(s.allFinite()) << s.transpose();
        EXPECT_LT(std::abs(std::remainder(s[0] - solutions[0][0], 2.0 * M_PI)), 1e-6)
            << "one q1 branch";
        EXPECT_LT(positionError(arm.forward(s), target), 1e-4) << s.transpose();
        EXPECT_LT(rotationError(arm.forward(s), target), 1e-7) << s.transpose();
    }
    const simox::ik::IkResult r = simox::ik::AnalyticIkSolver().solve(arm.problem(target, q));
    ASSERT_TRUE(r.success) << r.message;
    EXPECT_LT(positionError(arm.forward(r.q), target), 0.1);
    EXPECT_LT(rotationError(arm.forward(r.q), target), 1e-3);
}
