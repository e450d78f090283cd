// The Panda-type closed form: which chains it recognises, its solutions for a fixed q7, and the
// analytic solver with it on the bench's Panda queries.
#include "analytic_test_support.hpp"

#include <simox/kinematics/jacobian.hpp>
#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>
#include <simox/plugins/ik_analytic/panda_type_family.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace
{
using simox::Pose;
using simox::ik::PandaTypeFamily;
using simox::ik::ScrewChain;
using simox::test::BenchArm;
using simox::test::benchFile;

Eigen::VectorXd randomWithinLimits(const BenchArm& arm, std::mt19937_64& random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd q(arm.group.size());
    for (Eigen::Index j = 0; j < q.size(); ++j)
        q[j] = arm.group.lo[j] + (arm.group.hi[j] - arm.group.lo[j]) * unit(random);
    return q;
}

double positionError(const Pose& a, const Pose& b)
{
    return (a.translation() - b.translation()).norm();
}

double orientationError(const Pose& a, const Pose& b)
{
    return simox::kinematics::rotationAngle(a.linear(), b.linear());
}

/// Largest |a_i - b_i| with each difference taken modulo 2 pi.
double angularDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
    double worst = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i)
        worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2.0 * M_PI)));
    return worst;
}

bool withinLimits(const BenchArm& arm, const Eigen::VectorXd& q)
{
    for (Eigen::Index i = 0; i < q.size(); ++i)
        if (!(q[i] >= arm.group.lo[i] - 1e-12 && q[i] <= arm.group.hi[i] + 1e-12))
            return false;
    return true;
}

class PandaTypeFamilyTest : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
        arm = std::make_unique<BenchArm>(benchFile("robots/panda.xml"));
        chain = arm->screwChain();
    }

    std::unique_ptr<BenchArm> arm;
    ScrewChain chain;
    PandaTypeFamily family;
};
} // namespace

TEST_F(PandaTypeFamilyTest, PandaMatches)
{
    EXPECT_EQ(family.mismatch(chain), "");
    const simox::ik::AnalyticIkSolver solver;
    std::string why;
    const simox::ik::ClosedFormFamily* found = solver.familyFor(chain, &why);
    ASSERT_NE(found, nullptr) << why;
    EXPECT_EQ(found->name(), "panda-type");
}

TEST(PandaTypeFamily, Ur5DoesNotMatch)
{
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    const ScrewChain ur5 = BenchArm(benchFile("robots/ur5.xml")).screwChain();
    EXPECT_EQ(PandaTypeFamily().mismatch(ur5), "expected 7 revolute joints, got 6");
}

TEST_F(PandaTypeFamilyTest, ShoulderThatIsNotSphericalDoesNotMatch)
{
    // Axis 3 is the vertical line through the shoulder (0, 0, 333) at q = 0; moving its point
    // 5 mm sideways makes it miss the point where axes 1 and 2 meet by 5 mm.
    ScrewChain offset = chain;
    offset.points[2] += Eigen::Vector3d(5.0, 0.0, 0.0);
    EXPECT_EQ(family.mismatch(offset),
              "axis 3 misses the meeting point of axes 1 and 2 by 5 mm: no spherical shoulder");

    // Axis 2 (along y through z = 333) lifted by 3 mm no longer meets axis 1 (the z axis).
    ScrewChain lifted = chain;
    lifted.points[1] += Eigen::Vector3d(3.0, 0.0, 0.0);
    EXPECT_EQ(family.mismatch(lifted),
              "axes 1 and 2 do not meet (3 mm apart): no spherical shoulder");

    const simox::ik::AnalyticIkSolver solver;
    std::string why;
    EXPECT_EQ(solver.familyFor(offset, &why), nullptr);
    EXPECT_NE(why.find("panda-type: axis 3 misses"), std::string::npos) << why;
}

