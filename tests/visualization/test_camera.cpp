#include <simox/core/exception.hpp>
#include <simox/visualization/camera.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace simox::visualization;

TEST(Camera, LookAtPutsTheCenterInTheMiddleAndUpAtTheTop)
{
    const Camera camera = lookAt({1000, 0, 0}, {0, 0, 0}, Eigen::Vector3d::UnitZ());
    EXPECT_TRUE(camera.viewDirection().isApprox(Eigen::Vector3d(-1, 0, 0)));
    EXPECT_TRUE(camera.up().isApprox(Eigen::Vector3d::UnitZ()));
    Eigen::Vector2d pixel;
    ASSERT_TRUE(project(camera, 640, 480, Eigen::Vector3d::Zero(), pixel));
    EXPECT_NEAR(pixel.x(), 320.0, 1e-9);
    EXPECT_NEAR(pixel.y(), 240.0, 1e-9);
    // A point above the center appears above the middle (smaller y); +y world is to the right
    // when looking along -x with z up.
    ASSERT_TRUE(project(camera, 640, 480, Eigen::Vector3d(0, 0, 100), pixel));
    EXPECT_LT(pixel.y(), 240.0);
    ASSERT_TRUE(project(camera, 640, 480, Eigen::Vector3d(0, 100, 0), pixel));
    EXPECT_GT(pixel.x(), 320.0);
    // Hand-computed: focal = 240 / tan(22.5 deg); 100 mm at 1000 mm depth.
    const double focal = 240.0 / std::tan(22.5 * M_PI / 180.0);
    EXPECT_NEAR(pixel.x(), 320.0 + focal * 0.1, 1e-9);
    EXPECT_FALSE(project(camera, 640, 480, Eigen::Vector3d(2000, 0, 0), pixel)) << "behind the camera";
}

TEST(Camera, LookAtAlongUpStillGivesAnOrthonormalFrame)
{
    const Camera camera = lookAt({0, 0, 1000}, {0, 0, 0}, Eigen::Vector3d::UnitZ());
    const Eigen::Matrix3d r = camera.pose.linear();
    EXPECT_TRUE((r.transpose() * r).isIdentity(1e-12));
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(camera.viewDirection().isApprox(-Eigen::Vector3d::UnitZ()));
}

TEST(Camera, LookAtRefusesCoincidentOrNonFinitePoints)
{
    EXPECT_THROW(lookAt({1, 2, 3}, {1, 2, 3}), simox::Exception);
    EXPECT_THROW(lookAt({NAN, 0, 0}, {0, 0, 0}), simox::Exception);
}

TEST(Camera, FrameBoxSeesEveryCornerInsideTheImage)
{
    const Eigen::AlignedBox3d box(Eigen::Vector3d(-300, -100, 0), Eigen::Vector3d(500, 200, 1500));
    for (double aspect : {0.5, 1.0, 16.0 / 9.0})
    {
        const int height = 400, width = static_cast<int>(height * aspect);
        const Camera camera = frameBox(box, aspect);
        for (int corner = 0; corner < 8; ++corner)
        {
            const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
            Eigen::Vector2d pixel;
            ASSERT_TRUE(project(camera, width, height, p, pixel));
            EXPECT_GE(pixel.x(), 0.0) << "aspect " << aspect;
            EXPECT_LE(pixel.x(), width) << "aspect " << aspect;
            EXPECT_GE(pixel.y(), 0.0) << "aspect " << aspect;
            EXPECT_LE(pixel.y(), height) << "aspect " << aspect;
            const double depth = (camera.pose.inverse() * p).z();
            EXPECT_GT(depth, camera.nearPlane);
            EXPECT_LT(depth, camera.farPlane);
        }
    }
}
