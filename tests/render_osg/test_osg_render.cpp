// Offscreen pictures of primitives against their analytic projections: this pins the camera
// convention (pose camera->world, +z forward, +y down), the image orientation and the colours.
#include "osg_test_support.hpp"

#include <simox/core/exception.hpp>
#include <simox/visualization/draw_list.hpp>

#include <gtest/gtest.h>

#include <thread>

using namespace simox::visualization;
using simox::test::backend;

namespace
{

constexpr int kWidth = 320;
constexpr int kHeight = 240;
const simox::geometry::Color kWhite{1.0f, 1.0f, 1.0f, 1.0f};

/// A 200 x 300 x 400 mm box, turned 30 deg about z and moved off the origin, so that a mirrored
/// or shifted picture cannot match its projection.
struct BoxScene
{
    Eigen::Vector3f size{200.0f, 300.0f, 400.0f};
    Eigen::Isometry3d pose;
    DrawList list;
    Camera camera;

    BoxScene()
    {
        pose = Eigen::Translation3d(150.0, -80.0, 120.0) * Eigen::AngleAxisd(M_PI / 6.0, Eigen::Vector3d::UnitZ());
        MeshItem item;
        item.mesh = simox::test::boxMesh(size);
        item.pose = pose;
        item.color = simox::geometry::Color{0.8f, 0.1f, 0.1f, 1.0f};
        list.meshes.push_back(item);
        // Off-centre target: the box is left of and below the image centre.
        camera = lookAt({1500.0, -1200.0, 900.0}, {250.0, 80.0, 260.0});
    }

    std::vector<Eigen::Vector2d> projectedHull() const
    {
        std::vector<Eigen::Vector2d> corners;
        for (int i = 0; i < 8; ++i)
        {
            const Eigen::Vector3d local(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                                        ((i & 4) ? 0.5 : -0.5) * size.z());
            Eigen::Vector2d pixel;
            EXPECT_TRUE(project(camera, kWidth, kHeight, pose * local, pixel));
            corners.push_back(pixel);
        }
        return simox::test::convexHull(corners);
    }
};

RenderOptions smallPicture(const simox::geometry::Color& background = kWhite)
{
    RenderOptions options;
    options.width = kWidth;
    options.height = kHeight;
    options.background = background;
    return options;
}

} // namespace

TEST(OsgRender, BoxSilhouetteMatchesTheAnalyticProjection)
{
    const BoxScene scene;
    const Image image = backend().render(scene.list, scene.camera, smallPicture());
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);

    const std::vector<Eigen::Vector2d> hull = scene.projectedHull();
    const double analyticArea = simox::test::polygonArea(hull);
    ASSERT_GT(analyticArea, 0.02 * kWidth * kHeight) << "the test box should be clearly visible";
    const std::vector<std::uint8_t> rendered = silhouette(image, kWhite);
    const double renderedArea = static_cast<double>(simox::test::count(rendered));
    EXPECT_NEAR(renderedArea / analyticArea, 1.0, 0.03)
        << "rendered " << renderedArea << " px, projected hull " << analyticArea << " px";

    // Same place, not only same area: overlap with the rasterised hull.
    const std::vector<std::uint8_t> expected = simox::test::rasterize(hull, kWidth, kHeight);
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        both += (expected[i] && rendered[i]) ? 1 : 0;
        either += (expected[i] || rendered[i]) ? 1 : 0;
    }
    EXPECT_GT(static_cast<double>(both) / static_cast<double>(either), 0.95);
}

TEST(OsgRender, ShadedFacesAreLitAndKeepTheirHue)
{
    const BoxScene scene;
    const Image image = backend().render(scene.list, scene.camera, smallPicture());
    const std::vector<std::uint8_t> mask = silhouette(image, kWhite);
    // Every box pixel is reddish (r clearly above g and b) and not black: lit, coloured.
    std::size_t reddish = 0, total = 0;
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x)
        {
            if (!mask[static_cast<std::size_t>(y) * kWidth + x])
                continue;
            const std::uint8_t* p = image.pixel(x, y);
            ++total;
            reddish += (p[0] > 60 && p[0] > p[1] + 30 && p[0] > p[2] + 30) ? 1 : 0;
        }
    ASSERT_GT(total, 0u);
    EXPECT_GT(static_cast<double>(reddish) / static_cast<double>(total), 0.97);
}

TEST(OsgRender, BackgroundColourFillsAnEmptyPicture)
{
    const simox::geometry::Color blue{0.0f, 0.0f, 1.0f, 1.0f};
    const Image image = backend().render(DrawList{}, lookAt({1000, 0, 0}, {0, 0, 0}), smallPicture(blue));
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kWidth - 1, kHeight - 1}, std::pair{kWidth / 2, kHeight / 2}})
    {
        const std::uint8_t* p = image.pixel(x, y);
        EXPECT_EQ(p[0], 0);
        EXPECT_EQ(p[1], 0);
        EXPECT_EQ(p[2], 255);
        EXPECT_EQ(p[3], 255);
    }
}

