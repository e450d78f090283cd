#pragma once

#include <simox/math/pose.hpp>
#include <simox/model/geometry_spec.hpp>
#include <simox/model/joint.hpp>
#include <simox/model/physics.hpp>
#include <simox/model/types.hpp>

#include <string>
#include <vector>

namespace simox::model
{

/// What the file said a node is (<RobotNode>, <JointNode>, ...); only used for validation.
enum class NodeKind : std::uint8_t
{
    Generic,
    JointOnly,      ///< <JointNode>: no visualization or collision model
    Transformation, ///< <TransformationNode>: no visualization or collision model
    Body            ///< <BodyNode>: identity transform
};

/// One frame of the kinematic tree. Constant once the model is built.
///
/// global(node) = global(parent) * localTransform * motion(joint, q + offset)
struct Node
{
    std::string name;
    NodeKind kind = NodeKind::Generic;
    NodeIndex parent = kNoIndex;
    std::vector<NodeIndex> children;
    /// One past the last node of this node's subtree: the subtree is [self, subtreeEnd).
    NodeIndex subtreeEnd = kNoIndex;
    Pose localTransform = Pose::Identity();
    Joint joint;
    /// Index of the joint's first value in RobotData::q (it has joint.nq() of them), kNoIndex when fixed.
    JointIndex jointIndex = kNoIndex;
    /// Index of the joint's first degree of freedom (joint.nv() of them, Pinocchio's idx_v).
    JointIndex velocityIndex = kNoIndex;
    GeometrySpec visualization;
    GeometrySpec collision;
    CoordinateAxisSpec coordinateAxis;
    Physics physics;
    /// Where the node was defined, for messages ("" / 0 when built in code).
    std::string sourceFile;
    int sourceLine = 0;
};

} // namespace simox::model
