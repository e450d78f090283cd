#pragma once
// Forward kinematics as free functions over (model, data): the result lands in data. Every
// function checks on entry that data.q has model.nq() values and data.globalPoses one pose per
// node, and throws simox::Exception saying "expected N, got M" otherwise.

#include <simox/core/export.hpp>
#include <simox/model/robot_data.hpp>

#include <Eigen/Core>

#include <vector>

namespace simox::model
{

/// The motion of a revolute or prismatic joint at value q (offset included); multi-DoF joints
/// take all their values (joint_configuration.hpp's jointMotion).
SIMOX_CORE_EXPORT Pose jointMotion(const Joint& joint, double q);

/// Recomputes every node's global pose from data.q and data.basePose (a data without poses yet
/// gets one per node).
SIMOX_CORE_EXPORT void forwardKinematics(const RobotModel& model, RobotData& data);

/// Recomputes the poses of `node` and its subtree (the parent's pose must be current).
SIMOX_CORE_EXPORT void updateSubtree(const RobotModel& model, RobotData& data, NodeIndex node);

/// Sets one joint (limits applied unless data.enforceJointLimits is false, propagations
/// followed) and updates the affected subtrees. Setting a fixed node does nothing; a planar,
/// spherical or free joint is refused (it has several values: setJointConfiguration).
SIMOX_CORE_EXPORT void setJointValue(const RobotModel& model, RobotData& data, NodeIndex node, double value);

/// Sets all values of one joint (joint.nq() of them, joint_configuration.hpp's layout; a
/// quaternion is normalised, a non-finite value or a zero quaternion refused) and updates its
/// subtree. For a revolute or prismatic joint the same as setJointValue.
SIMOX_CORE_EXPORT void setJointConfiguration(const RobotModel& model, RobotData& data, NodeIndex node,
                                             const Eigen::Ref<const Eigen::VectorXd>& values);

/// Sets several joints, then updates the smallest set of subtrees that covers them. `values`
/// holds one value per node, except joint.nq() for a planar, spherical or free joint (checked;
/// a refused call changes nothing).
SIMOX_CORE_EXPORT void setJointValues(const RobotModel& model, RobotData& data,
                                      const std::vector<NodeIndex>& nodes, const Eigen::VectorXd& values);

/// The joint value of a node (0 for fixed nodes; a multi-DoF joint's first value).
inline double jointValue(const RobotModel& model, const RobotData& data, NodeIndex node)
{
    const JointIndex j = model.node(node).jointIndex;
    return j == kNoIndex ? 0.0 : data.q[j];
}

/// Sets the base pose and recomputes all poses.
SIMOX_CORE_EXPORT void setBasePose(const RobotModel& model, RobotData& data, const Pose& basePose);

} // namespace simox::model
