#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace simox::model
{

/// Mass properties and simulation hints of a node or object (<Physics>).
struct Physics
{
    enum class CoMLocation
    {
        VisualizationBBoxCenter, ///< centre of the collision (else visual) mesh's bounding box
        Joint,                   ///< given in the node frame, like Custom
        Custom
    };
    enum class SimulationType
    {
        Unknown,
        Dynamic,
        Static,
        Kinematic
    };

    double massKg = 0.0;
    CoMLocation comLocation = CoMLocation::VisualizationBBoxCenter;
    /// CoM in the node frame (after joint motion), mm. For VisualizationBBoxCenter it is filled in
    /// from the mesh when the model is built (origin when there is no mesh).
    Eigen::Vector3d localCoM = Eigen::Vector3d::Zero();
    /// Inertia about the CoM, kg m^2. A zero matrix in the file means "compute from the mesh".
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
    bool inertiaGiven = false;
    std::vector<std::string> ignoreCollision;
    SimulationType simulationType = SimulationType::Unknown;
    double friction = -1.0; ///< -1: the engine's default
    /// True when the file had a <Physics> tag (controls which defaults apply).
    bool specified = false;
};

} // namespace simox::model
