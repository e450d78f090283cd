#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace simox::visualization
{

/// Row-major 8-bit RGBA pixels, row 0 at the top.
struct SIMOX_CORE_EXPORT Image
{
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

    bool empty() const { return width <= 0 || height <= 0; }
    std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4; }
    const std::uint8_t* pixel(int x, int y) const
    {
        return rgba.data() + (static_cast<std::size_t>(y) * width + x) * 4;
    }
    /// Reverses the row order (OpenGL reads pixels bottom row first).
    void flipVertically();
};

/// Writes `image` as an 8-bit RGBA PNG. Atomic: writes PATH.tmp-XXXX next to it and renames, so
/// a failure leaves any earlier file untouched. Throws simox::Exception naming the path.
SIMOX_CORE_EXPORT void writePng(const std::string& path, const Image& image);

/// Reads an 8-bit grey, grey+alpha, RGB or RGBA non-interlaced PNG (what writePng and common
/// tools write). Throws simox::Exception naming the file and what is unsupported.
SIMOX_CORE_EXPORT Image readPng(const std::string& path);

/// A mask: 1 where the pixel differs from `background` by more than `tolerance` in any colour
/// channel (the object's silhouette), else 0.
SIMOX_CORE_EXPORT std::vector<std::uint8_t> silhouette(const Image& image, const geometry::Color& background,
                                                       int tolerance = 8);

/// Share of pixels in the silhouette, in [0, 1].
SIMOX_CORE_EXPORT double coverage(const Image& image, const geometry::Color& background, int tolerance = 8);

/// Intersection over union of two silhouettes of equal size (1 when both are empty).
SIMOX_CORE_EXPORT double silhouetteIoU(const Image& a, const Image& b, const geometry::Color& background,
                                       int tolerance = 8);

} // namespace simox::visualization
