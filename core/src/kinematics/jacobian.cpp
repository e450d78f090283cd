#include "../model/argument_checks.hpp"
#include "../model/sin_cos.hpp"

#include <simox/kinematics/jacobian.hpp>
#include <simox/model/joint_configuration.hpp>
#include <simox/model/kinematics.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace simox::kinematics
{

int selectedRowCount(unsigned selection)
{
    return ((selection & X) ? 1 : 0) + ((selection & Y) ? 1 : 0) + ((selection & Z) ? 1 : 0) +
           ((selection & Orientation) ? 3 : 0);
}

namespace
{

// Entries this close to 0 or +-1 are taken as exact (cos(pi/2) = 6e-17 in double): the
// difference is below the rounding of the products it replaces.
constexpr double kExactTolerance = 1e-15;

JointGroup::UpdateStep makeUpdateStep(const model::RobotModel& model, NodeIndex index)
{
    const model::Node& node = model.node(index);
    JointGroup::UpdateStep step;
    step.node = index;
    step.parent = node.parent;
    step.q = node.jointIndex;
    step.rotation = node.localTransform.linear();
    step.translation = node.localTransform.translation();
    step.axis = node.joint.axis;
    step.offset = node.joint.offset;
    bool permutation = true;
    for (int j = 0; j < 3 && permutation; ++j)
    {
        int row = -1;
        for (int r = 0; r < 3; ++r)
        {
            const double v = step.rotation(r, j);
            if (std::abs(std::abs(v) - 1.0) <= kExactTolerance && row < 0)
                row = r;
            else if (std::abs(v) > kExactTolerance)
                permutation = false;
        }
        if (row < 0)
            permutation = false;
        else
        {
            step.permutation[j] = static_cast<std::int8_t>(row);
            step.permutationSign[j] = step.rotation(row, j) < 0.0 ? -1.0 : 1.0;
        }
    }
    if (!permutation)
        step.permutation[0] = -1;
    using Motion = JointGroup::UpdateStep::Motion;
    const Eigen::Vector3d& a = node.joint.axis;
    switch (node.joint.type)
    {
    case model::JointType::Fixed:
        step.motion = Motion::Fixed;
        break;
    case model::JointType::Prismatic:
        step.motion = Motion::Prismatic;
        break;
    case model::JointType::Planar:
    case model::JointType::Spherical:
    case model::JointType::Free:
        step.motion = Motion::General; // the caller sets `general`
        break;
    case model::JointType::Revolute:
        step.motion = Motion::AxisAligned;
        // Same column pairs as the model's update: z mixes 0/1, x mixes 1/2, y mixes 2/0.
        if (a.x() == 0.0 && a.y() == 0.0)
            step.first = 0, step.second = 1, step.sign = a.z() < 0 ? -1.0 : 1.0;
        else if (a.y() == 0.0 && a.z() == 0.0)
            step.first = 1, step.second = 2, step.sign = a.x() < 0 ? -1.0 : 1.0;
        else if (a.x() == 0.0 && a.z() == 0.0)
            step.first = 2, step.second = 0, step.sign = a.y() < 0 ? -1.0 : 1.0;
        else
            step.motion = Motion::Revolute;
        break;
    }
    return step;
}

// global = parent * local * motion(q), with the shortcuts prepared in the step.
inline void applyUpdateStep(const JointGroup& group, const JointGroup::UpdateStep& step,
                            const model::RobotData& data, const Pose& parent, Pose& out)
{
    const auto P = parent.linear();
    if (step.permutation[0] >= 0)
    {
        for (int j = 0; j < 3; ++j)
            out.linear().col(j) = step.permutationSign[j] * P.col(step.permutation[j]);
    }
    else
    {
        out.linear().noalias() = P * step.rotation;
    }
    // DH-like frames have zero translation components: skip their columns (predictable branches).
    out.translation() = parent.translation();
    for (int k = 0; k < 3; ++k)
        if (step.translation[k] != 0.0)
            out.translation() += step.translation[k] * P.col(k);
    using Motion = JointGroup::UpdateStep::Motion;
    switch (step.motion)
    {
    case Motion::Fixed:
        return;
    case Motion::AxisAligned:
    {
        double s = 0.0, c = 1.0;
        model::detail::sinCos(data.q[step.q] + step.offset, s, c);
        s *= step.sign;
        const Eigen::Vector3d c0 = out.linear().col(step.first), c1 = out.linear().col(step.second);
        out.linear().col(step.first) = c * c0 + s * c1;
        out.linear().col(step.second) = c * c1 - s * c0;
        return;
    }
    case Motion::Revolute:
        out.linear() = out.linear() * Eigen::AngleAxisd(data.q[step.q] + step.offset, step.axis).toRotationMatrix();
        return;
    case Motion::Prismatic:
        out.translation() += out.linear() * (step.axis * (data.q[step.q] + step.offset));
        return;
    case Motion::General:
        out = out * model::jointMotion(group.multiDofJoints[static_cast<std::size_t>(step.general)],
                                       data.q.data() + step.q);
        return;
    }
}

} // namespace

JointGroup::JointGroup(const model::RobotModel& model, std::vector<NodeIndex> groupNodes)
    : nodes(std::move(groupNodes))
{
    qIndex.resize(nodes.size(), model::kNoIndex);
    column.resize(nodes.size(), 0);
    type.resize(nodes.size(), model::JointType::Fixed);
    Eigen::Index columns = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        SIMOX_THROW_IF(nodes[i] < 0 || static_cast<std::size_t>(nodes[i]) >= model.numberOfNodes(),
                              "JointGroup: node index " + std::to_string(nodes[i]) + " out of range");
        column[i] = columns;
        const model::Joint& joint = model.node(nodes[i]).joint;
        type[i] = joint.type;
        columns += model::isMultiDof(joint.type) ? joint.nv() : 1;
    }
    lo = Eigen::VectorXd::Zero(columns);
    hi = Eigen::VectorXd::Zero(columns);
    wraps.assign(static_cast<std::size_t>(columns), false);
    std::vector<NodeIndex> movable;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        const model::Node& node = model.node(nodes[i]);
        qIndex[i] = node.jointIndex;
        if (node.jointIndex == model::kNoIndex)
            continue;
        const Eigen::Index k = column[i];
        const double inf = std::numeric_limits<double>::infinity();
        switch (node.joint.type)
        {
        case model::JointType::Planar:
            lo.segment<2>(k).setConstant(-inf), hi.segment<2>(k).setConstant(inf);
            lo[k + 2] = -M_PI, hi[k + 2] = M_PI;
            wraps[static_cast<std::size_t>(k + 2)] = true;
            break;
        case model::JointType::Free:
            lo.segment<3>(k).setConstant(-inf), hi.segment<3>(k).setConstant(inf);
            lo.segment<3>(k + 3).setConstant(-M_PI), hi.segment<3>(k + 3).setConstant(M_PI);
            rotationColumns.push_back(k + 3);
            break;
        case model::JointType::Spherical:
            lo.segment<3>(k).setConstant(-M_PI), hi.segment<3>(k).setConstant(M_PI);
            rotationColumns.push_back(k);
            break;
        default:
            lo[k] = node.joint.limits.lo;
            hi[k] = node.joint.limits.hi;
            wraps[static_cast<std::size_t>(k)] = model::coversFullTurn(node.joint);
        }
        hasMultiDof = hasMultiDof || model::isMultiDof(node.joint.type);
        if (!node.joint.propagations.empty())
            hasPropagation = true;
        movable.push_back(nodes[i]);
    }
    // Preorder: after sorting, a node inside an earlier root's subtree is covered by it.
    std::sort(movable.begin(), movable.end());
    NodeIndex coveredEnd = model::kNoIndex;
    for (NodeIndex node : movable)
    {
        if (node < coveredEnd)
            continue;
        updateRoots.push_back(node);
        coveredEnd = model.node(node).subtreeEnd;
    }
    for (NodeIndex root : updateRoots)
        for (NodeIndex i = root; i < model.node(root).subtreeEnd; ++i)
        {
            updateSteps.push_back(makeUpdateStep(model, i));
            if (updateSteps.back().motion == UpdateStep::Motion::General)
            {
                updateSteps.back().general = static_cast<std::int16_t>(multiDofJoints.size());
                multiDofJoints.push_back(model.node(i).joint);
            }
        }
}

