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
    Prismatic
};

SIMOX_CORE_EXPORT const char* toString(JointType type);

} // namespace simox::model
