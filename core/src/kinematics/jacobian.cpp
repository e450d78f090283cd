#include "../model/argument_checks.hpp"
#include "../model/sin_cos.hpp"

#include <simox/kinematics/jacobian.hpp>
#include <simox/model/kinematics.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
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
inline void applyUpdateStep(const JointGroup::UpdateStep& step, const model::RobotData& data, const Pose& parent,
                            Pose& out)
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
    }
}

} // namespace

JointGroup::JointGroup(const model::RobotModel& model, std::vector<NodeIndex> groupNodes)
    : nodes(std::move(groupNodes))
{
    const Eigen::Index n = size();
    qIndex.resize(nodes.size(), model::kNoIndex);
    lo = Eigen::VectorXd::Zero(n);
    hi = Eigen::VectorXd::Zero(n);
    wraps.assign(nodes.size(), false);
    std::vector<NodeIndex> movable;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        SIMOX_THROW_IF(nodes[i] < 0 || static_cast<std::size_t>(nodes[i]) >= model.numberOfNodes(),
                              "JointGroup: node index " + std::to_string(nodes[i]) + " out of range");
        const model::Node& node = model.node(nodes[i]);
        qIndex[i] = node.jointIndex;
        if (node.jointIndex == model::kNoIndex)
            continue;
        const auto k = static_cast<Eigen::Index>(i);
        lo[k] = node.joint.limits.lo;
        hi[k] = node.joint.limits.hi;
        wraps[i] = model::coversFullTurn(node.joint);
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
            updateSteps.push_back(makeUpdateStep(model, i));
}

void JointGroup::getValues(const model::RobotData& data, Eigen::VectorXd& out) const
{
    out.resize(size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        out[static_cast<Eigen::Index>(i)] = qIndex[i] == model::kNoIndex ? 0.0 : data.q[qIndex[i]];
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
        model::setJointValues(model, data, nodes, values);
        return;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        if (qIndex[i] == model::kNoIndex)
            continue;
        const double v = values[static_cast<Eigen::Index>(i)];
        data.q[qIndex[i]] = data.enforceJointLimits ? model::applyJointLimits(model.node(nodes[i]).joint, v) : v;
    }
    for (const UpdateStep& step : updateSteps)
    {
        const Pose& parent = step.parent == model::kNoIndex ? data.basePose : data.globalPoses[static_cast<std::size_t>(step.parent)];
        applyUpdateStep(step, data, parent, data.globalPoses[static_cast<std::size_t>(step.node)]);
    }
}

void JointGroup::clampToLimits(Eigen::VectorXd& values) const
{
    for (Eigen::Index i = 0; i < size(); ++i)
        if (qIndex[static_cast<std::size_t>(i)] != model::kNoIndex)
            values[i] =
                model::limitJointValue(values[i], lo[i], hi[i], wraps[static_cast<std::size_t>(i)]);
}

bool JointGroup::withinLimits(const Eigen::VectorXd& values, double tolerance) const
{
    for (Eigen::Index i = 0; i < size(); ++i)
    {
        if (qIndex[static_cast<std::size_t>(i)] == model::kNoIndex)
            continue;
        const double lower = lo[i] - tolerance, upper = hi[i] + tolerance;
        double v = values[i];
        if (wraps[static_cast<std::size_t>(i)])
            v = model::wrapTowardsLimits(v, lower, upper);
        if (!(v >= lower && v <= upper))
            return false;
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
        const auto c = static_cast<Eigen::Index>(i);
        const NodeIndex n = group.nodes[i];
        if (group.qIndex[i] == model::kNoIndex || !model.isAncestorOrSelf(n, tcp))
        {
            out.col(c).setZero();
            continue;
        }
        jointColumn(model.node(n), data.globalPose(n), p, out.col(c).head<3>(), out.col(c).tail<3>());
    }
}

void computePointJacobian(const model::RobotModel& model, const model::RobotData& data, const JointGroup& group,
                          NodeIndex body, const Eigen::Vector3d& pointGlobal, Eigen::Ref<Eigen::MatrixXd> out)
{
    checkJacobianArguments("computePointJacobian", model, data, group, body, 3, out);
    Eigen::Vector3d unusedAngular;
    for (std::size_t i = 0; i < group.nodes.size(); ++i)
    {
        const auto c = static_cast<Eigen::Index>(i);
        const NodeIndex n = group.nodes[i];
        if (group.qIndex[i] == model::kNoIndex || !model.isAncestorOrSelf(n, body))
        {
            out.col(c).setZero();
            continue;
        }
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