TEST_F(PandaTypeFamilyTest, WristAxesThatDoNotMeetDoNotMatch)
{
    // Axes 5 (vertical) and 6 (along -y) meet at (0, 0, 1033); axis 6 moved 2 mm along x.
    ScrewChain skewed = chain;
    skewed.points[5] += Eigen::Vector3d(2.0, 0.0, 0.0);
    EXPECT_EQ(family.mismatch(skewed), "axes 5 and 6 do not meet (2 mm apart)");

    ScrewChain parallel = chain;
    parallel.axes[5] = parallel.axes[4];
    EXPECT_EQ(family.mismatch(parallel), "axes 5 and 6 are parallel (no wrist point)");
}

TEST_F(PandaTypeFamilyTest, ElbowOnTheShoulderDoesNotMatch)
{
    // Axis 4 through the shoulder point: the elbow no longer changes the reach.
    ScrewChain elbow = chain;
    elbow.points[3] = Eigen::Vector3d(0.0, 0.0, 333.0);
    EXPECT_EQ(family.mismatch(elbow),
              "the shoulder point lies on axis 4 (the elbow would not change the reach)");
}

TEST_F(PandaTypeFamilyTest, SolutionsForFixedQ7ReproduceThePoseAndIncludeTheOrigin)
{
    std::mt19937_64 random(61);
    int counted = 0;
    for (int trial = 0; trial < 1000; ++trial)
    {
        const Eigen::VectorXd q = randomWithinLimits(*arm, random);
        const Pose target = arm->forward(q);
        std::vector<Eigen::VectorXd> solutions;
        family.solveAtQ7(chain, target, q[6], q, solutions);
        ASSERT_FALSE(solutions.empty()) << "trial " << trial;
        ASSERT_LE(solutions.size(), 8u);
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::VectorXd& s : solutions)
        {
            ASSERT_TRUE(s.allFinite());
            EXPECT_EQ(s[6], q[6]);
            const Pose screw = chain.forward(s), engine = arm->forward(s);
            EXPECT_LT(positionError(screw, target), 1e-6) << "trial " << trial;
            EXPECT_LT(orientationError(screw, target), 1e-9) << "trial " << trial;
            EXPECT_LT(positionError(engine, target), 1e-6) << "trial " << trial;
            EXPECT_LT(orientationError(engine, target), 1e-9) << "trial " << trial;
            nearest = std::min(nearest, angularDistance(s, q));
        }
        EXPECT_LT(nearest, 1e-7) << "trial " << trial
                                 << ": the original configuration is not among the solutions";
        counted += static_cast<int>(solutions.size());
    }
    // The Panda's generic pose has 8 solutions at a fixed q7 in most cases, never fewer than 1.
    EXPECT_GT(counted, 1000 * 4);
}

TEST_F(PandaTypeFamilyTest, ElbowPlaneAndRightAnglesAreNotNeeded)
{
    // The closed form only needs the shoulder point, the wrist point and an elbow off both:
    // tilt axis 4 by 0.2 rad out of the plane normal to W - S and axis 6 by 0.3 rad towards
    // axis 5 (still through W = (0, 0, 1033)); the solutions still reproduce the pose.
    ScrewChain tilted = chain;
    tilted.axes[3] = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) * chain.axes[3];
    tilted.axes[5] = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * chain.axes[5];
    ASSERT_GT(std::abs(tilted.axes[4].dot(tilted.axes[5])), 0.25);
    ASSERT_EQ(family.mismatch(tilted), "");
    std::mt19937_64 random(62);
    for (int trial = 0; trial < 200; ++trial)
    {
        const Eigen::VectorXd q = randomWithinLimits(*arm, random);
        const Pose target = tilted.forward(q);
        std::vector<Eigen::VectorXd> solutions;
        family.solveAtQ7(tilted, target, q[6], q, solutions);
        ASSERT_FALSE(solutions.empty()) << "trial " << trial;
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::VectorXd& s : solutions)
        {
            EXPECT_LT(positionError(tilted.forward(s), target), 1e-6) << "trial " << trial;
            EXPECT_LT(orientationError(tilted.forward(s), target), 1e-9) << "trial " << trial;
            nearest = std::min(nearest, angularDistance(s, q));
        }
        EXPECT_LT(nearest, 1e-7) << "trial " << trial;
    }
}

