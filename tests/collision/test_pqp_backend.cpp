#include "collision_test_support.hpp"

#include <gtest/gtest.h>

#include <simox/core/exception.hpp>
#include <random>
#include <simox/collision/brute_force.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/collision/triangle_tests.hpp>
#include <simox/geometry/primitives.hpp>

using namespace simox;
using namespace simox::collision;

namespace
{

Eigen::Isometry3d randomPose(std::mt19937& rng, double range)
{
    std::uniform_real_distribution<double> u(-range, range);
    std::normal_distribution<double> n(0.0, 1.0);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() =
        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    return pose;
}

/// Distance from a world point to the mesh's surface at `pose`.
double distanceToSurface(const Eigen::Vector3d& point, const geometry::TriMesh& mesh,
                         const Eigen::Isometry3d& pose)
{
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : mesh.triangles)
    {
        const Eigen::Vector3d v[3] = {pose * mesh.vertices[t[0]].cast<double>(),
                                      pose * mesh.vertices[t[1]].cast<double>(),
                                      pose * mesh.vertices[t[2]].cast<double>()};
        best = std::min(best, (closestPointOnTriangle(point, v) - point).norm());
    }
    return best;
}

struct Case
{
    std::string name;
    geometry::TriMesh a;
    geometry::TriMesh b;
    double range;
};

std::vector<Case> smallCases()
{
    geometry::TessellationOptions coarse;
    coarse.slices = 12;
    coarse.stacks = 8;
    std::vector<Case> cases;
    cases.push_back({"sphere-box", geometry::tessellate(geometry::Sphere{20.0f}, coarse),
                     geometry::tessellate(geometry::Box{30.0f, 10.0f, 50.0f}), 45.0});
    cases.push_back({"cylinder-sphere",
                     geometry::tessellate(geometry::Cylinder{8.0f, 60.0f}, coarse),
                     geometry::tessellate(geometry::Sphere{15.0f}, coarse), 40.0});
    return cases;
}

/// A 300-triangle patch of the bench mesh ../shared/bench/meshes/Piggy6.stl: open, irregular, real.
Case piggyPatchCase()
{
    geometry::TriMesh piggy = test::loadBenchMesh();
    geometry::TriMesh patch;
    patch.vertices = piggy.vertices;
    patch.triangles.assign(piggy.triangles.begin(), piggy.triangles.begin() + 300);
    const Eigen::Vector3f centre = patch.vertices[patch.triangles[0][0]];
    for (Eigen::Vector3f& v : patch.vertices)
        v -= centre;
    return {"piggy-patch", patch, patch, 30.0};
}

/// Random poses (one generator seeded 11 over all cases, in order): PQP's collide and distance
/// against the brute-force reference.
void expectAgreesWithBruteForce(const std::vector<Case>& cases)
{
    const auto backend = std::make_shared<PqpBackend>();
    std::mt19937 rng(11);
    for (const Case& c : cases)
    {
        const auto ma = backend->createModel(c.a);
        const auto mb = backend->createModel(c.b);
        int collisions = 0;
        const int trials = c.name == "piggy-patch" ? 60 : 150;
        for (int i = 0; i < trials; ++i)
        {
            const Eigen::Isometry3d pa = randomPose(rng, 5.0);
            const Eigen::Isometry3d pb = randomPose(rng, c.range);
            const DistanceResult reference = bruteForceDistance(c.a, pa, c.b, pb);
            const bool referenceHit = bruteForceCollide(c.a, pa, c.b, pb);
            const bool hit = backend->collide(*ma, pa, *mb, pb, {}).collision;
            const DistanceResult d = backend->distance(*ma, pa, *mb, pb, {});
            collisions += referenceHit ? 1 : 0;
            ASSERT_EQ(hit, referenceHit) << c.name << " pose " << i;
            ASSERT_NEAR(d.distance, reference.distance, 1e-9) << c.name << " pose " << i;
            EXPECT_NEAR((d.pointOnA - d.pointOnB).norm(), d.distance, 1e-9);
            EXPECT_LT(distanceToSurface(d.pointOnA, c.a, pa), 1e-6) << c.name << " pose " << i;
            EXPECT_LT(distanceToSurface(d.pointOnB, c.b, pb), 1e-6) << c.name << " pose " << i;
        }
        EXPECT_GT(collisions, trials / 10) << c.name;
        EXPECT_LT(collisions, trials - trials / 10) << c.name;
    }
}

} // namespace

