#include "argument_checks.hpp"
#include "sin_cos.hpp"

#include <simox/model/joint_configuration.hpp>
#include <simox/model/kinematics.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace simox::model
{
namespace
{

// global = parentGlobal * local * motion(q): written out so that axis-aligned revolute joints
// (the common case) cost one 3x3 product plus a column rotation.
inline void composeGlobalPose(const Node& node, const double* q, const Pose& parentGlobal, Pose& out)
{
    // The 3x4 product written out: Eigen's product of two 3x3 blocks of 4x4 matrices is not
    // unrolled (a third of a planner's validity check went there).
    const Eigen::Matrix4d& p = parentGlobal.matrix();
    const Eigen::Matrix4d& l = node.localTransform.matrix();
    Eigen::Matrix4d& o = out.matrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
            o(r, c) = p(r, 0) * l(0, c) + p(r, 1) * l(1, c) + p(r, 2) * l(2, c) +
                      (c == 3 ? p(r, 3) : 0.0);
    const Joint& joint = node.joint;
    switch (joint.type)
    {
    case JointType::Fixed:
        return;
    case JointType::Revolute:
    {
        const double angle = *q + joint.offset;
        const Eigen::Vector3d& a = joint.axis;
        // Axis-aligned joints (the common case) mix two columns: about z columns 0 and 1, about
        // x columns 1 and 2, about y columns 2 and 0; a negative axis turns the other way.
        int first = -1, second = -1;
        double sign = 1.0;
        if (a.x() == 0.0 && a.y() == 0.0)
            first = 0, second = 1, sign = a.z() < 0 ? -1.0 : 1.0;
        else if (a.y() == 0.0 && a.z() == 0.0)
            first = 1, second = 2, sign = a.x() < 0 ? -1.0 : 1.0;
        else if (a.x() == 0.0 && a.z() == 0.0)
            first = 2, second = 0, sign = a.y() < 0 ? -1.0 : 1.0;
        if (first < 0)
        {
            out.linear() = out.linear() * Eigen::AngleAxisd(angle, a).toRotationMatrix();
            return;
        }
        double s = 0.0, c = 1.0;
        detail::sinCos(angle, s, c);
        s *= sign;
        const Eigen::Vector3d c0 = out.linear().col(first), c1 = out.linear().col(second);
        out.linear().col(first) = c * c0 + s * c1;
        out.linear().col(second) = c * c1 - s * c0;
        return;
    }
    case JointType::Prismatic:
        out.translation() += out.linear() * (joint.axis * (*q + joint.offset));
        return;
    case JointType::Planar:
    case JointType::Spherical:
    case JointType::Free:
        out = out * jointMotion(joint, q);
        return;
    }
}

// Every entry point checks that `data` belongs to a model of this size.
inline void checkData(const char* function, const RobotModel& model, const RobotData& data)
{
    detail::checkArgumentSize(function, "data.q", data.q.size(), model.nq());
    detail::checkArgumentSize(function, "data.globalPoses", data.globalPoses.size(),
                              model.numberOfNodes());
}

inline const Pose& parentPose(const RobotModel& model, const RobotData& data, NodeIndex node)
{
    const NodeIndex parent = model.node(node).parent;
    return parent == kNoIndex ? data.basePose : data.globalPoses[static_cast<std::size_t>(parent)];
}

void updateRange(const RobotModel& model, RobotData& data, NodeIndex first, NodeIndex end)
{
    const std::vector<Node>& nodes = model.nodes();
    for (NodeIndex i = first; i < end; ++i)
    {
        const Node& n = nodes[static_cast<std::size_t>(i)];
        const double* q = n.jointIndex == kNoIndex ? nullptr : data.q.data() + n.jointIndex;
        composeGlobalPose(n, q, parentPose(model, data, i), data.globalPoses[static_cast<std::size_t>(i)]);
    }
}

// A NaN would spread through every pose below the joint: refuse it where it enters.
inline double checkedValue(const RobotModel& model, NodeIndex node, double value)
{
    if (std::isnan(value))
        throw simox::Exception("joint value of node <" + model.node(node).name + "> is NaN");
    return value;
}

// setJointValue and friends set one value: a planar, spherical or free joint has several.
inline void requireScalarJoint(const char* function, const RobotModel& model, NodeIndex node)
{
    const Joint& joint = model.node(node).joint;
    if (isMultiDof(joint.type))
        throw simox::Exception(std::string(function) + ": node <" + model.node(node).name + "> has a " +
                               toString(joint.type) + " joint with " + std::to_string(joint.nq()) +
                               " values; set it with setJointConfiguration");
}

// A multi-DoF joint's values, checked and normalised, written into data.q.
void assignConfiguration(const RobotModel& model, RobotData& data, NodeIndex node, const double* values)
{
    const Node& n = model.node(node);
    double q[7];
    for (int i = 0; i < n.joint.nq(); ++i)
        q[i] = values[i];
    try
    {
        normalizeConfiguration(n.joint, q);
    }
    catch (const simox::Exception& e)
    {
        throw simox::Exception("node <" + n.name + ">: " + e.what());
    }
    for (int i = 0; i < n.joint.nq(); ++i)
        data.q[n.jointIndex + i] = q[i];
}

// Values a node takes in setJointValues: a multi-DoF joint's nq, one for every other node.
inline Eigen::Index valueWidth(const RobotModel& model, NodeIndex node)
{
    const Joint& joint = model.node(node).joint;
    return isMultiDof(joint.type) ? joint.nq() : 1;
}

// Sets a value (limits, propagation) without updating poses; records the touched nodes.
void assignJointValue(const RobotModel& model, RobotData& data, NodeIndex node, double value,
                      std::vector<NodeIndex>& touched, int depth)
{
    const Node& n = model.node(node);
    if (n.jointIndex == kNoIndex)
        return;
    checkedValue(model, node, value);
    data.q[n.jointIndex] = data.enforceJointLimits ? applyJointLimits(n.joint, value) : value;
    touched.push_back(node);
    // Propagation chains are short; the depth bound only guards against cycles in a model.
    if (depth > 16)
        return;
    for (const JointPropagation& p : n.joint.propagations)
        if (p.factor != 0.0 && p.target != kNoIndex)
            assignJointValue(model, data, p.target, data.q[n.jointIndex] * p.factor, touched, depth + 1);
}

void updateTouched(const RobotModel& model, RobotData& data, std::vector<NodeIndex>& touched)
{
    // Preorder storage: after sorting, a node inside an already updated subtree is skipped.
    std::sort(touched.begin(), touched.end());
    NodeIndex coveredEnd = kNoIndex;
    for (NodeIndex node : touched)
    {
        if (node < coveredEnd)
            continue;
        coveredEnd = model.node(node).subtreeEnd;
        updateRange(model, data, node, coveredEnd);
    }
}

} // namespace

Pose jointMotion(const Joint& joint, double q)
{
    SIMOX_THROW_IF(isMultiDof(joint.type), std::string("jointMotion: a ") + toString(joint.type) +
                                               " joint has several values; pass them all");
    return jointMotion(joint, &q);
}

void forwardKinematics(const RobotModel& model, RobotData& data)
{
    detail::checkArgumentSize("forwardKinematics", "data.q", data.q.size(), model.nq());
    if (data.globalPoses.empty()) // a new data: this call computes its poses for the first time
        data.globalPoses.resize(model.numberOfNodes(), Pose::Identity());
    detail::checkArgumentSize("forwardKinematics", "data.globalPoses", data.globalPoses.size(),
                              model.numberOfNodes());
    updateRange(model, data, 0, static_cast<NodeIndex>(model.numberOfNodes()));
}

void updateSubtree(const RobotModel& model, RobotData& data, NodeIndex node)
{
    SIMOX_THROW_IF(node < 0 || static_cast<std::size_t>(node) >= model.numberOfNodes(),
                          "updateSubtree: node index " + std::to_string(node) + " out of range");
    checkData("updateSubtree", model, data);
    updateRange(model, data, node, model.node(node).subtreeEnd);
}

void setJointValue(const RobotModel& model, RobotData& data, NodeIndex node, double value)
{
    SIMOX_THROW_IF(node < 0 || static_cast<std::size_t>(node) >= model.numberOfNodes(),
                          "setJointValue: node index " + std::to_string(node) + " out of range");
    checkData("setJointValue", model, data);
    const Node& n = model.node(node);
    if (n.jointIndex == kNoIndex)
        return;
    requireScalarJoint("setJointValue", model, node);
    if (n.joint.propagations.empty())
    {
        checkedValue(model, node, value);
        data.q[n.jointIndex] = data.enforceJointLimits ? applyJointLimits(n.joint, value) : value;
        updateRange(model, data, node, n.subtreeEnd);
        return;
    }
    std::vector<NodeIndex> touched;
    assignJointValue(model, data, node, value, touched, 0);
    updateTouched(model, data, touched);
}

void setJointConfiguration(const RobotModel& model, RobotData& data, NodeIndex node,
                           const Eigen::Ref<const Eigen::VectorXd>& values)
{
    SIMOX_THROW_IF(node < 0 || static_cast<std::size_t>(node) >= model.numberOfNodes(),
                   "setJointConfiguration: node index " + std::to_string(node) + " out of range");
    checkData("setJointConfiguration", model, data);
    const Node& n = model.node(node);
    detail::checkArgumentSize("setJointConfiguration", ("values of node <" + n.name + ">").c_str(),
                              values.size(), n.joint.nq());
    if (!isMultiDof(n.joint.type))
    {
        if (n.jointIndex != kNoIndex)
            setJointValue(model, data, node, values[0]);
        return;
    }
    assignConfiguration(model, data, node, values.data());
    updateRange(model, data, node, n.subtreeEnd);
}

void setJointValues(const RobotModel& model, RobotData& data, const std::vector<NodeIndex>& nodes,
                    const Eigen::VectorXd& values)
{
    checkData("setJointValues", model, data);
    // Everything is checked before anything is written, so a refused call changes nothing.
    Eigen::Index expected = 0;
    bool multiDof = false;
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        SIMOX_THROW_IF(nodes[i] < 0 || static_cast<std::size_t>(nodes[i]) >= model.numberOfNodes(),
                              "setJointValues: node index " + std::to_string(nodes[i]) + " out of range");
        multiDof = multiDof || isMultiDof(model.node(nodes[i]).joint.type);
        expected += valueWidth(model, nodes[i]);
    }
    SIMOX_THROW_IF(expected != values.size(), "setJointValues: expected " + std::to_string(expected) +
                                                  " values, got " + std::to_string(values.size()));
    if (multiDof)
    {
        RobotData checked = data; // normalising may refuse a value: write nothing until all pass
        std::vector<NodeIndex> touched;
        Eigen::Index at = 0;
        for (NodeIndex node : nodes)
        {
            if (isMultiDof(model.node(node).joint.type))
            {
                assignConfiguration(model, checked, node, values.data() + at);
                touched.push_back(node);
            }
            else
                assignJointValue(model, checked, node, values[at], touched, 0);
            at += valueWidth(model, node);
        }
        updateTouched(model, checked, touched);
        data = std::move(checked);
        return;
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)
        checkedValue(model, nodes[i], values[static_cast<Eigen::Index>(i)]);
    if (!model.hasPropagations() && !nodes.empty())
    {
        // Common case, without allocation: a chain whose topmost node's subtree holds the rest.
        NodeIndex top = nodes.front();
        for (NodeIndex n : nodes)
            top = std::min(top, n);
        const NodeIndex end = model.node(top).subtreeEnd;
        if (std::all_of(nodes.begin(), nodes.end(), [&](NodeIndex n) { return n < end; }))
        {
            for (std::size_t i = 0; i < nodes.size(); ++i)
            {
                const Node& n = model.node(nodes[i]);
                if (n.jointIndex == kNoIndex)
                    continue;
                const double v = values[static_cast<Eigen::Index>(i)];
                data.q[n.jointIndex] = data.enforceJointLimits ? applyJointLimits(n.joint, v) : v;
            }
            updateRange(model, data, top, end);
            return;
        }
    }
    std::vector<NodeIndex> touched;
    touched.reserve(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        assignJointValue(model, data, nodes[i], values[static_cast<Eigen::Index>(i)], touched, 0);
    updateTouched(model, data, touched);
}

void setBasePose(const RobotModel& model, RobotData& data, const Pose& basePose)
{
    data.basePose = basePose;
    forwardKinematics(model, data);
}

RobotData::RobotData(const RobotModel& model)
{
    q = Eigen::VectorXd::Zero(model.nq());
    for (NodeIndex node : model.jointNodes())
    {
        const Node& n = model.node(node);
        if (isMultiDof(n.joint.type))
            neutralConfiguration(n.joint, q.data() + n.jointIndex);
        else
            q[n.jointIndex] = applyJointLimits(n.joint, n.joint.initialValue);
    }
    forwardKinematics(model, *this);
}

} // namespace simox::model