void JointGroup::getValues(const model::RobotData& data, Eigen::VectorXd& out) const
{
    out.resize(size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        const Eigen::Index k = column[i];
        if (qIndex[i] == model::kNoIndex)
            out[k] = 0.0;
        else if (!model::isMultiDof(type[i]))
            out[k] = data.q[qIndex[i]];
        else
            model::configurationToChart(type[i], data.q.data() + qIndex[i], out.data() + k);
    }
}

void JointGroup::setValues(const model::RobotModel& model, model::RobotData& data,
                           const Eigen::VectorXd& values) const
{
    model::detail::checkArgumentSize("JointGroup::setValues", "values", values.size(), size());
    model::detail::checkArgumentSize("JointGroup::setValues", "data.q", data.q.size(), model.nq());
    model::detail::checkArgumentSize("JointGroup::setValues", "data.globalPoses",
                                     data.globalPoses.size(), model.numberOfNodes());
    if (hasPropagation)
    {
        model::setJointValues(model, data, nodes, hasMultiDof ? configurationValues(model, values) : values);
        return;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        if (qIndex[i] == model::kNoIndex)
            continue;
        const model::Joint& joint = model.node(nodes[i]).joint;
        const double* v = values.data() + column[i];
        if (model::isMultiDof(joint.type))
            model::chartToConfiguration(joint.type, v, data.q.data() + qIndex[i]);
        else
            data.q[qIndex[i]] = data.enforceJointLimits ? model::applyJointLimits(joint, *v) : *v;
    }
    for (const UpdateStep& step : updateSteps)
    {
        const Pose& parent = step.parent == model::kNoIndex ? data.basePose : data.globalPoses[static_cast<std::size_t>(step.parent)];
        applyUpdateStep(*this, step, data, parent, data.globalPoses[static_cast<std::size_t>(step.node)]);
    }
}

