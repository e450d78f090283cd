#pragma once
// Analytic Jacobians, task errors and joint groups as free functions over (model, data).
// Units: mm and rad; rows x, y, z, then wx, wy, wz (Simox's order).

#include <simox/core/export.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace simox::kinematics
{

using model::NodeIndex;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Simox's CartesianSelection bit mask: which rows of a TCP's Jacobian and error are used.
enum CartesianSelection : unsigned
{
    X = 1,
    Y = 2,
    Z = 4,
    Position = 7,
    Orientation = 8,
    All = 15
};

/// Number of rows a selection produces (one per position axis, three for orientation).
SIMOX_CORE_EXPORT int selectedRowCount(unsigned selection);

/// Joints that an algorithm moves, with what it needs precomputed so that setting values and
/// updating poses allocates nothing. Nodes may be fixed (their columns stay zero).
///
/// The group's values are one per column: a revolute, prismatic or fixed node has one column, a
/// planar, spherical or free joint joint.nv() columns, its chart (joint_configuration.hpp:
/// translations in mm, a rotation as its rotation vector), so that solvers add steps to values
/// and the Jacobian is the derivative by exactly these values. For groups without multi-DoF
/// joints (every Simox XML robot) columns and nodes coincide.
struct SIMOX_CORE_EXPORT JointGroup
{
    std::vector<NodeIndex> nodes;      ///< in the caller's order
    std::vector<model::JointIndex> qIndex; ///< data.q index per node (kNoIndex when fixed)
    std::vector<Eigen::Index> column;  ///< first column per node
    std::vector<model::JointType> type; ///< joint type per node
    /// Limits per column (0, 0 for fixed nodes; -inf, inf for a multi-DoF joint's translations;
    /// -pi, pi for each rotation-vector component, which reaches every rotation).
    Eigen::VectorXd lo, hi;
    /// Columns whose values wrap: revolute joints whose range spans a full turn or that are
    /// limitless, and planar joints' angles.
    std::vector<bool> wraps;
    bool hasMultiDof = false;          ///< some node has more than one column
    /// First column of each rotation vector (spherical and free joints): clampToLimits brings
    /// it back to an angle within [0, pi], the same rotation.
    std::vector<Eigen::Index> rotationColumns;
    /// Smallest set of subtree roots covering the movable nodes (for the pose update).
    std::vector<NodeIndex> updateRoots;
    bool hasPropagation = false;       ///< then setValues falls back to model::setJointValues

    /// One node of the update ranges, prepared for a cheap pose update: the local rotation as a
    /// signed column permutation when it is one (DH frames: rotations by 0 or +-90 degrees), the
    /// joint motion as a mix of two columns for axis-aligned revolute joints.
    struct UpdateStep
    {
        Eigen::Matrix3d rotation;      ///< local rotation (used when permutation[0] < 0)
        Eigen::Vector3d translation;   ///< local translation
        Eigen::Vector3d axis;          ///< joint axis (general revolute, prismatic)
        double offset = 0.0;
        NodeIndex node = model::kNoIndex;
        NodeIndex parent = model::kNoIndex; ///< kNoIndex: the base pose
        model::JointIndex q = model::kNoIndex;
        std::int8_t permutation[3] = {-1, -1, -1}; ///< column j of the local rotation is +-e_permutation[j]
        double permutationSign[3] = {1.0, 1.0, 1.0};
        /// General: a multi-DoF joint, multiDofJoints[general]'s motion at its data.q values.
        enum class Motion : std::uint8_t { Fixed, AxisAligned, Revolute, Prismatic, General } motion = Motion::Fixed;
        std::int16_t general = -1;
        std::int8_t first = 0, second = 1; ///< AxisAligned: the columns the rotation mixes
        double sign = 1.0;                 ///< AxisAligned: -1 for a negative axis
    };
    std::vector<UpdateStep> updateSteps; ///< preorder, parents before children
    std::vector<model::Joint> multiDofJoints; ///< the joints of General update steps

    JointGroup() = default;
    JointGroup(const model::RobotModel& model, std::vector<NodeIndex> nodes);
    /// Number of columns (values).
    Eigen::Index size() const { return lo.size(); }
    /// Number of columns of nodes[i]: 1, or its multi-DoF joint's nv.
    Eigen::Index width(std::size_t i) const { return (i + 1 < nodes.size() ? column[i + 1] : size()) - column[i]; }

    /// The current values (0 for fixed nodes).
    void getValues(const model::RobotData& data, Eigen::VectorXd& out) const;
    /// Sets the values (limits applied as data.enforceJointLimits says) and updates the poses.
    /// Throws simox::Exception ("expected N, got M") when values, data.q or data.globalPoses
    /// do not have the group's and the model's sizes.
    void setValues(const model::RobotModel& model, model::RobotData& data, const Eigen::VectorXd& values) const;
    /// The group's values in model::setJointValues' layout (a multi-DoF joint's chart turned
    /// into its nq configuration values).
    Eigen::VectorXd configurationValues(const model::RobotModel& model, const Eigen::VectorXd& values) const;
    /// A rotation vector longer than pi is the same rotation as a shorter one the other way:
    /// replaces it by that one (angle within [0, pi]). Nothing else changes.
    void wrapRotationVectors(Eigen::VectorXd& values) const;
    /// wrapRotationVectors, then model::limitJointValue per joint: wrapping joints (model::coversFullTurn) are moved by
    /// whole turns first, then every value is clamped.
    void clampToLimits(Eigen::VectorXd& values) const;
    /// True when every value lies within its limits (wrapping joints: up to a multiple of 2 pi).
    bool withinLimits(const Eigen::VectorXd& values, double tolerance = 1e-9) const;
};

/// 6 x n Jacobian of the frame `tcp` in world coordinates, one column per group value:
/// revolute a x (p_tcp - p_joint) over a, prismatic (R axis) over 0, zero when the node does not
/// move the tcp (not an ancestor) or is fixed; a multi-DoF joint's columns are the derivatives by
/// its chart values (a rotation vector's through so3LeftJacobian). `out` must have 6 rows and group.size() columns.
/// Checked on entry (simox::Exception, "expected N, got M"): the sizes of `out` and of
/// data.globalPoses (the model's node count), and that `tcp` is a node of the model.
SIMOX_CORE_EXPORT void computeJacobian(const model::RobotModel& model, const model::RobotData& data,
                                       const JointGroup& group, NodeIndex tcp, Eigen::Ref<Eigen::MatrixXd> out);

/// 3 x n position Jacobian of a point (global, mm) rigidly attached to `body`. Checks its
/// arguments as computeJacobian does (`out` 3 x group.size()).
SIMOX_CORE_EXPORT void computePointJacobian(const model::RobotModel& model, const model::RobotData& data,
                                            const JointGroup& group, NodeIndex body,
                                            const Eigen::Vector3d& pointGlobal,
                                            Eigen::Ref<Eigen::MatrixXd> out);

/// One TCP of a stacked Jacobian.
struct JacobianTarget
{
    NodeIndex tcp = model::kNoIndex;
    unsigned selection = All;
};

/// Scratch space a caller owns, so repeated calls allocate nothing once sized.
struct JacobianWorkspace
{
    Eigen::MatrixXd full; ///< 6 x n per TCP
};

/// The Jacobians of several TCPs, rows selected per TCP and stacked in order. When `frame` is
/// given, all rows are expressed in that node's frame. `out` is resized only when its size differs.
SIMOX_CORE_EXPORT void computeJacobian(const model::RobotModel& model, const model::RobotData& data,
                                       const JointGroup& group, const std::vector<JacobianTarget>& targets,
                                       JacobianWorkspace& workspace, Eigen::MatrixXd& out,
                                       NodeIndex frame = model::kNoIndex);

/// Simox's task error (always world coordinates): position p_goal - p, orientation the rotation
/// vector (axis * angle, angle in [0, pi]) of R_goal R^T.
SIMOX_CORE_EXPORT Vector6d poseError(const Pose& current, const Pose& goal);

/// The rows of poseError chosen by `selection`, in Jacobian row order.
SIMOX_CORE_EXPORT void selectRows(const Vector6d& error, unsigned selection, Eigen::Ref<Eigen::VectorXd> out);

/// Angle (rad) of R_a^T R_b, robust near 0 and pi (math::rotationAngleBetween).
inline double rotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b)
{
    return math::rotationAngleBetween(a, b);
}

} // namespace simox::kinematics
