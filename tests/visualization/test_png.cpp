#include <simox/core/exception.hpp>
#include <simox/visualization/image.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace simox::visualization;

namespace
{
Image gradient(int w, int h)
{
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            std::uint8_t* p = image.pixel(x, y);
            p[0] = static_cast<std::uint8_t>(x * 7);
            p[1] = static_cast<std::uint8_t>(y * 13);
            p[2] = static_cast<std::uint8_t>(x ^ y);
            p[3] = static_cast<std::uint8_t>(255 - x);
        }
    return image;
}
} // namespace

TEST(Png, RoundTripKeepsEveryPixel)
{
    simox::test::TempDir dir;
    const Image image = gradient(37, 21);
    const std::string path = (dir.path / "gradient.png").string();
    writePng(path, image);
    const Image back = readPng(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 21);
    EXPECT_EQ(back.rgba, image.rgba);
}

TEST(Png, WriteIsAtomicAndLeavesNoTemporaryFiles)
{
    simox::test::TempDir dir;
    const std::string path = (dir.path / "picture.png").string();
    writePng(path, gradient(8, 8));
    EXPECT_THROW(writePng(path, Image()), simox::Exception);
    EXPECT_EQ(readPng(path).width, 8) << "a failed write leaves the earlier file";
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path))
        ++files;
    EXPECT_EQ(files, 1);
    EXPECT_THROW(writePng((dir.path / "no/such/folder/x.png").string(), gradient(2, 2)),
                 simox::Exception);
}

TEST(Png, ReadErrorsNameTheFileAndTheProblem)
{
    simox::test::TempDir dir;
    const std::string text = dir.write("not.png", "this is text");
    try
    {
        readPng(text);
        FAIL() << "no exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("not.png"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("signature"), std::string::npos) << e.what();
    }
    EXPECT_THROW(readPng((dir.path / "missing.png").string()), simox::Exception);

    // A valid file cut in half.
    const std::string whole = (dir.path / "whole.png").string();
    writePng(whole, gradient(30, 30));
    std::ifstream in(whole, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string cut = dir.write("cut.png", bytes.substr(0, bytes.size() / 2));
    EXPECT_THROW(readPng(cut), simox::Exception);
}

TEST(Png, FlipReversesRows)
{
    Image image = gradient(3, 4);
    const Image original = image;
    image.flipVertically();
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 4; ++c)
                EXPECT_EQ(image.pixel(x, y)[c], original.pixel(x, 3 - y)[c]);
}

TEST(ImageMetrics, SilhouetteCoverageAndIoU)
{
    const simox::geometry::Color white{1, 1, 1, 1};
    Image a(10, 10), b(10, 10);
    std::fill(a.rgba.begin(), a.rgba.end(), 255);
    std::fill(b.rgba.begin(), b.rgba.end(), 255);
    EXPECT_DOUBLE_EQ(coverage(a, white), 0.0);
    EXPECT_DOUBLE_EQ(silhouetteIoU(a, b, white), 1.0) << "two empty silhouettes agree";
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 5; ++x)
            a.pixel(x, y)[0] = 0; // left half of a
    for (int y = 0; y < 10; ++y)
        for (int x = 3; x < 8; ++x)
            b.pixel(x, y)[1] = 100; // columns 3..7 of b
    EXPECT_DOUBLE_EQ(coverage(a, white), 0.5);
    // Intersection: columns 3, 4 (20 px); union: columns 0..7 (80 px).
    EXPECT_DOUBLE_EQ(silhouetteIoU(a, b, white), 0.25);
    b.pixel(9, 9)[2] = 250; // within tolerance of white
    EXPECT_DOUBLE_EQ(silhouetteIoU(a, b, white), 0.25);
    EXPECT_THROW(silhouetteIoU(a, Image(3, 3), white), simox::Exception);
}
