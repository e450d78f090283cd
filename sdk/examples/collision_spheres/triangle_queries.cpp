#include "triangle_queries.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace spheres_example
{

namespace
{

constexpr double kTouching = 1e-9; // mm: closer than this counts as contact

/// Distances between the features (vertices against faces, edges against edges). When the
/// triangles do not cross, the closest pair is always among these 6 + 9 pairs.
ClosestPoints featureDistance(const Triangle& a, const Triangle& b)
{
    ClosestPoints best{std::numeric_limits<double>::infinity(), a[0], b[0]};
    for (const Eigen::Vector3d& p : a)
    {
        const Eigen::Vector3d q = closestPointOnTriangle(p, b);
        if ((p - q).norm() < best.distance)
            best = {(p - q).norm(), p, q};
    }
    for (const Eigen::Vector3d& q : b)
    {
        const Eigen::Vector3d p = closestPointOnTriangle(q, a);
        if ((p - q).norm() < best.distance)
            best = {(p - q).norm(), p, q};
    }
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
        {
            const ClosestPoints edges =
                closestPointsOfSegments(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]);
            if (edges.distance < best.distance)
                best = edges;
        }
    return best;
}

} // namespace

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Triangle& t)
{
    const Eigen::Vector3d& a = t[0];
    const Eigen::Vector3d& b = t[1];
    const Eigen::Vector3d& c = t[2];
    const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return a;
    const Eigen::Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denominator = 1.0 / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

ClosestPoints closestPointsOfSegments(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                      const Eigen::Vector3d& q0, const Eigen::Vector3d& q1)
{
    const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    constexpr double kEpsilon = 1e-18;
    if (a <= kEpsilon && e <= kEpsilon)
    {
        s = t = 0;
    }
    else if (a <= kEpsilon)
    {
        t = std::clamp(f / e, 0.0, 1.0);
    }
    else
    {
        const double c = d1.dot(r);
        if (e <= kEpsilon)
        {
            s = std::clamp(-c / a, 0.0, 1.0);
        }
        else
        {
            const double b = d1.dot(d2);
            const double denominator = a * e - b * b;
            s = denominator > kEpsilon ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0)
            {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            }
            else if (t > 1)
            {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    const Eigen::Vector3d onP = p0 + s * d1, onQ = q0 + t * d2;
    return {(onP - onQ).norm(), onP, onQ};
}

bool segmentCrossesTriangle(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Triangle& t,
                            Eigen::Vector3d& crossing)
{
    const Eigen::Vector3d normal = (t[1] - t[0]).cross(t[2] - t[0]);
    const double s0 = normal.dot(p0 - t[0]);
    const double s1 = normal.dot(p1 - t[0]);
    if ((s0 > 0 && s1 > 0) || (s0 < 0 && s1 < 0) || s0 == s1)
        return false;
    crossing = p0 + (s0 / (s0 - s1)) * (p1 - p0);
    // Inside when the crossing lies on the inner side of all three edges.
    for (int i = 0; i < 3; ++i)
        if (normal.dot((t[(i + 1) % 3] - t[i]).cross(crossing - t[i])) < 0)
            return false;
    return true;
}

bool trianglesIntersect(const Triangle& a, const Triangle& b, Eigen::Vector3d& contact)
{
    for (int i = 0; i < 3; ++i)
    {
        if (segmentCrossesTriangle(a[i], a[(i + 1) % 3], b, contact))
            return true;
        if (segmentCrossesTriangle(b[i], b[(i + 1) % 3], a, contact))
            return true;
    }
    // Coplanar overlaps and touching features.
    const ClosestPoints features = featureDistance(a, b);
    contact = 0.5 * (features.onFirst + features.onSecond);
    return features.distance <= kTouching;
}

ClosestPoints triangleDistance(const Triangle& a, const Triangle& b)
{
    Eigen::Vector3d contact;
    if (trianglesIntersect(a, b, contact))
        return {0.0, contact, contact};
    return featureDistance(a, b);
}

} // namespace spheres_example
