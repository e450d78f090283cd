// The Paden-Kahan subproblems against constructed cases with known answers.
#include <simox/plugins/ik_analytic/subproblems.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace sp = simox::ik::subproblems;

namespace
{
Eigen::Vector3d randomUnit(std::mt19937_64& random)
{
    std::normal_distribution<double> normal;
    return Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
}
Eigen::Vector3d randomVector(std::mt19937_64& random)
{
    std::uniform_real_distribution<double> u(-300.0, 300.0);
    return Eigen::Vector3d(u(random), u(random), u(random));
}
double angleDistance(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }
} // namespace

TEST(Subproblems, RotationAboutIsRightHanded)
{
    const Eigen::Vector3d x = sp::rotationAbout(Eigen::Vector3d::UnitZ(), M_PI / 2) * Eigen::Vector3d::UnitX();
    EXPECT_NEAR((x - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);
}

TEST(Subproblems, RotationOntoRecoversTheAngle)
{
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d k = randomUnit(random), p = randomVector(random);
        const double theta = angle(random);
        const sp::Angles a = sp::rotationOnto(k, p, sp::rotationAbout(k, theta) * p);
        ASSERT_EQ(a.count, 1);
        EXPECT_TRUE(a.exact);
        EXPECT_LT(angleDistance(a.angles[0], theta), 1e-9);
    }
    // A target off the circle: not exact, but the closest angle (q = p rotated 90 deg, lifted).
    const sp::Angles off = sp::rotationOnto(Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 2, 5));
    EXPECT_FALSE(off.exact);
    EXPECT_NEAR(off.angles[0], M_PI / 2, 1e-12);
}

TEST(Subproblems, RotationToPlaneHasBothSolutions)
{
    // h = x, k = z, p = (1, 0, 0): cos(theta) = 0.5 at +-60 degrees.
    const sp::Angles a = sp::rotationToPlane(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0, 0), 0.5);
    ASSERT_EQ(a.count, 2);
    EXPECT_TRUE(a.exact);
    EXPECT_NEAR(std::max(a.angles[0], a.angles[1]), M_PI / 3, 1e-12);
    EXPECT_NEAR(std::min(a.angles[0], a.angles[1]), -M_PI / 3, 1e-12);
    // Out of reach: the closest angle, flagged.
    const sp::Angles far = sp::rotationToPlane(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d(1, 0, 0), 2.0);
    ASSERT_EQ(far.count, 1);
    EXPECT_FALSE(far.exact);
    EXPECT_NEAR(far.angles[0], 0.0, 1e-12);
}

TEST(Subproblems, RotationToPlaneAndDistanceOnRandomCases)
{
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d k = randomUnit(random), h = randomUnit(random), p = randomVector(random);
        const Eigen::Vector3d q = randomVector(random);
        const double theta = angle(random);
        const Eigen::Vector3d rotated = sp::rotationAbout(k, theta) * p;

        const sp::Angles plane = sp::rotationToPlane(h, k, p, h.dot(rotated));
        ASSERT_TRUE(plane.exact);
        double best = 1e9;
        for (int s = 0; s < plane.count; ++s)
        {
            EXPECT_NEAR(h.dot(sp::rotationAbout(k, plane.angles[static_cast<std::size_t>(s)]) * p), h.dot(rotated), 1e-8);
            best = std::min(best, angleDistance(plane.angles[static_cast<std::size_t>(s)], theta));
        }
        EXPECT_LT(best, 1e-6);

        const double d = (rotated - q).norm();
        const sp::Angles dist = sp::rotationToDistance(k, p, q, d);
        ASSERT_TRUE(dist.exact);
        for (int s = 0; s < dist.count; ++s)
        {
            EXPECT_NEAR((sp::rotationAbout(k, dist.angles[static_cast<std::size_t>(s)]) * p - q).norm(), d, 1e-7);
        }
    }
}

TEST(Subproblems, TwoRotationsMeetFindsTheCommonVector)
{
    std::mt19937_64 random(13);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::Vector3d k1 = randomUnit(random), k2 = randomUnit(random), v = randomVector(random);
        const double t1 = angle(random), t2 = angle(random);
        // p1, p2 built so that Rot(k1, t1) p1 = Rot(k2, t2) p2 = v.
        const Eigen::Vector3d p1 = sp::rotationAbout(k1, -t1) * v, p2 = sp::rotationAbout(k2, -t2) * v;
        const sp::AnglePairs pairs = sp::twoRotationsMeet(k1, p1, k2, p2);
        ASSERT_TRUE(pairs.exact);
        ASSERT_GE(pairs.count, 1);
        bool foundOriginal = false;
        for (int s = 0; s < pairs.count; ++s)
        {
            const auto& pr = pairs.pairs[static_cast<std::size_t>(s)];
            EXPECT_NEAR((sp::rotationAbout(k1, pr[0]) * p1 - sp::rotationAbout(k2, pr[1]) * p2).norm(), 0.0, 1e-7);
            foundOriginal |= angleDistance(pr[0], t1) < 1e-6 && angleDistance(pr[1], t2) < 1e-6;
        }
        EXPECT_TRUE(foundOriginal);
    }
    // Parallel axes are not this subproblem.
    EXPECT_EQ(sp::twoRotationsMeet(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitY())
                  .count,
              0);
}