Eigen::VectorXd JointGroup::configurationValues(const model::RobotModel& model, const Eigen::VectorXd& values) const
{
    Eigen::Index total = 0;
    for (NodeIndex n : nodes)
        total += model::isMultiDof(model.node(n).joint.type) ? model.node(n).joint.nq() : 1;
    Eigen::VectorXd out(total);
    Eigen::Index at = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        const model::Joint& joint = model.node(nodes[i]).joint;
        if (model::isMultiDof(joint.type))
        {
            model::chartToConfiguration(joint.type, values.data() + column[i], out.data() + at);
            at += joint.nq();
        }
        else
            out[at++] = values[column[i]];
    }
    return out;
}

void JointGroup::wrapRotationVectors(Eigen::VectorXd& values) const
{
    for (Eigen::Index k : rotationColumns)
    {
        const double angle = values.segment<3>(k).norm();
        if (angle > M_PI && std::isfinite(angle))
            values.segment<3>(k) *= std::remainder(angle, 2.0 * M_PI) / angle;
    }
}

void JointGroup::clampToLimits(Eigen::VectorXd& values) const
{
    wrapRotationVectors(values); // first, so that the per-component bounds never cut a rotation
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        if (qIndex[i] == model::kNoIndex)
            continue;
        for (Eigen::Index k = column[i]; k < column[i] + width(i); ++k)
            values[k] = model::limitJointValue(values[k], lo[k], hi[k], wraps[static_cast<std::size_t>(k)]);
    }
}

bool JointGroup::withinLimits(const Eigen::VectorXd& values, double tolerance) const
{
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        if (qIndex[i] == model::kNoIndex)
            continue;
        for (Eigen::Index k = column[i]; k < column[i] + width(i); ++k)
        {
            const double lower = lo[k] - tolerance, upper = hi[k] + tolerance;
            double v = values[k];
            if (wraps[static_cast<std::size_t>(k)])
                v = model::wrapTowardsLimits(v, lower, upper);
            if (!(v >= lower && v <= upper))
                return false;
        }
    }
    return true;
}

