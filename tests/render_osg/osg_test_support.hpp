#pragma once
// Shared by the osg rendering tests: a box mesh, the backend, masks and analytic projections.

#include <simox/geometry/tri_mesh.hpp>
#include <simox/plugins/osg/osg_backend.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/image.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

namespace simox::test
{

/// An axis-aligned box centred at the origin with the given edge lengths (mm), outward normals.
inline std::shared_ptr<geometry::TriMesh> boxMesh(const Eigen::Vector3f& size)
{
    auto mesh = std::make_shared<geometry::TriMesh>();
    const Eigen::Vector3f h = 0.5f * size;
    for (int i = 0; i < 8; ++i)
        mesh->vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
    // Two counter-clockwise triangles per face, seen from outside.
    mesh->triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                       {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    return mesh;
}

/// One backend for the whole test program: the GL context is made once.
inline simox::osgviz::OsgBackend& backend()
{
    static simox::osgviz::OsgBackend instance;
    return instance;
}

/// The convex hull of `points` (Andrew's monotone chain), counter-clockwise in a y-down image.
inline std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points)
{
    std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
    };
    std::vector<Eigen::Vector2d> hull(2 * points.size());
    std::size_t k = 0;
    for (const Eigen::Vector2d& p : points)
    {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i > 0; --i)
    {
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i - 1]) <= 0)
            --k;
        hull[k++] = points[i - 1];
    }
    hull.resize(k > 0 ? k - 1 : 0);
    return hull;
}

inline double polygonArea(const std::vector<Eigen::Vector2d>& polygon)
{
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i)
    {
        const Eigen::Vector2d& a = polygon[i];
        const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(twice) / 2.0;
}

/// 1 for pixels whose centre lies inside the convex `hull`.
inline std::vector<std::uint8_t> rasterize(const std::vector<Eigen::Vector2d>& hull, int width, int height)
{
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(width) * height, 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
            const Eigen::Vector2d p(x + 0.5, y + 0.5);
            bool inside = hull.size() >= 3;
            for (std::size_t i = 0; i < hull.size() && inside; ++i)
            {
                const Eigen::Vector2d& a = hull[i];
                const Eigen::Vector2d& b = hull[(i + 1) % hull.size()];
                const double side = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
                inside = side >= 0.0;
            }
            mask[static_cast<std::size_t>(y) * width + x] = inside ? 1 : 0;
        }
    return mask;
}

inline std::size_t count(const std::vector<std::uint8_t>& mask)
{
    return static_cast<std::size_t>(std::count(mask.begin(), mask.end(), std::uint8_t(1)));
}

/// Pixels whose colour differs by more than `tolerance` in any channel between `a` and `b`.
inline std::vector<std::uint8_t> changedPixels(const visualization::Image& a, const visualization::Image& b,
                                               int tolerance = 24)
{
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(a.width) * a.height, 0);
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
        {
            const std::uint8_t* p = a.pixel(x, y);
            const std::uint8_t* q = b.pixel(x, y);
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(p[c]) - int(q[c])) > tolerance)
                    mask[static_cast<std::size_t>(y) * a.width + x] = 1;
        }
    return mask;
}

} // namespace simox::test