TEST_F(PandaTypeFamilyTest, SolverMeetsTheBenchQueries)
{
    SIMOX_REQUIRE_SHARED("bench/queries/ik_panda.csv");
    const auto queries = simox::test::readBenchIkQueries(benchFile("queries/ik_panda.csv"), 7);
    ASSERT_EQ(queries.size(), 10000u);
    const simox::ik::AnalyticIkSolver solver;
    int successes = 0;
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
        const simox::ik::IkResult result =
            solver.solve(arm->problem(queries[i].target, queries[i].seed));
        if (!result.success)
            continue;
        ++successes;
        // Independent check: the engine's FK and the raw limits.
        ASSERT_EQ(result.q.size(), 7);
        const Pose reached = arm->forward(result.q);
        EXPECT_LT(positionError(reached, queries[i].target), 0.1) << "query " << i;
        EXPECT_LT(orientationError(reached, queries[i].target), 1e-3) << "query " << i;
        EXPECT_TRUE(withinLimits(*arm, result.q)) << "query " << i;
        EXPECT_GE(result.iterations, 1);
        EXPECT_LE(result.iterations, 500);
    }
    EXPECT_GE(successes, 9990) << successes << " of 10000";
}

TEST_F(PandaTypeFamilyTest, SweepLeavesTheSeedsQ7OnlyWhenNoSolutionThereFitsTheLimits)
{
    SIMOX_REQUIRE_SHARED("bench/queries/ik_panda.csv");
    const auto queries = simox::test::readBenchIkQueries(benchFile("queries/ik_panda.csv"), 7, 50);
    const simox::ik::AnalyticIkSolver solver;
    int swept = 0;
    for (const auto& query : queries)
    {
        // Is some solution at the seed's q7 within the limits?
        std::vector<Eigen::VectorXd> atSeed;
        family.solveAtQ7(chain, query.target, query.seed[6], query.seed, atSeed);
        bool seedFits = false;
        for (Eigen::VectorXd q : atSeed)
            seedFits = chain.fitIntoLimits(q, query.seed) || seedFits;

        simox::ik::IkProblem problem = arm->problem(query.target, query.seed);
        const simox::ik::IkResult full = solver.solve(problem);
        ASSERT_TRUE(full.success) << full.message;
        problem.maxIterations = 1;
        const simox::ik::IkResult once = solver.solve(problem);
        EXPECT_EQ(once.iterations, 1);
        EXPECT_EQ(once.success, seedFits);
        if (seedFits)
        {
            EXPECT_EQ(full.iterations, 1);
            EXPECT_EQ(full.q[6], query.seed[6]);
        }
        else
        {
            ++swept;
            EXPECT_GT(full.iterations, 1);
            EXPECT_NE(full.q[6], query.seed[6]);
        }
    }
    // About 64 % of the bench's seeds need the sweep.
    EXPECT_GT(swept, 10);
}

TEST_F(PandaTypeFamilyTest, SweepRefinesWithinANarrowQ7Range)
{
    // q7 limited to the reference's value +- 0.2 rad, the seed's q7 near one end: the first
    // passes' offsets (0.5, 0.25 rad) leave the range on both sides, finer ones find the
    // reference's neighbourhood, where solutions fit.
    SIMOX_REQUIRE_SHARED("bench/queries/ik_panda.csv");
    const auto queries = simox::test::readBenchIkQueries(benchFile("queries/ik_panda.csv"), 7, 10);
    const simox::ik::AnalyticIkSolver solver;
    for (std::size_t i = 0; i < queries.size(); ++i)
    {
        const double reference7 = queries[i].reference[6];
        Eigen::VectorXd seed = queries[i].seed;
        seed[6] = reference7 + 0.19;
        simox::ik::IkProblem problem = arm->problem(queries[i].target, seed);
        problem.lowerLimits[6] = reference7 - 0.2;
        problem.upperLimits[6] = reference7 + 0.2;
        const simox::ik::IkResult result = solver.solve(problem);
        ASSERT_TRUE(result.success) << "query " << i << ": " << result.message;
        EXPECT_GE(result.q[6], reference7 - 0.2);
        EXPECT_LE(result.q[6], reference7 + 0.2);
        EXPECT_LT(positionError(arm->forward(result.q), queries[i].target), 0.1);
    }
}

