// The coin backend through the plugin registry: a box whose silhouette is computed by hand, the
// demo robot and ArmarIII, refusals, and renders from several threads.

#include <VirtualRobot/Nodes/RobotNode.h>
#include <simox/core/exception.hpp>
#include <simox/geometry/primitives.hpp>
#include <simox/visualization/draw_list.hpp>
#include <VirtualRobot/Visualization/SceneDrawing.h>

#include "render_test_support.hpp"

#include <gtest/gtest.h>

#include <set>
#include <thread>

using namespace simox::visualization;
using simox::test::visualizationBackend;

namespace
{

class CoinRender : public ::testing::Test
{
  protected:
    void SetUp() override
    {
        // This test is only built with the plugin: not finding it is a failure.
        ASSERT_TRUE(simox::test::hasVisualizationBackend("coin"))
            << "the registry has no visualization plugin 'coin' (SIMOX_PLUGIN_PATH wrong?)";
        backend = visualizationBackend("coin");
    }
    std::shared_ptr<VisualizationBackend> backend;
};

struct PixelBox
{
    double minX = 1e9, minY = 1e9, maxX = -1e9, maxY = -1e9;
    void add(double x, double y)
    {
        minX = std::min(minX, x);
        maxX = std::max(maxX, x);
        minY = std::min(minY, y);
        maxY = std::max(maxY, y);
    }
    bool empty() const { return minX > maxX; }
};

/// The covered pixels' bounding box, in pixel-edge coordinates (pixel (x, y) spans [x, x+1]).
PixelBox maskBox(const std::vector<std::uint8_t>& mask, int width)
{
    PixelBox box;
    for (std::size_t i = 0; i < mask.size(); ++i)
        if (mask[i] != 0)
        {
            const auto x = static_cast<double>(i % width);
            const auto y = static_cast<double>(i / width);
            box.add(x, y);
            box.add(x + 1, y + 1);
        }
    return box;
}

std::size_t count(const std::vector<std::uint8_t>& mask)
{
    std::size_t n = 0;
    for (std::uint8_t m : mask)
        n += m;
    return n;
}

Camera framing(const DrawList& list, const RenderOptions& options)
{
    return frameBox(bounds(list), static_cast<double>(options.width) / options.height);
}

} // namespace

TEST_F(CoinRender, BoxSilhouetteIsTheProjectionOfItsCorners)
{
    const simox::geometry::Box shape{300.0f, 200.0f, 150.0f};
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(Eigen::Vector3d(50, -20, 30));
    pose.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
    DrawList list;
    list.meshes.push_back(
        {std::make_shared<simox::geometry::TriMesh>(simox::geometry::tessellate(shape)), pose,
         simox::geometry::Color{0.3f, 0.3f, 0.35f, 1.0f}, MeshStyle::Shaded, "box"});
    RenderOptions options;
    options.width = 400;
    options.height = 300;
    options.background = {0.2f, 0.4f, 0.6f, 1.0f};
    // Looking past the box, so it sits in the upper left: a flipped or mirrored image moves it.
    const Camera camera = lookAt({1400, -1100, 900}, {350, 450, -250});

    std::vector<Eigen::Vector2d> corners;
    PixelBox expected;
    for (double x : {-150.0, 150.0})
        for (double y : {-100.0, 100.0})
            for (double z : {-75.0, 75.0})
            {
                Eigen::Vector2d pixel;
                ASSERT_TRUE(project(camera, options.width, options.height,
                                    pose * Eigen::Vector3d(x, y, z), pixel));
                corners.push_back(pixel);
                expected.add(pixel.x(), pixel.y());
            }
    ASSERT_GT(expected.minX, 0.0);
    ASSERT_GT(expected.minY, 0.0);
    ASSERT_LT(expected.maxX, options.width / 2.0 + 40)
        << "the box is meant to be left of the centre";
    ASSERT_LT(expected.maxY, options.height / 2.0 + 30) << "and above it";

    const Image image = backend->render(list, camera, options);
    ASSERT_EQ(image.width, 400);
    ASSERT_EQ(image.height, 300);
    const std::uint8_t* corner = image.pixel(options.width - 1, options.height - 1);
    EXPECT_EQ(corner[0], 51);
    EXPECT_EQ(corner[1], 102);
    EXPECT_EQ(corner[2], 153);
    EXPECT_EQ(corner[3], 255);

    const std::vector<std::uint8_t> mask = silhouette(image, options.background);
    const double area = simox::test::convexHullArea(corners);
    const double covered = static_cast<double>(count(mask));
    EXPECT_NEAR(covered / area, 1.0, 0.03) << covered << " pixels, projected area " << area;
    const PixelBox drawn = maskBox(mask, options.width);
    ASSERT_FALSE(drawn.empty());
    EXPECT_NEAR(drawn.minX, expected.minX, 1.5);
    EXPECT_NEAR(drawn.maxX, expected.maxX, 1.5);
    EXPECT_NEAR(drawn.minY, expected.minY, 1.5);
    EXPECT_NEAR(drawn.maxY, expected.maxY, 1.5);
}

TEST_F(CoinRender, TheItemColourIsWhatTheCameraSees)
{
    DrawList list;
    list.meshes.push_back({std::make_shared<simox::geometry::TriMesh>(
                               simox::geometry::tessellate(simox::geometry::Box{400, 400, 400})),
                           Eigen::Isometry3d::Identity(),
                           simox::geometry::Color{1.0f, 0.0f, 0.0f, 1.0f}, MeshStyle::Shaded,
                           "red"});
    RenderOptions options;
    options.width = 64;
    options.height = 48;
    // Straight at the +x face: the headlight hits it head on.
    const Image image = backend->render(list, lookAt({1500, 0, 0}, {0, 0, 0}), options);
    const std::uint8_t* centre = image.pixel(32, 24);
    EXPECT_GT(centre[0], 200);
    EXPECT_LT(centre[1], 40);
    EXPECT_LT(centre[2], 40);
    const std::uint8_t* corner = image.pixel(0, 0);
    EXPECT_EQ(corner[0], 255) << "white background";
}