TEST(PqpBackend, AgreesWithBruteForceOnSmallMeshes) { expectAgreesWithBruteForce(smallCases()); }

TEST(PqpBackend, AgreesWithBruteForceOnAPatchOfPiggy6)
{
    SIMOX_REQUIRE_SHARED("bench/meshes/Piggy6.stl");
    // The small cases first, so that the patch sees the poses it always saw.
    std::vector<Case> cases = smallCases();
    cases.push_back(piggyPatchCase());
    expectAgreesWithBruteForce(cases);
}

TEST(PqpBackend, SecurityMarginMeansDistanceAtMostTheMargin)
{
    const auto backend = std::make_shared<PqpBackend>();
    const geometry::TriMesh box = geometry::tessellate(geometry::Box{10.0f, 10.0f, 10.0f});
    const auto model = backend->createModel(box);
    Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
    far.translation() = Eigen::Vector3d(13.0, 0.0, 0.0); // faces 3 mm apart
    CollisionRequest request;
    EXPECT_FALSE(
        backend->collide(*model, Eigen::Isometry3d::Identity(), *model, far, request).collision);
    request.securityMargin = 2.9;
    EXPECT_FALSE(
        backend->collide(*model, Eigen::Isometry3d::Identity(), *model, far, request).collision);
    request.securityMargin = 3.1;
    EXPECT_TRUE(
        backend->collide(*model, Eigen::Isometry3d::Identity(), *model, far, request).collision);
    EXPECT_NEAR(backend->distance(*model, Eigen::Isometry3d::Identity(), *model, far, {}).distance,
                3.0, 1e-9);
}

TEST(PqpBackend, AllContactsAreIntersectingTrianglePairs)
{
    const auto backend = std::make_shared<PqpBackend>();
    const geometry::TriMesh box = geometry::tessellate(geometry::Box{10.0f, 10.0f, 10.0f});
    const auto model = backend->createModel(box);
    Eigen::Isometry3d shifted = Eigen::Isometry3d::Identity();
    shifted.translation() = Eigen::Vector3d(5.0, 3.0, 2.0);
    CollisionRequest first;
    first.computeContacts = true;
    const CollisionResult one =
        backend->collide(*model, Eigen::Isometry3d::Identity(), *model, shifted, first);
    ASSERT_TRUE(one.collision);
    EXPECT_EQ(one.contacts.size(), 1u);
    CollisionRequest all = first;
    all.maxContacts = 1000;
    const CollisionResult many =
        backend->collide(*model, Eigen::Isometry3d::Identity(), *model, shifted, all);
    // Count intersecting triangle pairs directly.
    std::size_t pairs = 0;
    for (const auto& ta : box.triangles)
        for (const auto& tb : box.triangles)
        {
            const Eigen::Vector3d a[3] = {box.vertices[ta[0]].cast<double>(),
                                          box.vertices[ta[1]].cast<double>(),
                                          box.vertices[ta[2]].cast<double>()};
            const Eigen::Vector3d b[3] = {shifted * box.vertices[tb[0]].cast<double>(),
                                          shifted * box.vertices[tb[1]].cast<double>(),
                                          shifted * box.vertices[tb[2]].cast<double>()};
            pairs += trianglesIntersect(a, b) ? 1 : 0;
        }
    EXPECT_EQ(many.contacts.size(), pairs);
    for (const Contact& contact : many.contacts)
    {
        // Each contact lies on both boxes' surfaces.
        EXPECT_LT(distanceToSurface(contact.position, box, Eigen::Isometry3d::Identity()), 1e-6);
        EXPECT_LT(distanceToSurface(contact.position, box, shifted), 1e-6);
    }
}

