#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Nodes/RobotNodeFixed.h>
#include <VirtualRobot/Nodes/RobotNodeMultiDof.h>
#include <VirtualRobot/Nodes/RobotNodePrismatic.h>
#include <VirtualRobot/Nodes/RobotNodeRevolute.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Sensor/CameraSensor.h>
#include <VirtualRobot/Sensor/ContactSensor.h>
#include <VirtualRobot/Sensor/ForceTorqueSensor.h>
#include <VirtualRobot/Sensor/PositionSensor.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>
#include <sstream>

namespace VirtualRobot
{

using simox::model::kNoIndex;
using simox::model::NodeIndex;

RobotPtr Robot::create(std::shared_ptr<const simox::model::RobotModel> model)
{
    THROW_VR_EXCEPTION_IF(!model, "Robot::create: the model is null");
    // The constructor is private (robots always live in a shared_ptr), so no make_shared.
    return RobotPtr(new Robot(std::move(model)));
}

Robot::Robot(std::shared_ptr<const simox::model::RobotModel> model)
    : SceneObject(model->name()), model_(std::move(model)), data_(*model_)
{
    const std::vector<simox::model::Node>& nodes = model_->nodes();
    nodes_.reserve(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
    {
        const simox::model::Node& n = nodes[i];
        const auto index = static_cast<NodeIndex>(i);
        std::unique_ptr<RobotNode> node;
        switch (n.joint.type)
        {
        case simox::model::JointType::Revolute:
            node.reset(new RobotNodeRevolute(*this, index));
            break;
        case simox::model::JointType::Prismatic:
            node.reset(new RobotNodePrismatic(*this, index));
            break;
        case simox::model::JointType::Fixed:
            node.reset(new RobotNodeFixed(*this, index));
            break;
        case simox::model::JointType::Planar:
        case simox::model::JointType::Spherical:
        case simox::model::JointType::Free:
            node.reset(new RobotNodeMultiDof(*this, index));
            break;
        }
        if (n.visualization.hasMesh())
        {
            auto visualization = std::make_shared<VisualizationNode>(n.visualization.mesh, n.name);
            if (n.coordinateAxis.enabled)
                visualization->showCoordinateSystem(
                    true, static_cast<float>(n.coordinateAxis.scaling), n.coordinateAxis.text);
            node->setVisualization(std::move(visualization));
        }
        if (n.collision.hasMesh())
            node->setCollisionModel(std::make_shared<CollisionModel>(n.collision.mesh, n.name));
        node->setPhysics(Physics(n.physics));
        nodes_.push_back(std::move(node));
    }
    for (const simox::model::SensorSpec& spec : model_->sensors())
    {
        switch (spec.type)
        {
        case simox::model::SensorSpec::Type::Camera:
            sensors_.emplace_back(new CameraSensor(*this, spec));
            break;
        case simox::model::SensorSpec::Type::ForceTorque:
            sensors_.emplace_back(new ForceTorqueSensor(*this, spec));
            break;
        case simox::model::SensorSpec::Type::Contact:
            sensors_.emplace_back(new ContactSensor(*this, spec));
            break;
        case simox::model::SensorSpec::Type::Position:
            sensors_.emplace_back(new PositionSensor(*this, spec));
            break;
        }
    }
    buildNodeSetsAndEndEffectors();
}

Robot::~Robot() = default;

RobotPtr Robot::self() const
{
    return std::const_pointer_cast<Robot>(
        std::static_pointer_cast<const Robot>(shared_from_this()));
}

void Robot::buildNodeSetsAndEndEffectors()
{
    // Existing objects stay (users may hold them); only sets and end effectors new to the
    // model get objects.
    for (const simox::model::NodeSetSpec& spec : model_->nodeSets())
        if (!hasRobotNodeSet(spec.name))
            nodeSets_.emplace_back(new RobotNodeSet(*this, spec, nullptr));
    for (const simox::model::EndEffectorSpec& spec : model_->endEffectors())
        if (!hasEndEffector(spec.name))
            endEffectors_.emplace_back(new EndEffector(*this, spec));
}

RobotPtr Robot::clone() const
{
    return clone(getName());
}

RobotPtr Robot::clone(const std::string& newName) const
{
    RobotPtr copy = create(model_);
    copy->data_ = data_;
    copy->setName(newName);
    for (std::size_t i = 0; i < nodes_.size(); ++i)
        copy->nodes_[i]->setPhysics(nodes_[i]->getPhysics());
    return copy;
}

void Robot::setModel(std::shared_ptr<const simox::model::RobotModel> model)
{
    THROW_VR_EXCEPTION_IF(!model, "Robot::setModel: the model is null");
    THROW_VR_EXCEPTION_IF(
        model->numberOfNodes() != model_->numberOfNodes() || model->nq() != model_->nq(),
        "Robot::setModel: expected a model with " + std::to_string(model_->numberOfNodes()) +
            " nodes and " + std::to_string(model_->nq()) + " joints, got " +
            std::to_string(model->numberOfNodes()) + " nodes and " + std::to_string(model->nq()) +
            " joints");
    for (std::size_t i = 0; i < model->numberOfNodes(); ++i)
        THROW_VR_EXCEPTION_IF(model->nodes()[i].name != model_->nodes()[i].name,
                              "Robot::setModel: node " + std::to_string(i) + " is <" +
                                  model->nodes()[i].name + ">, expected <" +
                                  model_->nodes()[i].name + ">");
    model_ = std::move(model);
    buildNodeSetsAndEndEffectors();
}

void Robot::applyJointValues()
{
    simox::model::forwardKinematics(*model_, data_);
}

RobotNodePtr Robot::getRootNode() const
{
    return getRobotNodeAt(model_->root());
}

RobotNodePtr Robot::getRobotNode(const std::string& name) const
{
    return getRobotNodeAt(model_->findNode(name));
}

RobotNodePtr Robot::getRobotNodeAt(NodeIndex index) const
{
    if (index < 0 || static_cast<std::size_t>(index) >= nodes_.size())
        return nullptr;
    return RobotNodePtr(self(), nodes_[static_cast<std::size_t>(index)].get());
}

bool Robot::hasRobotNode(const std::string& name) const
{
    return model_->findNode(name) != kNoIndex;
}

bool Robot::hasRobotNode(const RobotNodePtr& node) const
{
    return node && &node->robot() == this;
}

std::vector<RobotNodePtr> Robot::getRobotNodes() const
{
    const RobotPtr me = self();
    std::vector<RobotNodePtr> result;
    result.reserve(nodes_.size());
    for (const auto& n : nodes_)
        result.emplace_back(me, n.get());
    return result;
}

RobotNodeSetPtr Robot::getRobotNodeSet(const std::string& name) const
{
    for (const auto& s : nodeSets_)
        if (s->getName() == name)
            return RobotNodeSetPtr(self(), s.get());
    return nullptr;
}

bool Robot::hasRobotNodeSet(const std::string& name) const
{
    for (const auto& s : nodeSets_)
        if (s->getName() == name)
            return true;
    return false;
}

std::vector<RobotNodeSetPtr> Robot::getRobotNodeSets() const
{
    const RobotPtr me = self();
    std::vector<RobotNodeSetPtr> result;
    for (const auto& s : nodeSets_)
        result.emplace_back(me, s.get());
    return result;
}

EndEffectorPtr Robot::getEndEffector(const std::string& name) const
{
    for (const auto& e : endEffectors_)
        if (e->getName() == name)
            return EndEffectorPtr(self(), e.get());
    return nullptr;
}

bool Robot::hasEndEffector(const std::string& name) const
{
    for (const auto& e : endEffectors_)
        if (e->getName() == name)
            return true;
    return false;
}

std::vector<EndEffectorPtr> Robot::getEndEffectors() const
{
    const RobotPtr me = self();
    std::vector<EndEffectorPtr> result;
    for (const auto& e : endEffectors_)
        result.emplace_back(me, e.get());
    return result;
}

SceneObjectSetPtr Robot::getSceneObjectSet(const std::string& robotNodeSetName) const
{
    RobotNodeSetPtr set = getRobotNodeSet(robotNodeSetName);
    if (!set)
        return nullptr;
    auto result = std::make_shared<SceneObjectSet>(robotNodeSetName);
    result->addSceneObjects(set);
    return result;
}

std::vector<SensorPtr> Robot::getSensors() const
{
    const RobotPtr me = self();
    std::vector<SensorPtr> result;
    for (const auto& s : sensors_)
        result.emplace_back(me, s.get());
    return result;
}

SensorPtr Robot::getSensor(const std::string& name) const
{
    for (const auto& s : sensors_)
        if (s->getName() == name)
            return SensorPtr(self(), s.get());
    return nullptr;
}

bool Robot::hasSensor(const std::string& name) const
{
    return getSensor(name) != nullptr;
}

RobotConfigPtr Robot::getConfig() const
{
    auto config = std::make_shared<RobotConfig>(self(), getName());
    for (NodeIndex n : model_->jointNodes())
        if (!simox::model::isMultiDof(model_->node(n).joint.type)) // a RobotConfig holds one value per joint
            config->setConfig(model_->node(n).name,
                              static_cast<float>(simox::model::jointValue(*model_, data_, n)));
    return config;
}

bool Robot::setConfig(const RobotConfigPtr& config)
{
    return config && config->setJointValues(self());
}

void Robot::setJointValue(const RobotNodePtr& node, float value)
{
    THROW_VR_EXCEPTION_IF(!hasRobotNode(node),
                          "Robot <" + getName() + ">: setJointValue with a node of another robot");
    node->setJointValue(value);
}

void Robot::setJointValue(const std::string& nodeName, float value)
{
    const NodeIndex n = model_->findNode(nodeName);
    THROW_VR_EXCEPTION_IF(n == kNoIndex,
                          "Robot <" + getName() + "> has no node <" + nodeName + ">");
    simox::model::setJointValue(*model_, data_, n, value);
}

void Robot::setJointValues(const std::map<std::string, float>& values)
{
    std::vector<NodeIndex> nodes;
    Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
    for (const auto& [name, value] : values)
    {
        const NodeIndex n = model_->findNode(name);
        THROW_VR_EXCEPTION_IF(n == kNoIndex,
                              "Robot <" + getName() + "> has no node <" + name + ">");
        q[static_cast<Eigen::Index>(nodes.size())] = value;
        nodes.push_back(n);
    }
    simox::model::setJointValues(*model_, data_, nodes, q);
}

void Robot::setJointValues(const std::map<RobotNodePtr, float>& values)
{
    std::vector<NodeIndex> nodes;
    Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
    for (const auto& [node, value] : values)
    {
        THROW_VR_EXCEPTION_IF(!hasRobotNode(node),
                              "Robot <" + getName() +
                                  ">: setJointValues with a node of another robot");
        q[static_cast<Eigen::Index>(nodes.size())] = value;
        nodes.push_back(node->getIndex());
    }
    simox::model::setJointValues(*model_, data_, nodes, q);
}

void Robot::setJointValues(const RobotConfigPtr& config)
{
    setConfig(config);
}

Eigen::Matrix4f Robot::getGlobalPose() const
{
    return simox::math::toMatrix4f(data_.basePose);
}

void Robot::setGlobalPose(const Eigen::Matrix4f& pose)
{
    simox::model::setBasePose(*model_, data_, simox::math::fromMatrix4f(pose));
}

void Robot::setGlobalPoseForRobotNode(const RobotNodePtr& node,
                                      const Eigen::Matrix4f& globalPoseNode)
{
    THROW_VR_EXCEPTION_IF(!hasRobotNode(node),
                          "Robot <" + getName() +
                              ">: setGlobalPoseForRobotNode with a node of another robot");
    // node = base * R  =>  base' = target * R^-1 = target * node^-1 * base
    const simox::Pose& nodePose = data_.globalPose(node->getIndex());
    simox::model::setBasePose(*model_, data_,
                              simox::math::fromMatrix4f(globalPoseNode) * nodePose.inverse() *
                                  data_.basePose);
}

float Robot::getMass() const
{
    float mass = 0.0f;
    for (const auto& n : nodes_)
        mass += n->getMass();
    return mass;
}

Eigen::Vector3f Robot::getCoMGlobal() const
{
    float mass = 0.0f;
    Eigen::Vector3f weighted = Eigen::Vector3f::Zero();
    for (const auto& n : nodes_)
    {
        const float m = n->getMass();
        if (m <= 0.0f)
            continue;
        mass += m;
        weighted += m * n->getCoMGlobal();
    }
    if (mass <= 0.0f)
        return nodes_.front()->getGlobalPosition();
    return weighted / mass;
}

Eigen::Vector3f Robot::getCoMLocal() const
{
    return toLocalCoordinateSystemVec(getCoMGlobal());
}

std::vector<CollisionModelPtr> Robot::getCollisionModels() const
{
    std::vector<CollisionModelPtr> result;
    for (const auto& n : nodes_)
        if (CollisionModelPtr c = n->getCollisionModel())
            result.push_back(std::move(c));
    return result;
}

std::vector<VisualizationNodePtr> Robot::getVisualizationNodes(VisualizationType type) const
{
    std::vector<VisualizationNodePtr> result;
    for (const auto& n : nodes_)
        if (VisualizationNodePtr v = n->getVisualization(type))
            result.push_back(std::move(v));
    return result;
}

std::string Robot::toString() const
{
    std::ostringstream s;
    s << "Robot <" << getName() << "> type <" << getType() << ">: " << nodes_.size() << " nodes, "
      << model_->numberOfJoints() << " joints";
    if (!getFilename().empty())
        s << ", from " << getFilename();
    s << "\n";
    for (const auto& n : nodes_)
        s << "  " << n->toString() << "\n";
    for (const auto& set : nodeSets_)
        s << "  " << set->toString() << "\n";
    for (const auto& e : endEffectors_)
        s << "  " << e->toString() << "\n";
    return s.str();
}

} // namespace VirtualRobot
