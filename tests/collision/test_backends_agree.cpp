// All backends against each other, against FCL's recorded answers and on their witness points,
// on the bench problem (Piggy6 against itself, 10,000 poses).

#include "collision_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <simox/collision/triangle_tests.hpp>

using namespace simox;
using namespace simox::collision;

namespace
{

constexpr double kTouching = 1e-3; // mm: closer than this the boolean may go either way

double tolerance(double distance)
{
    return std::max(1e-3, 1e-4 * distance);
}

double distanceToSurface(const Eigen::Vector3d& point, const geometry::TriMesh& mesh,
                         const Eigen::Isometry3d& pose)
{
    const Eigen::Vector3d local = pose.inverse() * point;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles)
    {
        const Eigen::Vector3d v[3] = {mesh.vertices[t[0]].cast<double>(),
                                      mesh.vertices[t[1]].cast<double>(),
                                      mesh.vertices[t[2]].cast<double>()};
        best = std::min(best, (closestPointOnTriangle(local, v) - local).norm());
    }
    return best;
}

class BenchProblem : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        SIMOX_REQUIRE_SHARED("bench/meshes/Piggy6.stl");
        SIMOX_REQUIRE_SHARED("bench/collision/poses.csv");
        SIMOX_REQUIRE_SHARED("bench/collision/expected_fcl.csv");
        mesh = test::loadBenchMesh();
        poses = test::readPoses(test::sharedPath("bench/collision/poses.csv"));
        expected = test::readExpected(test::sharedPath("bench/collision/expected_fcl.csv"));
        ASSERT_EQ(mesh.triangles.size(), 11180u);
        ASSERT_EQ(poses.size(), 10000u);
        ASSERT_EQ(expected.size(), poses.size());
        pqpModel = pqp.createModel(mesh);
    }

    /// pqp's distance, the reference that decides whether a disagreement is a near touch.
    double pqpDistance(std::size_t i) const
    {
        return pqp.distance(*pqpModel, Eigen::Isometry3d::Identity(), *pqpModel, poses[i], {})
            .distance;
    }

    geometry::TriMesh mesh;
    std::vector<Eigen::Isometry3d> poses;
    std::vector<test::ExpectedAnswer> expected;
    PqpBackend pqp;
    std::shared_ptr<const CollisionModel> pqpModel;
};

} // namespace

TEST_F(BenchProblem, MeshMatchesTheProblemDescription)
{
    const geometry::AxisAlignedBox box = geometry::computeAABB(mesh);
    EXPECT_NEAR(box.min.x(), -48.8410, 1e-3);
    EXPECT_NEAR(box.max.y(), 74.2633, 1e-3);
    EXPECT_NEAR(box.max.z(), 108.3433, 1e-3);
}

TEST_F(BenchProblem, PqpMatchesFclRecordedAnswers)
{
    int collisions = 0;
    int nearTouchDisagreements = 0;
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        const bool hit =
            pqp.collide(*pqpModel, Eigen::Isometry3d::Identity(), *pqpModel, poses[i], {})
                .collision;
        collisions += hit ? 1 : 0;
        if (hit != expected[i].collide)
        {
            const double d = std::max(pqpDistance(i), expected[i].distance);
            ASSERT_LT(d, kTouching) << "pose " << i << ": pqp " << hit << ", FCL "
                                    << expected[i].collide << ", distance " << d;
            ++nearTouchDisagreements;
        }
    }
    EXPECT_NEAR(collisions, 4892, 5); // problem.json: 48.92 % collide with FCL
    EXPECT_LE(nearTouchDisagreements, 5);
    // Distances on every 10th pose.
    for (std::size_t i = 0; i < poses.size(); i += 10)
    {
        const double d = pqpDistance(i);
        ASSERT_NEAR(d, expected[i].distance, tolerance(expected[i].distance)) << "pose " << i;
    }
}

TEST_F(BenchProblem, EveryBackendAgreesWithPqp)
{
    test::Backends found;
    const auto backends = found.all();
    ASSERT_FALSE(backends.empty());
    constexpr std::size_t kDistanceStride = 50; // distance and witnesses on every 50th pose
    std::vector<double> reference(poses.size(), -1.0);
    for (std::size_t i = 0; i < poses.size(); i += kDistanceStride)
        reference[i] = pqpDistance(i);
    for (const auto& backend : backends)
    {
        SCOPED_TRACE(backend->name());
        const auto start = std::chrono::steady_clock::now();
        const auto model = backend->createModel(mesh);
        int collisions = 0;
        for (std::size_t i = 0; i < poses.size(); ++i)
        {
            const bool hit =
                backend->collide(*model, Eigen::Isometry3d::Identity(), *model, poses[i], {})
                    .collision;
            collisions += hit ? 1 : 0;
            if (hit != expected[i].collide)
            {
                ASSERT_LT(std::max(pqpDistance(i), expected[i].distance), kTouching)
                    << "pose " << i << ": " << backend->name() << " says " << hit;
            }
        }
        EXPECT_NEAR(collisions, 4892, 5);
        for (std::size_t i = 0; i < poses.size(); i += kDistanceStride)
        {
            const DistanceResult d =
                backend->distance(*model, Eigen::Isometry3d::Identity(), *model, poses[i], {});
            ASSERT_NEAR(d.distance, reference[i], tolerance(reference[i])) << "pose " << i;
            EXPECT_NEAR((d.pointOnA - d.pointOnB).norm(), d.distance, tolerance(d.distance))
                << "pose " << i;
            if (i % 500 == 0 && d.distance > 0.0) // any common point is a witness at 0
            {
                EXPECT_LT(distanceToSurface(d.pointOnA, mesh, Eigen::Isometry3d::Identity()), 1e-3)
                    << "pose " << i;
                EXPECT_LT(distanceToSurface(d.pointOnB, mesh, poses[i]), 1e-3) << "pose " << i;
            }
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cout << "[ backend  ] " << backend->name() << ": " << collisions << " collisions, "
                  << seconds << " s\n";
    }
}
