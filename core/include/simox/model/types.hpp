#pragma once

#include <simox/core/export.hpp>

#include <cstdint>

namespace simox::model
{

/// Index of a node in RobotModel::nodes() (preorder: a parent comes before its children).
using NodeIndex = std::int32_t;
/// Index of a joint value in RobotData::q (one per movable node).
using JointIndex = std::int32_t;

constexpr std::int32_t kNoIndex = -1;

enum class JointType : std::uint8_t
{
    Fixed,
    Revolute,
    Prismatic,
    /// Motion in the plane normal to the axis: x, y (mm, along the plane's basis) then the angle
    /// about the axis (URDF planar). nq = nv = 3.
    Planar,
    /// Any rotation about the node origin (MJCF ball): a unit quaternion w, x, y, z. nq 4, nv 3.
    Spherical,
    /// Any rigid motion (URDF floating, MJCF free): x, y, z (mm) then a unit quaternion
    /// w, x, y, z. nq 7, nv 6.
    Free
};

SIMOX_CORE_EXPORT const char* toString(JointType type);

} // namespace simox::model