namespace
{

// One column for node i: what a unit change of its joint does to a point `p` attached below it.
inline void jointColumn(const model::Node& node, const Pose& nodePose, const Eigen::Vector3d& p,
                        Eigen::Ref<Eigen::Vector3d> linear, Eigen::Ref<Eigen::Vector3d> angular)
{
    const Eigen::Vector3d axis = nodePose.linear() * node.joint.axis;
    if (node.joint.type == model::JointType::Revolute)
    {
        linear = axis.cross(p - nodePose.translation());
        angular = axis;
    }
    else
    {
        linear = axis;
        angular.setZero();
    }
}

// The nv columns of a multi-DoF joint at node n: derivatives by its chart values of a point `p`
// attached below it (linear) and of the frame's orientation (angular, world coordinates).
void multiDofColumns(const model::RobotModel& model, const model::RobotData& data, NodeIndex n,
                     const Eigen::Vector3d& p, Eigen::Ref<Eigen::MatrixXd> linear, Eigen::Ref<Eigen::MatrixXd> angular)
{
    const model::Node& node = model.node(n);
    const NodeIndex parent = node.parent;
    const Pose& parentPose = parent == model::kNoIndex ? data.basePose : data.globalPose(parent);
    const Eigen::Matrix3d frame = parentPose.linear() * node.localTransform.linear(); // before the motion
    const Eigen::Vector3d lever = p - data.globalPose(n).translation();
    const double* q = data.q.data() + node.jointIndex;
    auto rotationColumns = [&](const double* quaternion, Eigen::Index first) {
        Eigen::Vector3d phi;
        model::configurationToChart(model::JointType::Spherical, quaternion, phi.data());
        const Eigen::Matrix3d w = frame * model::so3LeftJacobian(phi);
        for (int k = 0; k < 3; ++k)
        {
            angular.col(first + k) = w.col(k);
            linear.col(first + k) = w.col(k).cross(lever);
        }
    };
    switch (node.joint.type)
    {
    case model::JointType::Planar:
    {
        Eigen::Vector3d e1, e2;
        model::planarBasis(node.joint.axis, e1, e2);
        linear.col(0) = frame * e1, angular.col(0).setZero();
        linear.col(1) = frame * e2, angular.col(1).setZero();
        const Eigen::Vector3d w = frame * node.joint.axis.normalized();
        angular.col(2) = w, linear.col(2) = w.cross(lever);
        return;
    }
    case model::JointType::Spherical:
        rotationColumns(q, 0);
        return;
    case model::JointType::Free:
        for (int k = 0; k < 3; ++k)
            linear.col(k) = frame.col(k), angular.col(k).setZero();
        rotationColumns(q + 3, 3);
        return;
    default:
        return;
    }
}

// What every Jacobian checks on entry: the data belongs to the model, the frame exists and the
// output has the documented size.
void checkJacobianArguments(const char* function, const model::RobotModel& model,
                            const model::RobotData& data, const JointGroup& group, NodeIndex frame,
                            Eigen::Index rows, const Eigen::Ref<Eigen::MatrixXd>& out)
{
    model::detail::checkArgumentSize(function, "data.globalPoses", data.globalPoses.size(),
                                     model.numberOfNodes());
    if (frame < 0 || static_cast<std::size_t>(frame) >= model.numberOfNodes())
        throw Exception(std::string(function) + ": node index " + std::to_string(frame) +
                        " out of range (the model has " + std::to_string(model.numberOfNodes()) +
                        " nodes)");
    model::detail::checkArgumentSize(function, "out.rows()", out.rows(), rows);
    model::detail::checkArgumentSize(function, "out.cols()", out.cols(), group.size());
}

} // namespace

