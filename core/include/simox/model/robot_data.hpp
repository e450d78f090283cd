#pragma once

#include <simox/core/export.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_model.hpp>

#include <Eigen/Core>

#include <vector>

namespace simox::model
{

/// Everything about a robot that changes with its configuration: joint values and poses.
///
/// Cheap to copy; one per thread or per hypothesis. Consistent after every call of the
/// kinematics functions (they update the poses they affect).
struct SIMOX_CORE_EXPORT RobotData
{
    /// Joint values in RobotModel::jointNodes() order (rad or mm).
    Eigen::VectorXd q;
    /// Global pose of every node, in RobotModel::nodes() order.
    std::vector<Pose> globalPoses;
    /// Pose of the robot's base in the world (the root node's parent frame).
    Pose basePose = Pose::Identity();
    /// Clamp (or wrap) values to the joint limits when they are set.
    bool enforceJointLimits = true;

    RobotData() = default;
    /// Joint values at their initial values, poses computed.
    explicit RobotData(const RobotModel& model);

    const Pose& globalPose(NodeIndex node) const { return globalPoses[static_cast<std::size_t>(node)]; }
};

} // namespace simox::model
