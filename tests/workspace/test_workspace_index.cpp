// The fast pose -> cell path against its definitions: Hopf coordinates read straight from the
// rotation matrix against the quaternion formulas (psi = atan2(z, w), phi = atan2(y, x), h2 =
// asin |x + iy|) for random rotations and for the degenerate ones (rotations about z, h2 = pi/2),
// and the index rule with precomputed inverses against Simox's division form away from cell
// boundaries, with its two clamps and NaN / infinity outside.
#include <simox/workspace/workspace_map.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace simox;
using namespace simox::workspace;

namespace
{

Eigen::Vector3d hopfByQuaternion(const Eigen::Quaterniond& rotation)
{
    Eigen::Quaterniond q = rotation.normalized();
    if (q.w() < 0)
        q.coeffs() = -q.coeffs();
    const double psi = std::atan2(q.z(), q.w()), phi = std::atan2(q.y(), q.x());
    auto wrap = [](double a) { return a < 0 ? a + 2 * M_PI : a; };
    return {wrap(phi - psi), wrap(phi + psi), std::asin(std::min(1.0, std::hypot(q.x(), q.y())))};
}

double angleGap(double a, double b)
{
    const double d = std::fabs(a - b);
    return std::min(d, 2 * M_PI - d);
}

} // namespace

TEST(WorkspaceIndex, HopfFromTheMatrixEqualsTheQuaternionFormulas)
{
    std::mt19937_64 random(11);
    std::normal_distribution<double> n;
    for (int i = 0; i < 20000; ++i)
    {
        const Eigen::Quaterniond q = Eigen::Quaterniond(n(random), n(random), n(random), n(random)).normalized();
        const Eigen::Vector3d fast = hopfFromRotation(q.toRotationMatrix());
        const Eigen::Vector3d reference = hopfByQuaternion(q);
        EXPECT_LT(angleGap(fast[0], reference[0]), 1e-9) << i;
        EXPECT_LT(angleGap(fast[1], reference[1]), 1e-9) << i;
        EXPECT_NEAR(fast[2], reference[2], 1e-9) << i;
    }
    // Rotations about z (h2 = 0) and half-turns about a horizontal axis (h2 = pi/2) take the
    // quaternion route: Rz(t) is q = (cos t/2, 0, 0, sin t/2), psi = t/2, phi = 0.
    for (double t : {0.3, 1.2, 2.5, -0.7})
    {
        const Eigen::Vector3d h = hopfFromRotation(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix());
        EXPECT_NEAR(h[2], 0.0, 1e-12);
        EXPECT_LT(angleGap(h[1], t / 2), 1e-12) << t;
        EXPECT_LT(angleGap(h[0], -t / 2), 1e-12) << t;
    }
    const Eigen::Vector3d flip = hopfFromRotation(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
    EXPECT_NEAR(flip[2], M_PI / 2, 1e-9);
    EXPECT_LT(math::rotationAngleBetween(rotationFromHopf(flip),
                                         Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix()),
              1e-9);
}

TEST(WorkspaceIndex, PrecomputedInversesGiveSimoxsIndexAwayFromBoundaries)
{
    const WorkspaceGridSpec spec = WorkspaceGridSpec::make(
        37.0f, 0.3f, {-410, -95, 3, 0, 0, 0}, {520, 300, 877, float(2 * M_PI), float(2 * M_PI), float(M_PI / 2)});
    const VoxelIndexer indexer(spec);
    std::mt19937_64 random(5);
    int checked = 0;
    for (int i = 0; i < 200000; ++i)
    {
        Vector6f x{};
        for (std::size_t k = 0; k < 6; ++k)
        {
            const double range = double(spec.maxBounds[k]) - spec.minBounds[k];
            x[k] = float(spec.minBounds[k] + (double(random() >> 11) * 0x1.0p-53 * 1.2 - 0.1) * range);
        }
        // Simox's rule in its division form (workspace_map.hpp), in double to see the boundaries.
        bool inside = true, nearBoundary = false;
        Voxel expected{};
        for (std::size_t k = 0; k < 6; ++k)
        {
            const double p = (double(x[k]) - spec.minBounds[k]) / (double(spec.maxBounds[k]) - spec.minBounds[k]) *
                             spec.numVoxels[k];
            nearBoundary |= std::fabs(p - std::round(p)) < 1e-4 || std::fabs(p + 1.5) < 1e-4 ||
                            std::fabs(p - spec.numVoxels[k] - 0.5) < 1e-4;
            int idx = static_cast<int>(std::floor(p));
            if (p > -1.5 && p < 0)
                idx = 0;
            if (p >= spec.numVoxels[k] && p < spec.numVoxels[k] + 0.5)
                idx = spec.numVoxels[k] - 1;
            inside &= idx >= 0 && idx < spec.numVoxels[k];
            expected[k] = idx;
        }
        if (nearBoundary)
            continue;
        ++checked;
        Voxel v;
        ASSERT_EQ(indexer.voxelOf(x, v), inside) << i;
        Voxel w;
        ASSERT_EQ(spec.voxelOf(x, w), inside) << i;
        if (inside)
        {
            ASSERT_EQ(v, expected) << i;
            ASSERT_EQ(w, expected) << i;
            ASSERT_EQ(indexer.xyzIndex(v), spec.xyzIndex(v));
            ASSERT_EQ(indexer.orientationIndex(v), spec.orientationIndex(v));
        }
    }
    EXPECT_GT(checked, 190000);
    Voxel v;
    for (float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                      -std::numeric_limits<float>::infinity(), 1e30f})
    {
        Vector6f x{0, 0, 100, 1, 1, 1};
        x[1] = bad;
        EXPECT_FALSE(indexer.voxelOf(x, v));
    }
}