void computeJacobian(const model::RobotModel& model, const model::RobotData& data, const JointGroup& group,
                     NodeIndex tcp, Eigen::Ref<Eigen::MatrixXd> out)
{
    checkJacobianArguments("computeJacobian", model, data, group, tcp, 6, out);
    const Eigen::Vector3d p = data.globalPose(tcp).translation();
    for (std::size_t i = 0; i < group.nodes.size(); ++i)
    {
        const Eigen::Index c = group.column[i];
        const NodeIndex n = group.nodes[i];
        const bool multi = model::isMultiDof(group.type[i]);
        const Eigen::Index width = group.width(i);
        if (group.qIndex[i] == model::kNoIndex || !model.isAncestorOrSelf(n, tcp))
        {
            out.middleCols(c, width).setZero();
            continue;
        }
        if (multi)
            multiDofColumns(model, data, n, p, out.block(0, c, 3, width), out.block(3, c, 3, width));
        else
            jointColumn(model.node(n), data.globalPose(n), p, out.col(c).head<3>(), out.col(c).tail<3>());
    }
}

void computePointJacobian(const model::RobotModel& model, const model::RobotData& data, const JointGroup& group,
                          NodeIndex body, const Eigen::Vector3d& pointGlobal, Eigen::Ref<Eigen::MatrixXd> out)
{
    checkJacobianArguments("computePointJacobian", model, data, group, body, 3, out);
    Eigen::Vector3d unusedAngular;
    Eigen::Matrix<double, 3, 6> unusedAngularColumns;
    for (std::size_t i = 0; i < group.nodes.size(); ++i)
    {
        const Eigen::Index c = group.column[i];
        const NodeIndex n = group.nodes[i];
        const bool multi = model::isMultiDof(group.type[i]);
        const Eigen::Index width = group.width(i);
        if (group.qIndex[i] == model::kNoIndex || !model.isAncestorOrSelf(n, body))
        {
            out.middleCols(c, width).setZero();
            continue;
        }
        if (multi)
            multiDofColumns(model, data, n, pointGlobal, out.middleCols(c, width),
                            unusedAngularColumns.leftCols(width));
        else
            jointColumn(model.node(n), data.globalPose(n), pointGlobal, out.col(c).head<3>(), unusedAngular);
    }
}

void computeJacobian(const model::RobotModel& model, const model::RobotData& data, const JointGroup& group,
                     const std::vector<JacobianTarget>& targets, JacobianWorkspace& workspace,
                     Eigen::MatrixXd& out, NodeIndex frame)
{
    if (frame != model::kNoIndex &&
        (frame < 0 || static_cast<std::size_t>(frame) >= model.numberOfNodes()))
        throw Exception("computeJacobian: frame node index " + std::to_string(frame) +
                        " out of range (the model has " + std::to_string(model.numberOfNodes()) +
                        " nodes)");
    Eigen::Index rows = 0;
    for (const JacobianTarget& t : targets)
        rows += selectedRowCount(t.selection);
    if (out.rows() != rows || out.cols() != group.size())
        out.resize(rows, group.size());
    if (workspace.full.rows() != 6 || workspace.full.cols() != group.size())
        workspace.full.resize(6, group.size());
    Eigen::Index row = 0;
    for (const JacobianTarget& t : targets)
    {
        computeJacobian(model, data, group, t.tcp, workspace.full);
        if (frame != model::kNoIndex)
        {
            const Eigen::Matrix3d toFrame = data.globalPose(frame).linear().transpose();
            workspace.full.topRows<3>() = toFrame * workspace.full.topRows<3>();
            workspace.full.bottomRows<3>() = toFrame * workspace.full.bottomRows<3>();
        }
        for (int axis = 0; axis < 3; ++axis)
            if (t.selection & (1u << axis))
                out.row(row++) = workspace.full.row(axis);
        if (t.selection & Orientation)
        {
            out.middleRows<3>(row) = workspace.full.bottomRows<3>();
            row += 3;
        }
    }
}

Vector6d poseError(const Pose& current, const Pose& goal)
{
    Vector6d e;
    e.head<3>() = goal.translation() - current.translation();
    e.tail<3>() = math::rotationVector(goal.linear() * current.linear().transpose());
    return e;
}

void selectRows(const Vector6d& error, unsigned selection, Eigen::Ref<Eigen::VectorXd> out)
{
    Eigen::Index row = 0;
    for (int axis = 0; axis < 3; ++axis)
        if (selection & (1u << axis))
            out[row++] = error[axis];
    if (selection & Orientation)
        out.segment<3>(row) = error.tail<3>();
}

} // namespace simox::kinematics
