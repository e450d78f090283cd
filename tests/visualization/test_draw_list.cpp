#include <simox/geometry/primitives.hpp>
#include <simox/visualization/draw_list.hpp>

#include <gtest/gtest.h>

using namespace simox::visualization;

TEST(DrawList, BoundsCoverTransformedMeshesFramesPointsAndLines)
{
    auto cube = std::make_shared<simox::geometry::TriMesh>();
    cube->vertices = {{-1, -1, -1}, {1, 1, 1}};
    cube->triangles = {{0, 1, 0}};
    DrawList list;
    EXPECT_TRUE(list.empty());
    EXPECT_TRUE(bounds(list).isEmpty());

    MeshItem mesh;
    mesh.mesh = cube;
    mesh.pose = Eigen::Translation3d(100, 0, 0) * Eigen::Isometry3d::Identity();
    list.meshes.push_back(mesh);
    FrameItem frame;
    frame.pose.translation() = Eigen::Vector3d(0, 0, 50);
    frame.length = 20; // tips at (20,0,50), (0,20,50), (0,0,70)
    list.frames.push_back(frame);
    PointItem point;
    point.position = Eigen::Vector3d(0, -40, 0);
    point.radius = 5;
    list.points.push_back(point);
    LineItem line;
    line.points = {Eigen::Vector3d(-30, 0, 0), Eigen::Vector3d(0, 0, 0)};
    list.lines.push_back(line);

    const Eigen::AlignedBox3d box = bounds(list);
    EXPECT_DOUBLE_EQ(box.min().x(), -30.0);
    EXPECT_DOUBLE_EQ(box.max().x(), 101.0);
    EXPECT_DOUBLE_EQ(box.min().y(), -45.0);
    EXPECT_DOUBLE_EQ(box.max().y(), 20.0);
    EXPECT_DOUBLE_EQ(box.min().z(), -5.0);
    EXPECT_DOUBLE_EQ(box.max().z(), 70.0);

    DrawList doubled = list;
    doubled.append(list);
    EXPECT_EQ(doubled.meshes.size(), 2u);
    EXPECT_EQ(doubled.frames.size(), 2u);
    EXPECT_EQ(doubled.points.size(), 2u);
    EXPECT_EQ(doubled.lines.size(), 2u);
    EXPECT_EQ(doubled.meshes[1].mesh, cube) << "append shares meshes, it does not copy them";
}
