#pragma once
// Comparing the manual's float poses: translation within `mm`, rotation entries within `rad`.

#include <gtest/gtest.h>

#include <Eigen/Core>

namespace simox::test
{

inline void expectPoseNear(const Eigen::Matrix4f& actual, const Eigen::Matrix4f& expected, double mm = 1e-4,
                           double rad = 1e-6)
{
    EXPECT_LE((actual.block<3, 1>(0, 3) - expected.block<3, 1>(0, 3)).cwiseAbs().maxCoeff(), mm)
        << "actual\n"
        << actual << "\nexpected\n"
        << expected;
    EXPECT_LE((actual.block<3, 3>(0, 0) - expected.block<3, 3>(0, 0)).cwiseAbs().maxCoeff(), rad)
        << "actual\n"
        << actual << "\nexpected\n"
        << expected;
}

} // namespace simox::test
