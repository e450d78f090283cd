// toSceneGraph / applyCamera / updateTransforms: the graph's structure and Coin's own view-volume
// projection against simox::visualization::project (no GL needed).

#include <simox/geometry/primitives.hpp>
#include <simox/plugins/coin/coin_runtime.hpp>
#include <simox/plugins/coin/coin_scene_graph.hpp>

#include "render_test_support.hpp"

#include <Inventor/SbViewVolume.h>
#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoDrawStyle.h>
#include <Inventor/nodes/SoIndexedFaceSet.h>
#include <Inventor/nodes/SoLineSet.h>
#include <Inventor/nodes/SoMaterial.h>
#include <Inventor/nodes/SoMaterialBinding.h>
#include <Inventor/nodes/SoPerspectiveCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTransform.h>

#include <gtest/gtest.h>

#include <set>

using namespace simox::visualization;
using simox::test::findAll;
namespace coin = simox::coin;

namespace
{

/// Coin is used from one thread here, but the lock is the rule.
class CoinGraph : public ::testing::Test
{
  protected:
    void SetUp() override { coin::initializeCoin(); }
    void TearDown() override
    {
        if (root != nullptr)
            root->unref();
    }
    void build(const DrawList& list)
    {
        root = coin::toSceneGraph(list);
        root->ref();
    }
    SoSeparator* root = nullptr;
};

/// The first node of `type` below child `item` of the root.
template <class Node> Node* inItem(SoSeparator* root, int item)
{
    const std::vector<SoNode*> found = findAll(root->getChild(item), Node::getClassTypeId());
    return found.empty() ? nullptr : static_cast<Node*>(found.front());
}

Eigen::Isometry3d at(double x, double y, double z, double angleAboutZ = 0.0)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(x, y, z));
    pose.rotate(Eigen::AngleAxisd(angleAboutZ, Eigen::Vector3d::UnitZ()));
    return pose;
}

std::shared_ptr<const simox::geometry::TriMesh> boxMesh(float w, float h, float d)
{
    return std::make_shared<simox::geometry::TriMesh>(
        simox::geometry::tessellate(simox::geometry::Box{w, h, d}));
}

} // namespace

TEST(ConvexHull, AreaOfASquareWithAnInnerPointAndAFlatTriangle)
{
    EXPECT_NEAR(simox::test::convexHullArea({{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}}), 4.0, 1e-12);
    EXPECT_NEAR(simox::test::convexHullArea({{0, 0}, {4, 0}, {0, 3}}), 6.0, 1e-12);
}

TEST_F(CoinGraph, OneChildPerItemAndMeshesShareTheirGeometry)
{
    const auto box = boxMesh(100, 50, 20);
    const auto other = boxMesh(10, 10, 10);
    DrawList list;
    list.meshes.push_back(
        {box, Eigen::Isometry3d::Identity(), std::nullopt, MeshStyle::Shaded, "a"});
    list.meshes.push_back({box, at(200, 0, 0), std::nullopt, MeshStyle::Shaded, "b"});
    list.meshes.push_back(
        {other, Eigen::Isometry3d::Identity(), std::nullopt, MeshStyle::Shaded, "c"});
    list.frames.push_back({});
    list.points.push_back({});
    build(list);

    ASSERT_EQ(root->getNumChildren(), 5);
    const std::vector<SoNode*> faces = findAll(root, SoIndexedFaceSet::getClassTypeId());
    ASSERT_EQ(faces.size(), 3u) << "one shape instance per mesh item";
    EXPECT_EQ(std::set<SoNode*>(faces.begin(), faces.end()).size(), 2u)
        << "two TriMeshes, two geometries";
    const auto* set = static_cast<SoIndexedFaceSet*>(faces.front());
    EXPECT_EQ(set->coordIndex.getNum(), 12 * 4) << "12 triangles, each ended by -1";

    const SoTransform* second = inItem<SoTransform>(root, 1);
    ASSERT_NE(second, nullptr);
    EXPECT_FLOAT_EQ(second->translation.getValue()[0], 200.0f);
}

TEST_F(CoinGraph, MaterialsPerTriangleAndTheItemColourOverride)
{
    auto mesh = std::make_shared<simox::geometry::TriMesh>(
        simox::geometry::tessellate(simox::geometry::Box{10, 10, 10}));
    simox::geometry::Material red, blue;
    red.diffuse = {1, 0, 0, 1};
    blue.diffuse = {0, 0, 1, 1};
    blue.transparency = 0.25f;
    mesh->materials = {red, blue};
    mesh->triangleMaterial.assign(mesh->triangles.size(), 0);
    mesh->triangleMaterial.back() = 1;
    DrawList list;
    list.meshes.push_back(
        {mesh, Eigen::Isometry3d::Identity(), std::nullopt, MeshStyle::Shaded, "own"});
    list.meshes.push_back({mesh, Eigen::Isometry3d::Identity(),
                           simox::geometry::Color{0, 1, 0, 0.5f}, MeshStyle::Shaded, "green"});
    build(list);

    const SoMaterial* own = inItem<SoMaterial>(root, 0);
    ASSERT_NE(own, nullptr);
    ASSERT_EQ(own->diffuseColor.getNum(), 2);
    EXPECT_EQ(own->diffuseColor[1], SbColor(0, 0, 1));
    EXPECT_FLOAT_EQ(own->transparency[1], 0.25f);
    EXPECT_EQ(inItem<SoMaterialBinding>(root, 0)->value.getValue(),
              SoMaterialBinding::PER_FACE_INDEXED);
    const SoIndexedFaceSet* faces = inItem<SoIndexedFaceSet>(root, 0);
    ASSERT_EQ(faces->materialIndex.getNum(), 12);
    EXPECT_EQ(faces->materialIndex[11], 1);
    EXPECT_EQ(faces->materialIndex[0], 0);

    const SoMaterial* green = inItem<SoMaterial>(root, 1);
    ASSERT_EQ(green->diffuseColor.getNum(), 1);
    EXPECT_EQ(green->diffuseColor[0], SbColor(0, 1, 0));
    EXPECT_FLOAT_EQ(green->transparency[0], 0.5f);
    EXPECT_EQ(inItem<SoMaterialBinding>(root, 1)->value.getValue(), SoMaterialBinding::OVERALL);
}

