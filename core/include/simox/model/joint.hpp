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

/// Values a joint of this type holds in RobotData::q (Pinocchio's nq).
constexpr int configurationSize(JointType type)
{
    switch (type)
    {
    case JointType::Fixed:
        return 0;
    case JointType::Revolute:
    case JointType::Prismatic:
        return 1;
    case JointType::Planar:
        return 3;
    case JointType::Spherical:
        return 4;
    case JointType::Free:
        return 7;
    }
    return 0;
}

/// Degrees of freedom of a joint of this type: its velocity and Jacobian columns (Pinocchio's nv).
constexpr int tangentSize(JointType type)
{
    switch (type)
    {
    case JointType::Fixed:
        return 0;
    case JointType::Revolute:
    case JointType::Prismatic:
        return 1;
    case JointType::Planar:
    case JointType::Spherical:
        return 3;
    case JointType::Free:
        return 6;
    }
    return 0;
}

/// Planar, spherical and free joints: more than one value, no scalar limits, no propagation.
constexpr bool isMultiDof(JointType type)
{
    return type == JointType::Planar || type == JointType::Spherical || type == JointType::Free;
}

/// The motion a node applies after its fixed transform.
struct Joint
{
    JointType type = JointType::Fixed;
    /// The joint's own name where the file names joints apart from nodes (a URDF <joint>, an
    /// MJCF <joint>); "" for Simox XML, whose joints are called like their nodes.
    std::string name;
    /// Revolute: the unit rotation axis. Prismatic: the translation direction, as written
    /// (Simox does not normalise it; the displacement is (q + offset) * axis). Planar: the unit
    /// normal of the plane (the rotation axis). Unused by spherical and free joints.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    /// Added to the joint value inside the kinematics: q_eff = q + offset.
    double offset = 0.0;
    /// Revolute and prismatic joints only; multi-DoF joints are unbounded (a planar angle wraps).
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
    int nq() const { return configurationSize(type); }
    int nv() const { return tangentSize(type); }
};

// The one joint-limit rule of the library. Every caller (setting joint values, the joint groups
// of the kinematics, the IK solvers) goes through limitJointValue; they differ only in which
// joints they let wrap (applyJointLimits: limitless ones, as Simox; searches: coversFullTurn).

/// Moves `value` by the smallest whole number of turns (2 pi) that brings it to lo (from below)
/// or to hi (from above); a value within [lo, hi], NaN and the infinities are returned as they are.
inline double wrapTowardsLimits(double value, double lo, double hi)
{
    constexpr double kTurn = 2.0 * M_PI;
    if (!std::isfinite(value))
        return value;
    if (value < lo)
        return value + kTurn * std::ceil((lo - value) / kTurn);
    if (value > hi)
        return value - kTurn * std::ceil((value - hi) / kTurn);
    return value;
}

/// A joint value within [lo, hi]: a wrapping joint is first moved by whole turns
/// (wrapTowardsLimits), then every value is clamped. NaN stays NaN (callers that refuse or
/// replace it do so themselves); +-infinity become hi / lo.
inline double limitJointValue(double value, double lo, double hi, bool wraps)
{
    if (wraps)
        value = wrapTowardsLimits(value, lo, hi);
    return value < lo ? lo : (value > hi ? hi : value);
}

/// A revolute joint that is limitless or whose range spans a full turn (to 1e-9 rad): every
/// angle has an equivalent within its limits, so searches (IK, JointGroup::clampToLimits) wrap it.
inline bool coversFullTurn(const Joint& joint)
{
    return joint.type == JointType::Revolute &&
           (joint.limits.limitless || joint.limits.hi - joint.limits.lo >= 2.0 * M_PI - 1e-9);
}

/// Whether `value` is allowed as it is, with nothing to wrap or clamp: a limitless revolute joint
/// takes any finite angle, every other joint a value within [lo, hi]; NaN never is.
inline bool withinJointLimits(const Joint& joint, double value)
{
    if (std::isnan(value))
        return false;
    if (joint.type == JointType::Revolute && joint.limits.limitless)
        return std::isfinite(value);
    return value >= joint.limits.lo && value <= joint.limits.hi;
}

/// Applies limits as Simox does when a value is set: a fixed joint is 0, NaN becomes the middle
/// of the range, a limitless revolute joint wraps, every other joint is clamped (limitJointValue).
SIMOX_CORE_EXPORT double applyJointLimits(const Joint& joint, double value);

} // namespace simox::model
