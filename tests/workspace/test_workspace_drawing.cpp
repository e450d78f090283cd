// Drawing workspace maps (simox/visualization/workspace_drawing.hpp) against hand-counted
// geometry: a 3x3x3 grid of 100 mm cells, the hull faces of single and touching voxels, the
// colours by value, the minimum entry, a cut layer, and a base-placement grid's heat map.
#include <simox/core/exception.hpp>
#include <simox/visualization/workspace_drawing.hpp>

#include <gtest/gtest.h>

using namespace simox;
using namespace simox::workspace;
using namespace simox::visualization;

namespace
{

/// x, y, z in [0, 290] mm at 100 mm: floor(290 / 100) + 1 = 3 cells of 290 / 3 mm each; one
/// orientation cell.
WorkspaceMap smallMap()
{
    const WorkspaceGridSpec spec =
        WorkspaceGridSpec::make(100.0f, 10.0f, {0, 0, 0, 0, 0, 0}, {290, 290, 290, 1, 1, 1});
    EXPECT_EQ(spec.numVoxels[0], 3);
    EXPECT_EQ(spec.orientationBlockSize(), 1u);
    return WorkspaceMap(spec);
}

bool sameColor(const geometry::Color& a, const geometry::Color& b)
{
    return std::abs(a.r - b.r) < 1e-6f && std::abs(a.g - b.g) < 1e-6f && std::abs(a.b - b.b) < 1e-6f;
}

} // namespace

TEST(WorkspaceDrawing, HeatColorsAtTheStops)
{
    EXPECT_TRUE(sameColor(heatColor(0.0), {0, 0, 1, 1}));
    EXPECT_TRUE(sameColor(heatColor(0.25), {0, 1, 1, 1}));
    EXPECT_TRUE(sameColor(heatColor(0.5), {0, 1, 0, 1}));
    EXPECT_TRUE(sameColor(heatColor(0.625), {0.5f, 1, 0, 1}));
    EXPECT_TRUE(sameColor(heatColor(1.0), {1, 0, 0, 1}));
    EXPECT_TRUE(sameColor(heatColor(7.0), {1, 0, 0, 1}));
}

TEST(WorkspaceDrawing, VoxelsAreTheHullColouredByValue)
{
    WorkspaceMap map = smallMap();
    map.set({0, 0, 0, 0, 0, 0}, 10);
    map.set({2, 2, 2, 0, 0, 0}, 5);
    DrawList list;
    Pose base = Pose::Identity();
    base.translation() = Eigen::Vector3d(1000, 0, 0);
    const WorkspaceDrawing d = addReachabilityVoxels(list, map, base);
    EXPECT_EQ(d.cells, 2u);
    EXPECT_EQ(d.maxValue, 10u);
    EXPECT_EQ(d.triangles, 2u * 6u * 2u); // two lone cubes: 6 faces of 2 triangles
    ASSERT_EQ(list.meshes.size(), 1u);
    const geometry::TriMesh& mesh = *list.meshes[0].mesh;
    ASSERT_EQ(mesh.triangleMaterial.size(), mesh.triangles.size());
    // Value 10 is red (level 15 of 16), 5 is level round(15 * 0.5) = 8.
    EXPECT_TRUE(sameColor(mesh.materials[mesh.triangleMaterial.front()].diffuse, {1, 0, 0, 1}));
    EXPECT_TRUE(sameColor(mesh.materials[mesh.triangleMaterial.back()].diffuse, heatColor(8.0 / 15.0)));
    // The cubes fill their cells, (0..96.7)^3 and (193.3..290)^3, moved 1000 mm along x.
    const Eigen::AlignedBox3d box = bounds(list);
    EXPECT_NEAR(box.min().x(), 1000.0, 1e-3);
    EXPECT_NEAR(box.min().z(), 0.0, 1e-3);
    EXPECT_NEAR(box.max().x(), 1290.0, 1e-3);
    EXPECT_NEAR(box.max().y(), 290.0, 1e-3);
    // Every normal points away from its cube's centre.
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    {
        const Eigen::Vector3f p = mesh.vertices[mesh.triangles[t][0]];
        const Eigen::Vector3f centre = p.x() < 150 ? Eigen::Vector3f(290.0f / 6, 290.0f / 6, 290.0f / 6)
                                                   : Eigen::Vector3f(290.0f * 5 / 6, 290.0f * 5 / 6, 290.0f * 5 / 6);
        EXPECT_GT(mesh.normals[t].dot(p - centre), 0.0f);
        // and the winding agrees with it.
        const Eigen::Vector3f a = mesh.vertices[mesh.triangles[t][1]] - p, b = mesh.vertices[mesh.triangles[t][2]] - p;
        EXPECT_GT(a.cross(b).dot(mesh.normals[t]), 0.0f);
    }

    // Touching cubes share no face: 10 faces.
    map.set({1, 0, 0, 0, 0, 0}, 10);
    map.set({2, 2, 2, 0, 0, 0}, 0);
    DrawList touching;
    EXPECT_EQ(addReachabilityVoxels(touching, map, Pose::Identity()).triangles, 10u * 2u);

    // A minimum entry above 10 leaves nothing, and adds no item.
    WorkspaceStyle strict;
    strict.minEntry = 11;
    DrawList none;
    EXPECT_EQ(addReachabilityVoxels(none, map, Pose::Identity(), strict).cells, 0u);
    EXPECT_TRUE(none.empty());
    strict.minEntry = 0;
    EXPECT_THROW(addReachabilityVoxels(none, map, Pose::Identity(), strict), Exception);
}

