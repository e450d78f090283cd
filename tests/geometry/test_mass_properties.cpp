#include <simox/geometry/mass_properties.hpp>
#include <simox/geometry/primitives.hpp>

#include <gtest/gtest.h>

using namespace simox::geometry;

TEST(MassProperties, CenterOfMassAtBoundingBoxCenter)
{
    AxisAlignedBox box;
    box.min = {10, 20, 30};
    box.max = {110, 220, 330};
    EXPECT_TRUE(boundingBoxCenter(box.toMesh()).isApprox(Eigen::Vector3f(60, 120, 180)));
    EXPECT_TRUE(boundingBoxCenter(TriMesh{}).isZero());
}

TEST(MassProperties, BoxInertiaInKilogramSquareMetres)
{
    // 2 kg, edges 100 x 200 x 300 mm = 0.1 x 0.2 x 0.3 m:
    // Ixx = 2 (0.04 + 0.09) / 12 = 0.0216667, Iyy = 2 (0.01 + 0.09) / 12 = 0.0166667,
    // Izz = 2 (0.01 + 0.04) / 12 = 0.0083333.
    const TriMesh mesh = tessellate(Box{100, 200, 300});
    const Eigen::Matrix3f inertia = defaultInertia(2.0f, &mesh);
    EXPECT_NEAR(inertia(0, 0), 0.26f / 12.0f, 1e-7f);
    EXPECT_NEAR(inertia(1, 1), 0.20f / 12.0f, 1e-7f);
    EXPECT_NEAR(inertia(2, 2), 0.10f / 12.0f, 1e-7f);
    EXPECT_FLOAT_EQ(inertia(0, 1), 0.0f);
    EXPECT_FLOAT_EQ(inertia(1, 2), 0.0f);
    EXPECT_TRUE(boxInertia(2.0f, computeAABB(mesh)).isApprox(inertia));
}

TEST(MassProperties, FallbacksWithoutMeshOrMass)
{
    EXPECT_TRUE(defaultInertia(0.0f, nullptr).isIdentity());
    const TriMesh mesh = tessellate(Box{1, 1, 1});
    EXPECT_TRUE(defaultInertia(-1.0f, &mesh).isIdentity());
    EXPECT_TRUE(defaultInertia(3.0f, nullptr).isApprox(0.03f * Eigen::Matrix3f::Identity()));
    const TriMesh empty;
    EXPECT_TRUE(defaultInertia(3.0f, &empty).isApprox(0.03f * Eigen::Matrix3f::Identity()));
}
