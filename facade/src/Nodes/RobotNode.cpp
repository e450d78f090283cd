#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Sensor/Sensor.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <functional>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>
#include <sstream>

namespace VirtualRobot
{

using simox::model::kNoIndex;
using simox::model::NodeIndex;

namespace
{

// A copy of `model` with one node's joint edited, rebuilt through the public builder so the
// engine's invariants (order, indices, subtree ranges) are re-established by build().
std::shared_ptr<const simox::model::RobotModel>
withJointEdited(const simox::model::RobotModel& model, NodeIndex node,
                const std::function<void(simox::model::Joint&)>& edit)
{
    using Builder = simox::model::RobotModelBuilder;
    const auto nameOf = [&](NodeIndex i) { return model.node(i).name; };
    Builder builder(model.type(), model.name(), nameOf(model.root()));
    builder.setFilename(model.filename());
    for (std::size_t i = 0; i < model.numberOfNodes(); ++i)
    {
        Builder::NodeEntry entry;
        entry.node = model.nodes()[i];
        for (NodeIndex c : entry.node.children)
            entry.childNames.push_back(nameOf(c));
        if (static_cast<NodeIndex>(i) == node)
            edit(entry.node.joint);
        builder.addNode(std::move(entry));
    }
    for (const simox::model::NodeSetSpec& s : model.nodeSets())
    {
        Builder::NodeSetEntry entry;
        entry.name = s.name;
        for (NodeIndex n : s.nodes)
            entry.nodeNames.push_back(nameOf(n));
        entry.kinematicRoot = s.kinematicRoot == kNoIndex ? "" : nameOf(s.kinematicRoot);
        entry.tcp = s.tcp == kNoIndex ? "" : nameOf(s.tcp);
        builder.addNodeSet(std::move(entry));
    }
    for (const simox::model::EndEffectorSpec& e : model.endEffectors())
    {
        Builder::EndEffectorEntry entry;
        entry.name = e.name;
        entry.base = nameOf(e.base);
        entry.tcp = nameOf(e.tcp);
        entry.gcp = nameOf(e.gcp);
        for (NodeIndex n : e.statics)
            entry.statics.push_back(nameOf(n));
        for (const simox::model::ActorSpec& a : e.actors)
        {
            Builder::EndEffectorEntry::Actor actor;
            actor.name = a.name;
            for (const simox::model::ActorNodeSpec& n : a.nodes)
                actor.nodes.push_back({nameOf(n.node), n.direction, n.considerCollisions});
            entry.actors.push_back(std::move(actor));
        }
        entry.preshapes = e.preshapes;
        builder.addEndEffector(std::move(entry));
    }
    for (const simox::model::SensorSpec& s : model.sensors())
        builder.addSensor({s, nameOf(s.node)});
    return builder.build();
}

} // namespace

RobotNode::RobotNode(Robot& robot, NodeIndex index)
    : SceneObject(robot.model().node(index).name), robot_(&robot), index_(index)
{
}

RobotNode::~RobotNode()
{
    // The robot's data is still alive here (Robot destroys its nodes first).
    detachGeometry();
}

RobotPtr RobotNode::getRobot() const
{
    return std::const_pointer_cast<Robot>(
        std::static_pointer_cast<const Robot>(robot_->shared_from_this()));
}

const simox::model::Node& RobotNode::getModelNode() const
{
    return robot_->model().node(index_);
}

float RobotNode::getJointValue() const
{
    return static_cast<float>(simox::model::jointValue(robot_->model(), robot_->data(), index_));
}

void RobotNode::setJointValue(float value)
{
    simox::model::setJointValue(robot_->model(), robot_->data(), index_, value);
}

const simox::Pose& RobotNode::globalPose() const
{
    return robot_->data().globalPose(index_);
}

Eigen::Matrix4f RobotNode::getGlobalPose() const
{
    return simox::math::toMatrix4f(robot_->data().globalPose(index_));
}

void RobotNode::setGlobalPose(const Eigen::Matrix4f& /*pose*/)
{
    throw VirtualRobotException("RobotNode <" + getName() +
                                ">: the pose follows the joints; use setJointValue or "
                                "Robot::setGlobalPoseForRobotNode");
}

Eigen::Matrix4f RobotNode::getPoseInRootFrame() const
{
    const simox::model::RobotData& data = robot_->data();
    return simox::math::toMatrix4f(data.basePose.inverse() * data.globalPose(index_));
}

Eigen::Vector3f RobotNode::getPositionInRootFrame() const
{
    return getPoseInRootFrame().block<3, 1>(0, 3);
}

Eigen::Matrix4f RobotNode::getLocalTransformation() const
{
    return simox::math::toMatrix4f(getModelNode().localTransform);
}

float RobotNode::getJointLimitLo() const
{
    return static_cast<float>(getModelNode().joint.limits.lo);
}

float RobotNode::getJointLimitHi() const
{
    return static_cast<float>(getModelNode().joint.limits.hi);
}

void RobotNode::setJointLimits(float lo, float hi)
{
    THROW_VR_EXCEPTION_IF(!(lo <= hi), "RobotNode <" + getName() +
                                           ">: setJointLimits expected lo <= hi, got " +
                                           std::to_string(lo) + " > " + std::to_string(hi));
    if (!isJoint())
        return;
    robot_->setModel(withJointEdited(robot_->model(), index_,
                                     [&](simox::model::Joint& j)
                                     {
                                         j.limits.lo = lo;
                                         j.limits.hi = hi;
                                     }));
    setJointValue(getJointValue()); // re-applies the new limits
}

bool RobotNode::isLimitless() const
{
    return getModelNode().joint.limits.limitless;
}

void RobotNode::setLimitless(bool limitless)
{
    if (!isJoint() || limitless == isLimitless())
        return;
    robot_->setModel(withJointEdited(
        robot_->model(), index_, [&](simox::model::Joint& j) { j.limits.limitless = limitless; }));
}

bool RobotNode::checkJointLimits(float value) const
{
    return simox::model::withinJointLimits(getModelNode().joint, value);
}

void RobotNode::respectJointLimits(float& value) const
{
    value = static_cast<float>(simox::model::applyJointLimits(getModelNode().joint, value));
}

float RobotNode::getJointValueOffset() const
{
    return static_cast<float>(getModelNode().joint.offset);
}

float RobotNode::getMaxVelocity() const
{
    return static_cast<float>(getModelNode().joint.maxVelocity);
}

float RobotNode::getMaxAcceleration() const
{
    return static_cast<float>(getModelNode().joint.maxAcceleration);
}

float RobotNode::getMaxTorque() const
{
    return static_cast<float>(getModelNode().joint.maxTorque);
}

bool RobotNode::isTranslationalJoint() const
{
    return getModelNode().joint.type == simox::model::JointType::Prismatic;
}

bool RobotNode::isRotationalJoint() const
{
    return getModelNode().joint.type == simox::model::JointType::Revolute;
}

RobotNodePtr RobotNode::getParent() const
{
    return robot_->getRobotNodeAt(getModelNode().parent);
}

std::vector<RobotNodePtr> RobotNode::getChildren() const
{
    std::vector<RobotNodePtr> result;
    for (NodeIndex c : getModelNode().children)
        result.push_back(robot_->getRobotNodeAt(c));
    return result;
}

std::vector<RobotNodePtr> RobotNode::getAllChildren() const
{
    std::vector<RobotNodePtr> result;
    for (NodeIndex i = index_ + 1; i < getModelNode().subtreeEnd; ++i)
        result.push_back(robot_->getRobotNodeAt(i));
    return result;
}

bool RobotNode::isInSubtree(const RobotNodePtr& node) const
{
    return node && node->robot_ == robot_ && robot_->model().isAncestorOrSelf(index_, node->index_);
}

std::vector<SensorPtr> RobotNode::getSensors() const
{
    std::vector<SensorPtr> result;
    for (SensorPtr& s : robot_->getSensors())
        if (s->getSpec().node == index_)
            result.push_back(std::move(s));
    return result;
}

SensorPtr RobotNode::getSensor(const std::string& name) const
{
    for (SensorPtr& s : getSensors())
        if (s->getName() == name)
            return std::move(s);
    return nullptr;
}

bool RobotNode::hasSensor(const std::string& name) const
{
    return getSensor(name) != nullptr;
}

std::string RobotNode::toString() const
{
    std::ostringstream s;
    const simox::model::Node& n = getModelNode();
    s << "RobotNode <" << getName() << "> " << simox::model::toString(n.joint.type);
    if (isJoint())
    {
        s << " q=" << getJointValue() << " limits [" << n.joint.limits.lo << ", "
          << n.joint.limits.hi << "]";
        if (n.joint.limits.limitless)
            s << " limitless";
    }
    s << " at (" << getGlobalPosition().transpose() << ")";
    return s.str();
}

} // namespace VirtualRobot