TEST(WorkspaceDrawing, PositionValuesSumTheOrientations)
{
    const WorkspaceGridSpec spec =
        WorkspaceGridSpec::make(100.0f, 0.5f, {0, 0, 0, 0, 0, 0}, {290, 290, 290, 0.9f, 0.9f, 0.9f});
    ASSERT_EQ(spec.orientationBlockSize(), 8u);
    WorkspaceMap map(spec);
    map.set({1, 1, 1, 0, 0, 0}, 3);
    map.set({1, 1, 1, 1, 1, 1}, 4);
    map.set({1, 1, 1, 0, 1, 0}, 1);
    const std::vector<std::uint64_t> all = positionValues(map);
    EXPECT_EQ(all[spec.xyzIndex({1, 1, 1, 0, 0, 0})], 8u);
    EXPECT_EQ(positionValues(map, 2)[spec.xyzIndex({1, 1, 1, 0, 0, 0})], 7u);
    EXPECT_EQ(positionValues(map, 4)[spec.xyzIndex({1, 1, 1, 0, 0, 0})], 4u);
    EXPECT_EQ(all[spec.xyzIndex({0, 1, 1, 0, 0, 0})], 0u);
}

TEST(WorkspaceDrawing, CutIsOneLayerOfTwoSidedSquares)
{
    WorkspaceMap map = smallMap();
    map.set({0, 0, 1, 0, 0, 0}, 4);
    map.set({2, 1, 1, 0, 0, 0}, 8);
    map.set({2, 1, 2, 0, 0, 0}, 200); // another layer: not in the cut, not in its colour scale
    DrawList list;
    const WorkspaceDrawing d = addReachabilityCut(list, map, Pose::Identity(), 2, 150.0);
    EXPECT_EQ(d.cells, 2u);
    EXPECT_EQ(d.maxValue, 8u);
    EXPECT_EQ(d.triangles, 2u * 4u);
    const Eigen::AlignedBox3d box = bounds(list);
    EXPECT_NEAR(box.min().z(), 150.0, 1e-3);
    EXPECT_NEAR(box.max().z(), 150.0, 1e-3);
    EXPECT_NEAR(box.max().x(), 290.0, 1e-3);
    // The upper bound itself is in the last layer; outside the bounds is refused with them.
    DrawList top;
    EXPECT_EQ(addReachabilityCut(top, map, Pose::Identity(), 2, 290.0).cells, 1u);
    try
    {
        addReachabilityCut(top, map, Pose::Identity(), 2, 400.0);
        FAIL() << "expected an exception";
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("outside the map's bounds [0, 290]"), std::string::npos) << e.what();
    }
    EXPECT_THROW(addReachabilityCut(top, map, Pose::Identity(), 3, 0.0), Exception);
}

TEST(WorkspaceDrawing, BasePlacementGridAsHeatMap)
{
    WorkspaceGrid grid(0, 100, 0, 100, 50); // 3 x 3 cells
    grid.setCellEntry(0, 0, 2);
    grid.setCellEntry(2, 1, 4);
    DrawList list;
    const WorkspaceDrawing d = addWorkspaceGridHeatMap(list, grid, 5.0);
    EXPECT_EQ(d.cells, 2u);
    EXPECT_EQ(d.maxValue, 4u);
    ASSERT_EQ(list.meshes.size(), 1u);
    const Eigen::AlignedBox3d box = bounds(list);
    EXPECT_NEAR(box.min().x(), 0.0, 1e-6);
    EXPECT_NEAR(box.max().x(), 150.0, 1e-6); // cell 2 spans 100..150
    EXPECT_NEAR(box.max().y(), 100.0, 1e-6);
    EXPECT_NEAR(box.min().z(), 5.0, 1e-6);
    const geometry::TriMesh& mesh = *list.meshes[0].mesh;
    EXPECT_TRUE(sameColor(mesh.materials[mesh.triangleMaterial.back()].diffuse, {1, 0, 0, 1}));
    EXPECT_TRUE(sameColor(mesh.materials[mesh.triangleMaterial.front()].diffuse, heatColor(8.0 / 15.0)));
    WorkspaceStyle style;
    style.minEntry = 3;
    DrawList strong;
    EXPECT_EQ(addWorkspaceGridHeatMap(strong, grid, 0.0, style).cells, 1u);
}
