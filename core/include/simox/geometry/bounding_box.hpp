#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <Eigen/Geometry>

#include <array>
#include <limits>
#include <vector>

namespace simox::geometry
{

/// An axis-aligned box. Default-constructed it is empty (min > max), so extend() works from it.
struct SIMOX_CORE_EXPORT AxisAlignedBox
{
    Eigen::Vector3f min = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f max = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());

    bool empty() const { return (min.array() > max.array()).any(); }
    void extend(const Eigen::Vector3f& point);
    void extend(const AxisAlignedBox& other);
    Eigen::Vector3f center() const { return 0.5f * (min + max); }
    /// Edge lengths (x, y, z); zero for an empty box.
    Eigen::Vector3f extents() const;
    bool contains(const Eigen::Vector3f& point, float tolerance = 0.0f) const;
    std::array<Eigen::Vector3f, 8> corners() const;
    /// The axis-aligned box around this box mapped by `pose`.
    AxisAlignedBox transformed(const Eigen::Isometry3f& pose) const;
    /// The box as a closed 12-triangle mesh with 8 vertices (boundingbox="true" in Simox files).
    TriMesh toMesh() const;
};

using AABB = AxisAlignedBox;

/// An oriented box: the columns of `axes` are its unit edge directions (a rotation).
struct SIMOX_CORE_EXPORT OrientedBox
{
    Eigen::Vector3f center = Eigen::Vector3f::Zero();
    Eigen::Matrix3f axes = Eigen::Matrix3f::Identity();
    Eigen::Vector3f halfExtents = Eigen::Vector3f::Zero();

    bool contains(const Eigen::Vector3f& point, float tolerance = 0.0f) const;
    std::array<Eigen::Vector3f, 8> corners() const;
    float volume() const { return 8.0f * halfExtents.prod(); }
};

using OBB = OrientedBox;

SIMOX_CORE_EXPORT AxisAlignedBox computeAABB(const TriMesh& mesh);
SIMOX_CORE_EXPORT AxisAlignedBox computeAABB(const std::vector<Eigen::Vector3f>& points);

/// A tight oriented box: principal axes of the points' convex hull (of the points themselves when
/// they are flat), compared with the axis-aligned box, whichever has less volume.
SIMOX_CORE_EXPORT OrientedBox computeOBB(const std::vector<Eigen::Vector3f>& points);
SIMOX_CORE_EXPORT OrientedBox computeOBB(const TriMesh& mesh);

} // namespace simox::geometry
