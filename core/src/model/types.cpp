#include <simox/model/joint.hpp>
#include <simox/model/sensor.hpp>
#include <simox/model/types.hpp>

#include <simox/core/exception.hpp>

#include <cmath>
#include <string>

namespace simox::model
{

const char* toString(JointType type)
{
    switch (type)
    {
    case JointType::Fixed:
        return "fixed";
    case JointType::Revolute:
        return "revolute";
    case JointType::Prismatic:
        return "prismatic";
    case JointType::Planar:
        return "planar";
    case JointType::Spherical:
        return "spherical";
    case JointType::Free:
        return "free";
    }
    return "fixed";
}

const char* toString(SensorSpec::Type type)
{
    switch (type)
    {
    case SensorSpec::Type::Position:
        return "position";
    case SensorSpec::Type::Camera:
        return "camera";
    case SensorSpec::Type::ForceTorque:
        return "forcetorque";
    case SensorSpec::Type::Contact:
        return "contact";
    }
    return "position";
}

double applyJointLimits(const Joint& joint, double value)
{
    if (joint.type == JointType::Fixed)
        return 0.0;
    SIMOX_THROW_IF(isMultiDof(joint.type), std::string("applyJointLimits: a ") + toString(joint.type) +
                                               " joint has several values; use normalizeConfiguration");
    const JointLimits& l = joint.limits;
    if (std::isnan(value))
        return (l.lo + l.hi) * 0.5;
    return limitJointValue(value, l.lo, l.hi, joint.type == JointType::Revolute && l.limitless);
}

} // namespace simox::model
