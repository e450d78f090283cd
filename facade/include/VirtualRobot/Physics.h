#pragma once

#include <Eigen/Core>
#include <VirtualRobot/export.h>
#include <simox/model/physics.hpp>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// Mass properties and simulation hints of a scene object, in the manual's float types
/// (SceneObject::Physics). Converts to and from the engine's simox::model::Physics.
struct SIMOX_FACADE_EXPORT Physics
{
    enum CoMLocation
    {
        eCustom,
        eVisuBBoxCenter
    };
    enum SimulationType
    {
        eStatic,
        eKinematic,
        eDynamic,
        eUnknown
    };

    float massKg = 0.0f;
    CoMLocation comLocation = eVisuBBoxCenter;
    /// CoM in the owner's frame, mm.
    Eigen::Vector3f localCoM = Eigen::Vector3f::Zero();
    /// Inertia about the CoM, kg m^2.
    Eigen::Matrix3f inertiaMatrix = Eigen::Matrix3f::Identity();
    SimulationType simType = eUnknown;
    std::vector<std::string> ignoreCollisions;
    float friction = -1.0f; ///< -1: the engine's default

    Physics() = default;
    explicit Physics(const simox::model::Physics& engine);
    simox::model::Physics toEngine() const;

    bool isSet() const { return massKg > 0.0f; }
    std::string toString() const;
};

} // namespace VirtualRobot
