#include <simox/visualization/image.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace simox::visualization
{

void Image::flipVertically()
{
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height / 2; ++y)
        std::swap_ranges(rgba.begin() + static_cast<std::ptrdiff_t>(y * row),
                         rgba.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                         rgba.begin() + static_cast<std::ptrdiff_t>((height - 1 - y) * row));
}

std::vector<std::uint8_t> silhouette(const Image& image, const geometry::Color& background, int tolerance)
{
    const int bg[3] = {static_cast<int>(std::lround(background.r * 255.0f)),
                       static_cast<int>(std::lround(background.g * 255.0f)),
                       static_cast<int>(std::lround(background.b * 255.0f))};
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(std::max(0, image.width * image.height)), 0);
    for (std::size_t i = 0; i < mask.size(); ++i)
    {
        const std::uint8_t* p = image.rgba.data() + i * 4;
        for (int c = 0; c < 3; ++c)
            if (std::abs(static_cast<int>(p[c]) - bg[c]) > tolerance)
            {
                mask[i] = 1;
                break;
            }
    }
    return mask;
}

double coverage(const Image& image, const geometry::Color& background, int tolerance)
{
    const std::vector<std::uint8_t> mask = silhouette(image, background, tolerance);
    if (mask.empty())
        return 0.0;
    std::size_t set = 0;
    for (std::uint8_t m : mask)
        set += m;
    return static_cast<double>(set) / static_cast<double>(mask.size());
}

double silhouetteIoU(const Image& a, const Image& b, const geometry::Color& background, int tolerance)
{
    if (a.width != b.width || a.height != b.height)
        throw simox::Exception("silhouetteIoU: images differ in size (" + std::to_string(a.width) +
                                                  "x" + std::to_string(a.height) + " vs " + std::to_string(b.width) +
                                                  "x" + std::to_string(b.height) + ")");
    const std::vector<std::uint8_t> ma = silhouette(a, background, tolerance);
    const std::vector<std::uint8_t> mb = silhouette(b, background, tolerance);
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < ma.size(); ++i)
    {
        both += ma[i] & mb[i];
        either += ma[i] | mb[i];
    }
    return either == 0 ? 1.0 : static_cast<double>(both) / static_cast<double>(either);
}

} // namespace simox::visualization
