#pragma once

#include <simox/model/types.hpp>

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace simox::model
{

/// Position limits: radians for revolute joints, millimetres for prismatic ones.
struct JointLimits
{
    double lo = -M_PI;
    double hi = M_PI;
    /// The joint wraps around (a full turn); values outside [lo, hi] are wrapped, not clamped.
    bool limitless = false;
};

/// "Whenever this joint is set to q, set `targetName` to q * factor" (<PropagateJointValue>).
struct JointPropagation
{
    std::string targetName;
    NodeIndex target = kNoIndex; ///< resolved when the model is built
    double factor = 1.0;
};

/// The motion a node applies after its fixed transform.
struct Joint
{
    JointType type = JointType::Fixed;
    /// Revolute: the unit rotation axis. Prismatic: the translation direction, as written
    /// (Simox does not normalise it; the displacement is (q + offset) * axis).
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    /// Added to the joint value inside the kinematics: q_eff = q + offset.
    double offset = 0.0;
    JointLimits limits;
    double initialValue = 0.0;
    double maxVelocity = -1.0;     ///< m/s or rad/s; -1 unset
    double maxAcceleration = -1.0; ///< m/s^2 or rad/s^2; -1 unset
    double maxTorque = -1.0;       ///< N m; -1 unset
    std::vector<JointPropagation> propagations;
    /// Prismatic only (<ScaleVisualization>): the visual is scaled by 1 + factor_i * s.
    bool scalesVisualization = false;
    Eigen::Vector3d visualizationScaleFactor = Eigen::Vector3d::Zero();

    bool isMovable() const { return type != JointType::Fixed; }
};

/// Applies limits as Simox does: clamps into [lo, hi], or wraps a limitless joint.
SIMOX_CORE_EXPORT double applyJointLimits(const Joint& joint, double value);

} // namespace simox::model