TEST_F(CoinRender, DemoArmCoversAPlausibleShareAndMovesWhereItsForearmIs)
{
    VirtualRobot::RobotPtr robot = simox::test::loadDemoArm();
    DrawOptions meshesOnly; // labelled frames would move too, and their text is hard to bound
    meshesOnly.declaredFrames = false;
    DrawList before;
    addRobot(before, *robot, meshesOnly);
    ASSERT_GT(before.meshes.size(), 5u);
    RenderOptions options;
    options.width = 320;
    options.height = 240;
    const Camera camera = framing(before, options);
    const Image first = backend->render(before, camera, options);
    const double share = coverage(first, options.background);
    EXPECT_GT(share, 0.02); // a slender arm in a box framed around it
    EXPECT_LT(share, 0.6);
    std::set<std::uint32_t> colours;
    for (int y = 0; y < first.height; ++y)
        for (int x = 0; x < first.width; ++x)
        {
            const std::uint8_t* p = first.pixel(x, y);
            colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
        }
    EXPECT_GT(colours.size(), 20u) << "shaded, not flat";

    robot->setJointValue("Joint4", robot->getRobotNode("Joint4")->getJointValue() - 0.6f);
    DrawList after;
    addRobot(after, *robot, meshesOnly);
    const Image second = backend->render(after, camera, options);

    // Pixels may change only where a moved mesh was or is now.
    PixelBox moved;
    for (std::size_t i = 0; i < before.meshes.size(); ++i)
        for (const DrawList* list : {&before, &after})
        {
            const MeshItem& item = list->meshes[i];
            if (before.meshes[i].pose.isApprox(after.meshes[i].pose, 1e-9))
                continue;
            for (const Eigen::Vector3f& v : item.mesh->vertices)
            {
                Eigen::Vector2d pixel;
                if (project(camera, options.width, options.height, item.pose * v.cast<double>(),
                            pixel))
                    moved.add(pixel.x(), pixel.y());
            }
        }
    ASSERT_FALSE(moved.empty()) << "Joint4 moves some meshes";
    int changed = 0, outside = 0;
    for (int y = 0; y < first.height; ++y)
        for (int x = 0; x < first.width; ++x)
        {
            const std::uint8_t* a = first.pixel(x, y);
            const std::uint8_t* b = second.pixel(x, y);
            if (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) <= 24)
                continue;
            ++changed;
            if (x + 1 < moved.minX - 2 || x > moved.maxX + 2 || y + 1 < moved.minY - 2 ||
                y > moved.maxY + 2)
                ++outside;
        }
    EXPECT_GT(changed, options.width * options.height / 200) << "the forearm moved visibly";
    EXPECT_EQ(outside, 0) << "pixels changed away from the moved meshes (" << changed
                          << " changed, moved box x " << moved.minX << ".." << moved.maxX << ", y "
                          << moved.minY << ".." << moved.maxY << ")";
}

TEST_F(CoinRender, ArmarIIIFullModelCoversAPlausibleShare)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    ASSERT_TRUE(simox::test::pluginRegistry().contains("mesh-loader", "coin"))
        << "ArmarIII's meshes are Inventor/VRML files: the coin mesh loader must be found";
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(
        simox::test::sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string());
    ASSERT_TRUE(robot);
    DrawList list;
    addRobot(list, *robot);
    ASSERT_GT(list.meshes.size(), 20u);
    RenderOptions options;
    options.width = 320;
    options.height = 240;
    const Image image = backend->render(list, framing(list, options), options);
    const double share = coverage(image, options.background);
    EXPECT_GT(share, 0.05);
    EXPECT_LT(share, 0.6);
}

TEST_F(CoinRender, ImpossibleSizesAreRefusedWithTheReason)
{
    DrawList list;
    list.points.push_back({});
    RenderOptions options;
    options.width = 0;
    try
    {
        backend->render(list, lookAt({100, 0, 0}, {0, 0, 0}), options);
        FAIL() << "a 0-pixel-wide image was rendered";
    }
    catch (const simox::Exception& e)
    {
        const std::string message = e.what();
        EXPECT_NE(message.find("coin"), std::string::npos) << message;
        EXPECT_NE(message.find("0x600"), std::string::npos) << message;
    }
}

TEST_F(CoinRender, RendersFromSeveralThreadsAgreeWithOneThread)
{
    VirtualRobot::RobotPtr robot = simox::test::loadDemoArm();
    DrawList list;
    addRobot(list, *robot);
    RenderOptions options;
    options.width = 160;
    options.height = 120;
    const Camera camera = framing(list, options);
    const Image reference = backend->render(list, camera, options);
    std::vector<Image> images(4);
    std::vector<std::string> errors(images.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < images.size(); ++i)
        threads.emplace_back(
            [&, i]
            {
                try
                {
                    images[i] = backend->render(list, camera, options);
                }
                catch (const std::exception& e)
                {
                    errors[i] = e.what();
                }
            });
    for (std::thread& t : threads)
        t.join();
    for (std::size_t i = 0; i < images.size(); ++i)
    {
        EXPECT_EQ(errors[i], "");
        EXPECT_EQ(images[i].rgba, reference.rgba) << "thread " << i;
    }
}
