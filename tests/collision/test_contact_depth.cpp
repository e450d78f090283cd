// pqp's per-contact penetration depth against FCL's exact box-box contacts, on boxes whose
// overlap is known by construction.

#include "collision_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace simox::collision;

namespace
{

double deepest(const CollisionResult& result)
{
    double depth = 0.0;
    for (const Contact& c : result.contacts)
        depth = std::max(depth, c.penetrationDepth);
    return depth;
}

} // namespace

TEST(ContactDepth, PqpEstimateEqualsFclOnOverlappingBoxes)
{
    simox::test::Backends found;
    SIMOX_REQUIRE_PLUGIN(found.registry, CollisionBackend::kPluginKind, "fcl", "the reference depth");
    const auto fcl = found.registry.create<CollisionBackend>("fcl");
    const auto pqp = std::make_shared<PqpBackend>();
    const std::vector<simox::geometry::PlacedPrimitive> big{{simox::geometry::Box{100, 100, 100}}};

    struct Case
    {
        const char* what;
        float size; // edge of the second cube
        Eigen::Isometry3d pose;
        double depth; // by construction
    };
    auto pose = [](double x, double y, double z, double yawDeg)
    {
        Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
        p.linear() = Eigen::AngleAxisd(yawDeg * M_PI / 180.0, Eigen::Vector3d::UnitZ()).matrix();
        p.translation() = Eigen::Vector3d(x, y, z);
        return p;
    };
    const double halfDiagonal = 40.0 * std::sqrt(2.0);
    const std::vector<Case> cases{
        // An 80 cube 2 mm into the +x face (its face at x = 48).
        {"face into face", 80.0f, pose(88.0, 5.0, 0.0, 0.0), 2.0},
        // Turned 45 degrees about z: its vertical edge 3 mm into the +x face.
        {"edge into face", 80.0f, pose(50.0 + halfDiagonal - 3.0, 0.0, 0.0, 45.0), 3.0},
        // A 60 cube turned 30 degrees, resting 5 mm deep in the top face.
        {"turned, from above", 60.0f, pose(4.0, -3.0, 50.0 + 30.0 - 5.0, 30.0), 5.0},
    };
    for (const Case& c : cases)
    {
        SCOPED_TRACE(c.what);
        const std::vector<simox::geometry::PlacedPrimitive> small{
            {simox::geometry::Box{c.size, c.size, c.size}}};
        CollisionRequest request;
        request.computeContacts = true;
        request.maxContacts = 1000;
        const auto pqpA = pqp->createModel(big), pqpB = pqp->createModel(small);
        const auto fclA = fcl->createModel(big), fclB = fcl->createModel(small);
        const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
        const CollisionResult fromPqp = pqp->collide(*pqpA, identity, *pqpB, c.pose, request);
        const CollisionResult fromFcl = fcl->collide(*fclA, identity, *fclB, c.pose, request);
        ASSERT_TRUE(fromPqp.collision);
        ASSERT_TRUE(fromFcl.collision);
        ASSERT_FALSE(fromPqp.contacts.empty());
        EXPECT_NEAR(deepest(fromFcl), c.depth, 1e-6);
        EXPECT_NEAR(deepest(fromPqp), deepest(fromFcl), 1e-3);
        for (const Contact& contact : fromPqp.contacts)
        {
            EXPECT_GE(contact.penetrationDepth, 0.0);
            EXPECT_LE(contact.penetrationDepth, c.depth + 1e-6);
            EXPECT_NEAR(contact.normal.norm(), 1.0, 1e-9);
            // The deepest contacts push along the overlap's direction (A -> B).
            if (contact.penetrationDepth > c.depth - 1e-6)
            {
                const Eigen::Vector3d expected = c.pose.translation().normalized();
                EXPECT_GT(contact.normal.dot(expected), 0.5);
            }
        }
    }
}