TEST(PqpBackend, NodeDistanceBoundIsExactForParallelTriangles)
{
    // One triangle per model: the root is a flat box in the triangle's plane. The copy 3 mm
    // above it, shifted sideways within the plane, is 3 mm away, which the gap along the
    // normal axis says exactly.
    const auto backend = std::make_shared<PqpBackend>();
    geometry::TriMesh triangle;
    triangle.vertices = {{0.0f, 0.0f, 0.0f}, {10.0f, 0.0f, 0.0f}, {0.0f, 20.0f, 0.0f}};
    triangle.triangles = {{0, 1, 2}};
    const auto model = backend->createModel(triangle);
    Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
    above.translation() = Eigen::Vector3d(2.0, 1.0, 3.0);
    const pqp::NodeBoundCheck check = pqp::checkNodeDistanceLowerBound(*model, 0, *model, 0, above);
    EXPECT_NEAR(check.exact, 3.0, 1e-9);
    EXPECT_NEAR(check.lowerBound, 3.0, 1e-6);
    EXPECT_THROW(
        pqp::checkNodeDistanceLowerBound(*model, pqp::treeNodeCount(*model), *model, 0, above),
        simox::Exception);
}

TEST(PqpBackend, RootBoxOfABoxMeshIsTheBoxItself)
{
    // The box axes come from the triangles' area-weighted covariance, so the twelve triangles
    // of a 30 x 10 x 50 box give its own axes (the covariance of the vertex list, where corners
    // are repeated unevenly, tilted them and left 0 here). Two such boxes 33 mm apart along x
    // have facing faces 3 mm apart, and the roots' bound says exactly that.
    const auto backend = std::make_shared<PqpBackend>();
    const auto model =
        backend->createModel(geometry::tessellate(geometry::Box{30.0f, 10.0f, 50.0f}));
    Eigen::Isometry3d beside = Eigen::Isometry3d::Identity();
    beside.translation() = Eigen::Vector3d(33.0, 0.0, 0.0);
    const pqp::NodeBoundCheck check =
        pqp::checkNodeDistanceLowerBound(*model, 0, *model, 0, beside);
    EXPECT_NEAR(check.exact, 3.0, 1e-9);
    EXPECT_NEAR(check.lowerBound, 3.0, 1e-6);
}

TEST(PqpBackend, NodeDistanceBoundNeverExceedsTheDistanceOfTheNodesTriangles)
{
    // The search prunes a node pair when this bound reaches the best distance so far: a bound
    // above the true distance would lose the answer. Random node pairs of real trees at random
    // poses, against the brute-force distance of the triangles below both nodes.
    const auto backend = std::make_shared<PqpBackend>();
    std::mt19937 rng(5);
    for (const Case& c : smallCases())
    {
        const auto ma = backend->createModel(c.a);
        const auto mb = backend->createModel(c.b);
        std::uniform_int_distribution<std::size_t> nodeA(0, pqp::treeNodeCount(*ma) - 1);
        std::uniform_int_distribution<std::size_t> nodeB(0, pqp::treeNodeCount(*mb) - 1);
        int separated = 0;
        double boundShare = 0.0;
        for (int i = 0; i < 400; ++i)
        {
            const Eigen::Isometry3d bInA = randomPose(rng, c.range);
            // A quarter of the pairs are the roots, whose triangle sets are the whole meshes.
            const std::size_t x = i % 4 == 0 ? 0 : nodeA(rng);
            const std::size_t y = i % 4 == 0 ? 0 : nodeB(rng);
            const pqp::NodeBoundCheck check =
                pqp::checkNodeDistanceLowerBound(*ma, x, *mb, y, bInA);
            ASSERT_GE(check.lowerBound, 0.0) << c.name << " pair " << i;
            ASSERT_LE(check.lowerBound, check.exact + 1e-9 * (1.0 + check.exact))
                << c.name << " pair " << i << " nodes " << x << ", " << y;
            if (check.exact > 1.0)
            {
                ++separated;
                boundShare += check.lowerBound / check.exact;
            }
        }
        // Not a bound that is trivially 0: on separated pairs it recovers most of the distance
        // (0.70-0.80 of it on average with these seeds).
        ASSERT_GT(separated, 100) << c.name;
        EXPECT_GT(boundShare / separated, 0.6) << c.name;
    }
}