TEST(OsgRender, PointsLinesAndFramesAppearWhereTheyProject)
{
    const Camera camera = lookAt({2000, 0, 0}, {0, 0, 0});
    DrawList list;
    PointItem point;
    point.position = {0.0, -300.0, 200.0}; // left of and above the centre
    point.radius = 40.0;
    point.color = {0.0f, 0.0f, 1.0f, 1.0f};
    list.points.push_back(point);
    LineItem line;
    line.points = {{0.0, 100.0, -300.0}, {0.0, 500.0, -300.0}}; // right, below the centre
    line.width = 3.0;
    line.color = {0.0f, 0.6f, 0.0f, 1.0f};
    list.lines.push_back(line);
    FrameItem frame;
    frame.length = 200.0;
    frame.label = "axes"; // no descenders: the glyphs stay above the y axis
    list.frames.push_back(frame);
    const Image image = backend().render(list, camera, smallPicture());

    Eigen::Vector2d pixel;
    ASSERT_TRUE(project(camera, kWidth, kHeight, point.position, pixel));
    const std::uint8_t* p = image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
    EXPECT_LT(p[0], 80);
    EXPECT_GT(p[2], 120) << "the blue sphere at its projection";
    ASSERT_TRUE(project(camera, kWidth, kHeight, Eigen::Vector3d(0.0, 300.0, -300.0), pixel));
    bool greenNearLine = false;
    for (int dy = -2; dy <= 2; ++dy)
    {
        const std::uint8_t* q = image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()) + dy);
        greenNearLine = greenNearLine || (q[1] > 100 && q[0] < 80 && q[2] < 80);
    }
    EXPECT_TRUE(greenNearLine) << "the green line through its projected middle";
    // The frame's z axis (blue) points up from the image centre; its x axis points at the camera.
    ASSERT_TRUE(project(camera, kWidth, kHeight, Eigen::Vector3d(0.0, 0.0, 150.0), pixel));
    const std::uint8_t* z = image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
    EXPECT_GT(z[2], 100);
    EXPECT_LT(z[0], 80);
    ASSERT_TRUE(project(camera, kWidth, kHeight, Eigen::Vector3d(0.0, 150.0, 0.0), pixel));
    const std::uint8_t* y = image.pixel(static_cast<int>(pixel.x()), static_cast<int>(pixel.y()));
    EXPECT_GT(y[1], 100) << "the y axis is green, to the right";
    EXPECT_LT(y[0], 80);
}

TEST(OsgRender, WireframeCoversLessThanShaded)
{
    BoxScene scene;
    const double shaded = coverage(backend().render(scene.list, scene.camera, smallPicture()), kWhite);
    scene.list.meshes[0].style = MeshStyle::Wireframe;
    const double wire = coverage(backend().render(scene.list, scene.camera, smallPicture()), kWhite);
    EXPECT_GT(wire, 0.002) << "the edges are drawn";
    EXPECT_LT(wire, 0.6 * shaded);
}

TEST(OsgRender, RendersFromOtherThreadsAndAgain)
{
    const BoxScene scene;
    const Image first = backend().render(scene.list, scene.camera, smallPicture());
    Image fromThreads[2];
    std::thread a([&] { fromThreads[0] = backend().render(scene.list, scene.camera, smallPicture()); });
    std::thread b([&] { fromThreads[1] = backend().render(scene.list, scene.camera, smallPicture()); });
    a.join();
    b.join();
    for (const Image& image : fromThreads)
    {
        ASSERT_EQ(image.width, kWidth);
        EXPECT_GT(silhouetteIoU(first, image, kWhite), 0.99);
    }
}

TEST(OsgRender, OtherSizesAndMultisampling)
{
    const BoxScene scene;
    RenderOptions options = smallPicture();
    options.width = 160;
    options.height = 200;
    options.samples = 4;
    const Image image = backend().render(scene.list, scene.camera, options);
    ASSERT_EQ(image.width, 160);
    ASSERT_EQ(image.height, 200);
    EXPECT_GT(coverage(image, kWhite), 0.02);
}

TEST(OsgRender, RefusesImpossibleSizes)
{
    RenderOptions options = smallPicture();
    options.width = 0;
    EXPECT_THROW(backend().render(DrawList{}, Camera{}, options), simox::Exception);
}

TEST(OsgRender, ABackendStillRendersAfterAnotherOneIsDestroyed)
{
    // Every backend object has its own context on the one per-process EGL display (or X display).
    const BoxScene scene;
    const Image reference = backend().render(scene.list, scene.camera, smallPicture());
    {
        simox::osgviz::OsgBackend other;
        const Image fromOther = other.render(scene.list, scene.camera, smallPicture());
        EXPECT_GT(silhouetteIoU(reference, fromOther, kWhite), 0.99);
        EXPECT_FALSE(other.contextDescription().empty());
    }
    const Image after = backend().render(scene.list, scene.camera, smallPicture());
    EXPECT_GT(silhouetteIoU(reference, after, kWhite), 0.99);
}
