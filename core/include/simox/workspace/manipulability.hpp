#pragma once
// Manipulability measures of a node set at a configuration (spec simox-algorithms.md 1.9):
// Yoshikawa's product of singular values or the inverse condition number of the TCP-frame
// Jacobian (position rows in m, rotation rows times 0.15), with the optional joint-limit penalty,
// and the extended, joint-limit-weighted measure over the 64 direction quadrants.

#include <simox/core/export.hpp>
#include <simox/kinematics/jacobian.hpp>

#include <Eigen/Core>

#include <string>

namespace simox::workspace
{

enum class ManipulabilityIndex : std::uint8_t
{
    MultiplySV,  ///< prod sigma_i = sqrt(det(J J^T))
    MinMaxRatio  ///< sigma_min / sigma_max (the default)
};

struct ManipulabilityOptions
{
    ManipulabilityIndex index = ManipulabilityIndex::MinMaxRatio;
    double penalizeRotationFactor = 0.15;
    /// Only the largest k singular values (-1: all).
    int considerFirstSV = -1;
    bool penalizeJointLimits = false;
    double jointLimitsK = 50.0;
    /// The extended measure (PoseQualityExtendedManipulability_JLWeightsQuadrants).
    bool extended = false;
};

/// Simox's measure name for the options ("PoseQualityManipulability" or the extended one).
SIMOX_CORE_EXPORT std::string manipulabilityMeasureName(const ManipulabilityOptions& options);

/// The 6 x n Jacobian Simox's measures use: in the TCP frame, position rows in m, rotation rows
/// times options.penalizeRotationFactor.
SIMOX_CORE_EXPORT void manipulabilityJacobian(const model::RobotModel& model, const model::RobotData& data,
                                              const kinematics::JointGroup& group, model::NodeIndex tcp,
                                              double penalizeRotationFactor, Eigen::MatrixXd& out);

/// The index of `jacobian` (the measure's own SVD rule, no joint-limit terms).
SIMOX_CORE_EXPORT double manipulabilityIndex(const Eigen::MatrixXd& jacobian, ManipulabilityIndex index,
                                             int considerFirstSV = -1);

/// The joint-limit penalty factor 1 - exp(-k P), P = prod (q - lo)(hi - q) / (hi - lo)^2.
SIMOX_CORE_EXPORT double jointLimitPenalty(const Eigen::VectorXd& q, const Eigen::VectorXd& lo,
                                           const Eigen::VectorXd& hi, double k);

/// The extended measure's per-joint weight |(hi-lo)^2 (2q-hi-lo) / (4 (hi-q)^2 (q-lo)^2)| (1e10 at a limit).
SIMOX_CORE_EXPORT double jointLimitGradientWeight(double q, double lo, double hi);

/// The measure at data's configuration of the group's joints.
SIMOX_CORE_EXPORT double manipulability(const model::RobotModel& model, const model::RobotData& data,
                                        const kinematics::JointGroup& group, model::NodeIndex tcp,
                                        const ManipulabilityOptions& options);

/// The extended measure for a given Jacobian and joint values (min over the 64 quadrants).
SIMOX_CORE_EXPORT double extendedManipulability(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                                ManipulabilityIndex index);

} // namespace simox::workspace