TEST_F(PandaTypeFamilyTest, SeedsConfigurationIsKeptWhenItIsTheTarget)
{
    // From a seed that already reaches the target the solver stays at the seed's q7 and returns
    // the seed itself (the nearest solution).
    std::mt19937_64 random(7);
    for (int trial = 0; trial < 20; ++trial)
    {
        const Eigen::VectorXd q = randomWithinLimits(*arm, random);
        const simox::ik::IkResult result =
            simox::ik::AnalyticIkSolver().solve(arm->problem(arm->forward(q), q));
        ASSERT_TRUE(result.success) << result.message;
        EXPECT_EQ(result.iterations, 1);
        EXPECT_LT((result.q - q).cwiseAbs().maxCoeff(), 1e-7);
    }
}

TEST_F(PandaTypeFamilyTest, DegenerateTargetsGiveNoNanAndAVerifiedSolutionOrACleanFailure)
{
    const simox::ik::AnalyticIkSolver solver;
    const Eigen::VectorXd seed = 0.5 * (arm->group.lo + arm->group.hi);
    std::vector<Pose> targets;

    // Out of reach: 5 m away.
    Pose far = arm->forward(seed);
    far.translation() = Eigen::Vector3d(5000.0, 0.0, 0.0);
    targets.push_back(far);

    // The wrist point (0, 0, 1033) at q = 0 asked to sit on the shoulder (0, 0, 333): u = 0 for
    // the seed's q7 (the Panda cannot fold that far: 66 mm at least).
    {
        Pose e7 = Pose::Identity();
        e7.linear() = Eigen::AngleAxisd(seed[6], chain.axes[6]).toRotationMatrix();
        e7.translation() = chain.points[6] - e7.linear() * chain.points[6];
        Pose g = Pose::Identity();
        g.translation() = Eigen::Vector3d(0.0, 0.0, 333.0 - 1033.0);
        targets.push_back(g * e7 * chain.home);
    }

    // Singular configurations within the limits: axis 3 on axis 1 (q2 = 0),
    // the wrist stretched (q6 = 0), both.
    const double lo4 = arm->group.lo[3];
    Eigen::VectorXd aligned(7);
    aligned << 0.3, 0.0, 0.4, -1.5, 0.2, 1.0, 0.5;
    Eigen::VectorXd stretched(7);
    stretched << 0.3, 0.7, -0.4, -1.5, 0.2, 0.0, 0.5;
    Eigen::VectorXd both(7);
    both << 0.0, 0.0, 0.0, lo4, 0.0, 0.0, 0.0;
    std::vector<Eigen::VectorXd> singular{aligned, stretched, both};
    for (const Eigen::VectorXd& q : singular)
        targets.push_back(arm->forward(q));

    for (std::size_t i = 0; i < targets.size(); ++i)
    {
        for (const Eigen::VectorXd& start : {seed, i >= 2 ? singular[i - 2] : seed})
        {
            const simox::ik::IkResult result = solver.solve(arm->problem(targets[i], start));
            EXPECT_FALSE(result.message.empty());
            EXPECT_TRUE(result.q.size() == 0 || result.q.allFinite()) << "target " << i;
            if (result.success)
            {
                const Pose reached = arm->forward(result.q);
                EXPECT_LT(positionError(reached, targets[i]), 0.1) << "target " << i;
                EXPECT_LT(orientationError(reached, targets[i]), 1e-3) << "target " << i;
                EXPECT_TRUE(withinLimits(*arm, result.q)) << "target " << i;
            }
        }
    }
    // Out of reach fails cleanly; the singular poses are reachable from their own seeds.
    EXPECT_FALSE(solver.solve(arm->problem(targets[0], seed)).success);
    EXPECT_FALSE(solver.solve(arm->problem(targets[1], seed)).success);
    for (std::size_t i = 0; i < singular.size(); ++i)
    {
        const simox::ik::IkResult result = solver.solve(arm->problem(targets[i + 2], singular[i]));
        EXPECT_TRUE(result.success) << "singular " << i << ": " << result.message;
    }
}