TEST_F(CoinGraph, WireframeFramesPointsAndLines)
{
    DrawList list;
    list.meshes.push_back({boxMesh(10, 10, 10), Eigen::Isometry3d::Identity(), std::nullopt,
                           MeshStyle::Wireframe, "w"});
    FrameItem labelled;
    labelled.length = 70;
    labelled.label = "TCP";
    list.frames.push_back(labelled);
    list.frames.push_back(FrameItem{});
    LineItem strip;
    strip.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    LineItem segments = strip;
    segments.strip = false;
    segments.points.push_back({5, 5, 5}); // an odd point out is ignored
    segments.width = 3.0;
    list.lines = {strip, segments};
    build(list);

    ASSERT_EQ(root->getNumChildren(), 5);
    const SoDrawStyle* wire = inItem<SoDrawStyle>(root, 0);
    ASSERT_NE(wire, nullptr);
    EXPECT_EQ(wire->style.getValue(), SoDrawStyle::LINES);

    const SoLineSet* axes = inItem<SoLineSet>(root, 1);
    ASSERT_NE(axes, nullptr);
    ASSERT_EQ(axes->numVertices.getNum(), 3) << "x, y and z";
    const SoText2* text = inItem<SoText2>(root, 1);
    ASSERT_NE(text, nullptr);
    EXPECT_STREQ(text->string[0].getString(), "TCP");
    EXPECT_EQ(inItem<SoText2>(root, 2), nullptr) << "no label, no text";

    const SoLineSet* stripSet = inItem<SoLineSet>(root, 3);
    ASSERT_EQ(stripSet->numVertices.getNum(), 1);
    EXPECT_EQ(stripSet->numVertices[0], 4);
    const SoLineSet* segmentSet = inItem<SoLineSet>(root, 4);
    ASSERT_EQ(segmentSet->numVertices.getNum(), 2);
    EXPECT_EQ(segmentSet->numVertices[1], 2);
    EXPECT_FLOAT_EQ(inItem<SoDrawStyle>(root, 4)->lineWidth.getValue(), 3.0f);
}

TEST_F(CoinGraph, UpdateTransformsMovesItemsAndRefusesOtherItemCounts)
{
    DrawList list;
    list.meshes.push_back(
        {boxMesh(10, 10, 10), Eigen::Isometry3d::Identity(), std::nullopt, MeshStyle::Shaded, "m"});
    list.points.push_back({});
    build(list);
    const SoNode* geometryBefore = findAll(root, SoIndexedFaceSet::getClassTypeId()).front();

    list.meshes[0].pose = at(1, 2, 3, 0.5);
    list.points[0].position = {7, 8, 9};
    ASSERT_TRUE(coin::updateTransforms(*root, list));
    const SoTransform* moved = inItem<SoTransform>(root, 0);
    EXPECT_EQ(moved->translation.getValue(), SbVec3f(1, 2, 3));
    SbVec3f axis;
    float angle = 0;
    moved->rotation.getValue().getValue(axis, angle);
    EXPECT_NEAR(angle, 0.5f, 1e-6);
    EXPECT_NEAR(axis[2], 1.0f, 1e-6);
    EXPECT_EQ(findAll(root, SoIndexedFaceSet::getClassTypeId()).front(), geometryBefore)
        << "nothing rebuilt";

    list.points.push_back({});
    EXPECT_FALSE(coin::updateTransforms(*root, list));
    EXPECT_EQ(root->getNumChildren(), 2);
}

TEST_F(CoinGraph, CoinsViewVolumeProjectsLikeTheSimoxCamera)
{
    // Portrait and landscape: Coin's default viewport mapping would widen the portrait view.
    for (const auto& [width, height] : {std::pair{400, 300}, std::pair{240, 320}})
    {
        SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
        Camera camera = lookAt({1200, -900, 700}, {100, 50, 200}, Eigen::Vector3d::UnitZ());
        camera.verticalFieldOfViewDegrees = 40.0;
        SoPerspectiveCamera* coinCamera = coin::makeCamera(camera, width, height);
        coinCamera->ref();
        const SbViewVolume volume = coinCamera->getViewVolume(static_cast<float>(width) / height);
        for (const Eigen::Vector3d& world :
             {Eigen::Vector3d(100, 50, 200), Eigen::Vector3d(400, 300, 500),
              Eigen::Vector3d(-300, 100, 0), Eigen::Vector3d(0, -200, 600)})
        {
            Eigen::Vector2d expected;
            ASSERT_TRUE(project(camera, width, height, world, expected));
            SbVec3f screen;
            volume.projectToScreen(SbVec3f(world.x(), world.y(), world.z()), screen);
            // Coin: [0, 1] with y up; ours: pixels with y down.
            EXPECT_NEAR(screen[0] * width, expected.x(), 0.05) << world.transpose();
            EXPECT_NEAR((1.0f - screen[1]) * height, expected.y(), 0.05) << world.transpose();
        }
        coinCamera->unref();
    }
}
