#pragma once

#include <simox/math/pose.hpp>
#include <simox/model/geometry_spec.hpp>
#include <simox/model/types.hpp>

#include <string>

namespace simox::model
{

/// A sensor frame hanging on a node, after the node's joint motion (<Sensor>).
struct SensorSpec
{
    enum class Type
    {
        Position,
        Camera,
        ForceTorque,
        Contact
    };

    std::string name;
    Type type = Type::Position;
    NodeIndex node = kNoIndex;
    Pose localTransform = Pose::Identity();
    GeometrySpec visualization;
};

SIMOX_CORE_EXPORT const char* toString(SensorSpec::Type type);

} // namespace simox::model
