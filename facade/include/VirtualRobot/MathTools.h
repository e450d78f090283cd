#pragma once
// The manual's MathTools (namespace VirtualRobot::MathTools): planes, contact points and 2D
// convex hulls as the stability computations (manual 3.2.9) use them. Float, millimetres.
// Shared by the IK and collision modules: extend additively.

#include <Eigen/Core>
#include <Eigen/Geometry> // cross products in MathTools.cpp
#include <memory>
#include <VirtualRobot/export.h>
#include <vector>

namespace VirtualRobot
{
namespace MathTools
{

/// The plane through `p` with unit normal `n`.
struct SIMOX_FACADE_EXPORT Plane
{
    Plane();
    Plane(const Eigen::Vector3f& point, const Eigen::Vector3f& normal);
    Eigen::Vector3f p;
    Eigen::Vector3f n;
};

/// The floor: z = 0 with normal +z.
SIMOX_FACADE_EXPORT Plane getFloorPlane();

/// A point of contact (global, mm) with the contact normal and a force (0 when unknown).
struct ContactPoint
{
    Eigen::Vector3f p = Eigen::Vector3f::Zero();
    Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
    float force = 0.0f;
};

/// A 2D segment, the indices of its end points in the hull's vertex list.
struct Segment2D
{
    int id1 = 0;
    int id2 = 0;
};

/// A 2D convex polygon: vertices counter-clockwise, segments (i, i+1) closing the loop.
struct ConvexHull2D
{
    std::vector<Eigen::Vector2f> vertices;
    std::vector<Segment2D> segments;
};
using ConvexHull2DPtr = std::shared_ptr<ConvexHull2D>;

/// Signed distance of `point` from the plane (positive on the normal's side).
SIMOX_FACADE_EXPORT float getDistancePointPlane(const Eigen::Vector3f& point, const Plane& plane);
/// The closest point of the plane.
SIMOX_FACADE_EXPORT Eigen::Vector3f projectPointToPlane(const Eigen::Vector3f& point, const Plane& plane);
/// Coordinates of the projection in the plane's frame: x is the world x axis projected into the
/// plane (the world y axis when x is the normal), y = n x x. For the floor this is (x, y).
SIMOX_FACADE_EXPORT Eigen::Vector2f projectPointToPlane2D(const Eigen::Vector3f& point, const Plane& plane);

/// The convex hull of 2D points (Andrew's monotone chain, collinear points dropped). Null with
/// fewer than 3 points or when all points are collinear.
SIMOX_FACADE_EXPORT ConvexHull2DPtr createConvexHull2D(const std::vector<Eigen::Vector2f>& points);
/// The mean of the hull's vertices (Simox's centre); zero for an empty or null hull.
SIMOX_FACADE_EXPORT Eigen::Vector2f getConvexHullCenter(const ConvexHull2DPtr& hull);
/// True when `point` lies inside or on the border of the hull.
SIMOX_FACADE_EXPORT bool isInside(const Eigen::Vector2f& point, const ConvexHull2DPtr& hull);
/// Distance of `point` to the infinite line through segment `s` of the hull.
SIMOX_FACADE_EXPORT float distanceToSegmentLine(const Eigen::Vector2f& point, const ConvexHull2D& hull,
                                              const Segment2D& s);

} // namespace MathTools
} // namespace VirtualRobot
