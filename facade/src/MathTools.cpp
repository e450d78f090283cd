#include <VirtualRobot/MathTools.h>
#include <algorithm>
#include <cmath>

namespace VirtualRobot
{
namespace MathTools
{

Plane::Plane() : p(Eigen::Vector3f::Zero()), n(Eigen::Vector3f::UnitZ()) {}

Plane::Plane(const Eigen::Vector3f& point, const Eigen::Vector3f& normal) : p(point), n(normal.normalized()) {}

Plane getFloorPlane() { return Plane(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ()); }

float getDistancePointPlane(const Eigen::Vector3f& point, const Plane& plane) { return plane.n.dot(point - plane.p); }

Eigen::Vector3f projectPointToPlane(const Eigen::Vector3f& point, const Plane& plane)
{
    return point - getDistancePointPlane(point, plane) * plane.n;
}

Eigen::Vector2f projectPointToPlane2D(const Eigen::Vector3f& point, const Plane& plane)
{
    Eigen::Vector3f xAxis = Eigen::Vector3f::UnitX() - plane.n.x() * plane.n;
    if (xAxis.norm() < 1e-6f)
        xAxis = Eigen::Vector3f::UnitY() - plane.n.y() * plane.n;
    xAxis.normalize();
    const Eigen::Vector3f yAxis = plane.n.cross(xAxis);
    const Eigen::Vector3f d = projectPointToPlane(point, plane) - plane.p;
    return Eigen::Vector2f(d.dot(xAxis), d.dot(yAxis));
}

namespace
{
float cross2(const Eigen::Vector2f& o, const Eigen::Vector2f& a, const Eigen::Vector2f& b)
{
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
} // namespace

ConvexHull2DPtr createConvexHull2D(const std::vector<Eigen::Vector2f>& points)
{
    if (points.size() < 3)
        return nullptr;
    std::vector<Eigen::Vector2f> sorted = points;
    std::sort(sorted.begin(), sorted.end(), [](const Eigen::Vector2f& a, const Eigen::Vector2f& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    std::vector<Eigen::Vector2f> hull(2 * sorted.size());
    std::size_t k = 0;
    for (const Eigen::Vector2f& p : sorted) // lower hull
    {
        while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0.0f)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = sorted.size() - 1, lowerSize = k + 1; i-- > 0;) // upper hull
    {
        while (k >= lowerSize && cross2(hull[k - 2], hull[k - 1], sorted[i]) <= 0.0f)
            --k;
        hull[k++] = sorted[i];
    }
    hull.resize(k - 1); // the last point equals the first
    if (hull.size() < 3)
        return nullptr;
    auto result = std::make_shared<ConvexHull2D>();
    result->vertices = hull;
    for (std::size_t i = 0; i < hull.size(); ++i)
        result->segments.push_back({static_cast<int>(i), static_cast<int>((i + 1) % hull.size())});
    return result;
}

Eigen::Vector2f getConvexHullCenter(const ConvexHull2DPtr& hull)
{
    Eigen::Vector2f sum = Eigen::Vector2f::Zero();
    if (!hull || hull->vertices.empty())
        return sum;
    for (const Eigen::Vector2f& v : hull->vertices)
        sum += v;
    return sum / static_cast<float>(hull->vertices.size());
}

bool isInside(const Eigen::Vector2f& point, const ConvexHull2DPtr& hull)
{
    if (!hull || hull->vertices.size() < 3)
        return false;
    for (const Segment2D& s : hull->segments) // counter-clockwise: inside is left of every edge
        if (cross2(hull->vertices[static_cast<std::size_t>(s.id1)], hull->vertices[static_cast<std::size_t>(s.id2)],
                   point) < 0.0f)
            return false;
    return true;
}

float distanceToSegmentLine(const Eigen::Vector2f& point, const ConvexHull2D& hull, const Segment2D& s)
{
    const Eigen::Vector2f& a = hull.vertices[static_cast<std::size_t>(s.id1)];
    const Eigen::Vector2f& b = hull.vertices[static_cast<std::size_t>(s.id2)];
    const float length = (b - a).norm();
    if (length <= 0.0f)
        return (point - a).norm();
    return std::abs(cross2(a, b, point)) / length;
}

} // namespace MathTools
} // namespace VirtualRobot
