#include <algorithm>
#include <cmath>
#include <limits>
#include <simox/collision/triangle_tests.hpp>

namespace simox::collision
{

namespace
{

using Vec3 = Eigen::Vector3d;

// Interval of the triangle's vertices projected on `axis`.
inline void project(const Vec3 t[3], const Vec3& axis, double& lo, double& hi)
{
    const double p0 = axis.dot(t[0]);
    const double p1 = axis.dot(t[1]);
    const double p2 = axis.dot(t[2]);
    lo = std::min({p0, p1, p2});
    hi = std::max({p0, p1, p2});
}

inline bool separatedAlong(const Vec3& axis, const Vec3 a[3], const Vec3 b[3])
{
    double aLo, aHi, bLo, bHi;
    project(a, axis, aLo, aHi);
    project(b, axis, bLo, bHi);
    return aHi < bLo || bHi < aLo;
}

// Where the segment [p, q] crosses the triangle, if it does (a point of both).
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3 t[3], const Vec3& normal,
                            Vec3& crossing)
{
    const double dp = normal.dot(p - t[0]);
    const double dq = normal.dot(q - t[0]);
    if ((dp > 0.0 && dq > 0.0) || (dp < 0.0 && dq < 0.0) || dp == dq)
        return false; // same side, or parallel (coplanar cases are covered by edge distances)
    const Vec3 x = p + (dp / (dp - dq)) * (q - p);
    for (int i = 0; i < 3; ++i)
    {
        const Vec3 edge = t[(i + 1) % 3] - t[i];
        if (normal.dot(edge.cross(x - t[i])) < 0.0)
            return false;
    }
    crossing = x;
    return true;
}

// The foot of `p` on the triangle's plane, when it lies inside the triangle.
bool projectsInside(const Vec3& p, const Vec3 t[3], const Vec3& normal, double normalSq, Vec3& foot)
{
    for (int i = 0; i < 3; ++i)
    {
        const Vec3 edge = t[(i + 1) % 3] - t[i];
        if (normal.dot(edge.cross(p - t[i])) < 0.0)
            return false;
    }
    foot = p - (normal.dot(p - t[0]) / normalSq) * normal;
    return true;
}

} // namespace

double segmentSegmentClosestPoints(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                                   Vec3& onP, Vec3& onQ)
{
    const Vec3 d1 = p1 - p0;
    const Vec3 d2 = q1 - q0;
    const Vec3 r = p0 - q0;
    const double a = d1.squaredNorm();
    const double e = d2.squaredNorm();
    const double f = d2.dot(r);
    constexpr double kTiny = 1e-30;
    double s = 0.0;
    double t = 0.0;
    if (a <= kTiny && e <= kTiny)
    {
        s = t = 0.0;
    }
    else if (a <= kTiny)
    {
        t = std::clamp(f / e, 0.0, 1.0);
    }
    else
    {
        const double c = d1.dot(r);
        if (e <= kTiny)
        {
            s = std::clamp(-c / a, 0.0, 1.0);
        }
        else
        {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            // Parallel segments: any s works; take the start and clamp t from it.
            s = denom > kTiny * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0.0)
            {
                t = 0.0;
                s = std::clamp(-c / a, 0.0, 1.0);
            }
            else if (t > 1.0)
            {
                t = 1.0;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    onP = p0 + s * d1;
    onQ = q0 + t * d2;
    return (onP - onQ).norm();
}

bool trianglesIntersect(const Vec3 a[3], const Vec3 b[3])
{
    // Work relative to a[0]: smaller magnitudes, fewer cancellation errors.
    const Vec3 origin = a[0];
    const Vec3 ta[3] = {Vec3::Zero(), a[1] - origin, a[2] - origin};
    const Vec3 tb[3] = {b[0] - origin, b[1] - origin, b[2] - origin};
    const Vec3 ea[3] = {ta[1] - ta[0], ta[2] - ta[1], ta[0] - ta[2]};
    const Vec3 eb[3] = {tb[1] - tb[0], tb[2] - tb[1], tb[0] - tb[2]};
    const Vec3 na = ea[0].cross(ea[1]);
    const Vec3 nb = eb[0].cross(eb[1]);
    if (separatedAlong(na, ta, tb) || separatedAlong(nb, ta, tb))
        return false;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (separatedAlong(ea[i].cross(eb[j]), ta, tb))
                return false;
    for (int i = 0; i < 3; ++i)
        if (separatedAlong(na.cross(ea[i]), ta, tb) || separatedAlong(nb.cross(eb[i]), ta, tb))
            return false;
    return true;
}

double triangleDistance(const Vec3 a[3], const Vec3 b[3], Vec3& onA, Vec3& onB)
{
    const Vec3 na = (a[1] - a[0]).cross(a[2] - a[0]);
    const Vec3 nb = (b[1] - b[0]).cross(b[2] - b[0]);
    const double naSq = na.squaredNorm();
    const double nbSq = nb.squaredNorm();

    // An edge through the other triangle: they intersect.
    Vec3 crossing;
    for (int i = 0; i < 3; ++i)
    {
        if (nbSq > 0.0 && segmentCrossesTriangle(a[i], a[(i + 1) % 3], b, nb, crossing))
        {
            onA = onB = crossing;
            return 0.0;
        }
        if (naSq > 0.0 && segmentCrossesTriangle(b[i], b[(i + 1) % 3], a, na, crossing))
        {
            onA = onB = crossing;
            return 0.0;
        }
    }

    // Otherwise the closest pair is edge-edge or vertex-face.
    double best = std::numeric_limits<double>::infinity();
    Vec3 p, q;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
        {
            const double d =
                segmentSegmentClosestPoints(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3], p, q);
            if (d < best)
            {
                best = d;
                onA = p;
                onB = q;
            }
        }
    Vec3 foot;
    for (int i = 0; i < 3; ++i)
    {
        if (nbSq > 0.0 && projectsInside(a[i], b, nb, nbSq, foot))
        {
            const double d = (a[i] - foot).norm();
            if (d < best)
            {
                best = d;
                onA = a[i];
                onB = foot;
            }
        }
        if (naSq > 0.0 && projectsInside(b[i], a, na, naSq, foot))
        {
            const double d = (b[i] - foot).norm();
            if (d < best)
            {
                best = d;
                onA = foot;
                onB = b[i];
            }
        }
    }
    return best;
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3 t[3])
{
    const Vec3 normal = (t[1] - t[0]).cross(t[2] - t[0]);
    const double normalSq = normal.squaredNorm();
    Vec3 foot;
    if (normalSq > 0.0 && projectsInside(p, t, normal, normalSq, foot))
        return foot;
    double best = std::numeric_limits<double>::infinity();
    Vec3 closest = t[0];
    for (int i = 0; i < 3; ++i)
    {
        Vec3 onEdge, onPoint;
        const double d = segmentSegmentClosestPoints(t[i], t[(i + 1) % 3], p, p, onEdge, onPoint);
        if (d < best)
        {
            best = d;
            closest = onEdge;
        }
    }
    return closest;
}

} // namespace simox::collision
