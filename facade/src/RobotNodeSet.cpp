#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <iostream>
#include <simox/model/kinematics.hpp>
#include <sstream>

namespace VirtualRobot
{

using simox::model::kNoIndex;
using simox::model::NodeIndex;

namespace
{

NodeIndex resolve(const simox::model::RobotModel& model, const std::string& setName,
                  const std::string& nodeName)
{
    const NodeIndex n = model.findNode(nodeName);
    THROW_VR_EXCEPTION_IF(n == kNoIndex, "RobotNodeSet <" + setName + "> names node <" + nodeName +
                                             ">, which is not present in robot <" + model.name() +
                                             ">");
    return n;
}

} // namespace

RobotNodeSetPtr RobotNodeSet::createRobotNodeSet(const RobotPtr& robot, const std::string& name,
                                                 const std::vector<std::string>& nodeNames,
                                                 const std::string& kinematicRootName,
                                                 const std::string& tcpName, bool registerToRobot)
{
    THROW_VR_EXCEPTION_IF(!robot, "createRobotNodeSet <" + name + ">: the robot is null");
    const simox::model::RobotModel& model = robot->model();
    simox::model::NodeSetSpec spec;
    spec.name = name;
    for (const std::string& n : nodeNames)
        spec.nodes.push_back(resolve(model, name, n));
    spec.kinematicRoot =
        kinematicRootName.empty() ? model.root() : resolve(model, name, kinematicRootName);
    spec.tcp = !tcpName.empty() ? resolve(model, name, tcpName)
                                : (spec.nodes.empty() ? kNoIndex : spec.nodes.back());
    if (registerToRobot)
    {
        robot->setModel(simox::model::withNodeSet(model, spec));
        return robot->getRobotNodeSet(name);
    }
    return RobotNodeSetPtr(new RobotNodeSet(*robot, std::move(spec), robot));
}

RobotNodeSetPtr RobotNodeSet::createRobotNodeSet(const RobotPtr& robot, const std::string& name,
                                                 std::initializer_list<const char*> nodeNames,
                                                 const std::string& kinematicRootName,
                                                 const std::string& tcpName, bool registerToRobot)
{
    return createRobotNodeSet(robot, name,
                              std::vector<std::string>(nodeNames.begin(), nodeNames.end()),
                              kinematicRootName, tcpName, registerToRobot);
}

RobotNodeSetPtr RobotNodeSet::createRobotNodeSet(const RobotPtr& robot, const std::string& name,
                                                 const std::vector<RobotNodePtr>& nodes,
                                                 const RobotNodePtr& kinematicRoot,
                                                 const RobotNodePtr& tcp, bool registerToRobot)
{
    THROW_VR_EXCEPTION_IF(!robot, "createRobotNodeSet <" + name + ">: the robot is null");
    std::vector<std::string> names;
    for (const RobotNodePtr& n : nodes)
    {
        THROW_VR_EXCEPTION_IF(!robot->hasRobotNode(n),
                              "createRobotNodeSet <" + name +
                                  ">: a node is null or belongs to another robot");
        names.push_back(n->getName());
    }
    return createRobotNodeSet(robot, name, names, kinematicRoot ? kinematicRoot->getName() : "",
                              tcp ? tcp->getName() : "", registerToRobot);
}

RobotNodeSet::RobotNodeSet(Robot& robot, simox::model::NodeSetSpec spec, RobotPtr keepAlive)
    : robot_(&robot), keepAlive_(std::move(keepAlive)), spec_(std::move(spec))
{
}

RobotNodeSet::~RobotNodeSet() = default;

RobotPtr RobotNodeSet::getRobot() const
{
    return std::const_pointer_cast<Robot>(
        std::static_pointer_cast<const Robot>(robot_->shared_from_this()));
}

RobotNodePtr RobotNodeSet::nodeAt(NodeIndex index) const
{
    return robot_->getRobotNodeAt(index);
}

RobotNodePtr RobotNodeSet::getNode(int i) const
{
    THROW_VR_EXCEPTION_IF(i < 0 || static_cast<std::size_t>(i) >= spec_.nodes.size(),
                          "RobotNodeSet <" + spec_.name + ">: index " + std::to_string(i) +
                              " out of range, expected 0.." +
                              std::to_string(static_cast<int>(spec_.nodes.size()) - 1));
    return nodeAt(spec_.nodes[static_cast<std::size_t>(i)]);
}

std::vector<RobotNodePtr> RobotNodeSet::getAllRobotNodes() const
{
    std::vector<RobotNodePtr> result;
    result.reserve(spec_.nodes.size());
    for (NodeIndex n : spec_.nodes)
        result.push_back(nodeAt(n));
    return result;
}

bool RobotNodeSet::hasRobotNode(const RobotNodePtr& node) const
{
    return node && robot_->hasRobotNode(node) &&
           std::find(spec_.nodes.begin(), spec_.nodes.end(), node->getIndex()) != spec_.nodes.end();
}

bool RobotNodeSet::hasRobotNode(const std::string& nodeName) const
{
    const NodeIndex n = robot_->model().findNode(nodeName);
    return n != kNoIndex &&
           std::find(spec_.nodes.begin(), spec_.nodes.end(), n) != spec_.nodes.end();
}

RobotNodePtr RobotNodeSet::getTCP() const
{
    return nodeAt(spec_.tcp);
}

RobotNodePtr RobotNodeSet::getKinematicRoot() const
{
    return nodeAt(spec_.kinematicRoot == kNoIndex ? robot_->model().root() : spec_.kinematicRoot);
}

bool RobotNodeSet::isKinematicChain() const
{
    for (std::size_t i = 1; i < spec_.nodes.size(); ++i)
        if (!robot_->model().isAncestorOrSelf(spec_.nodes[i - 1], spec_.nodes[i]))
            return false;
    return true;
}

std::vector<float> RobotNodeSet::getJointValues() const
{
    std::vector<float> result;
    getJointValues(result);
    return result;
}

void RobotNodeSet::getJointValues(std::vector<float>& fillVector) const
{
    fillVector.resize(spec_.nodes.size());
    for (std::size_t i = 0; i < spec_.nodes.size(); ++i)
        fillVector[i] = static_cast<float>(
            simox::model::jointValue(robot_->model(), robot_->data(), spec_.nodes[i]));
}

void RobotNodeSet::getJointValues(Eigen::VectorXf& fillVector) const
{
    fillVector.resize(static_cast<Eigen::Index>(spec_.nodes.size()));
    for (std::size_t i = 0; i < spec_.nodes.size(); ++i)
        fillVector[static_cast<Eigen::Index>(i)] = static_cast<float>(
            simox::model::jointValue(robot_->model(), robot_->data(), spec_.nodes[i]));
}

Eigen::VectorXf RobotNodeSet::getJointValuesEigen() const
{
    Eigen::VectorXf result;
    getJointValues(result);
    return result;
}

void RobotNodeSet::getJointValues(const RobotConfigPtr& config) const
{
    THROW_VR_EXCEPTION_IF(!config,
                          "RobotNodeSet <" + spec_.name + ">: getJointValues into a null config");
    for (NodeIndex n : spec_.nodes)
        config->setConfig(robot_->model().node(n).name, static_cast<float>(simox::model::jointValue(
                                                            robot_->model(), robot_->data(), n)));
}

void RobotNodeSet::setJointValues(const std::vector<float>& values)
{
    setJointValues(
        Eigen::Map<const Eigen::VectorXf>(values.data(), static_cast<Eigen::Index>(values.size())));
}

void RobotNodeSet::setJointValues(const Eigen::VectorXf& values)
{
    THROW_VR_EXCEPTION_IF(values.size() != static_cast<Eigen::Index>(spec_.nodes.size()),
                          "RobotNodeSet <" + spec_.name + ">: setJointValues expected " +
                              std::to_string(spec_.nodes.size()) + " values, got " +
                              std::to_string(values.size()));
    simox::model::setJointValues(robot_->model(), robot_->data(), spec_.nodes,
                                 values.cast<double>());
}

void RobotNodeSet::setJointValues(const RobotConfigPtr& config)
{
    THROW_VR_EXCEPTION_IF(!config,
                          "RobotNodeSet <" + spec_.name + ">: setJointValues from a null config");
    std::vector<NodeIndex> nodes;
    std::vector<double> values;
    for (NodeIndex n : spec_.nodes)
    {
        const std::string& name = robot_->model().node(n).name;
        if (!config->hasConfig(name))
            continue;
        nodes.push_back(n);
        values.push_back(config->getConfig(name));
    }
    simox::model::setJointValues(
        robot_->model(), robot_->data(), nodes,
        Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())));
}

void RobotNodeSet::getJointLimits(Eigen::VectorXf& lo, Eigen::VectorXf& hi) const
{
    lo.resize(static_cast<Eigen::Index>(spec_.nodes.size()));
    hi.resize(lo.size());
    for (std::size_t i = 0; i < spec_.nodes.size(); ++i)
    {
        const simox::model::Joint& j = robot_->model().node(spec_.nodes[i]).joint;
        const bool movable = j.isMovable();
        lo[static_cast<Eigen::Index>(i)] = movable ? static_cast<float>(j.limits.lo) : 0.0f;
        hi[static_cast<Eigen::Index>(i)] = movable ? static_cast<float>(j.limits.hi) : 0.0f;
    }
}

bool RobotNodeSet::checkJointLimits(const std::vector<float>& values) const
{
    return checkJointLimits(
        Eigen::Map<const Eigen::VectorXf>(values.data(), static_cast<Eigen::Index>(values.size())));
}

bool RobotNodeSet::checkJointLimits(const Eigen::VectorXf& values) const
{
    THROW_VR_EXCEPTION_IF(values.size() != static_cast<Eigen::Index>(spec_.nodes.size()),
                          "RobotNodeSet <" + spec_.name + ">: checkJointLimits expected " +
                              std::to_string(spec_.nodes.size()) + " values, got " +
                              std::to_string(values.size()));
    for (std::size_t i = 0; i < spec_.nodes.size(); ++i)
    {
        const RobotNodePtr node = nodeAt(spec_.nodes[i]);
        if (node->isJoint() && !node->checkJointLimits(values[static_cast<Eigen::Index>(i)]))
            return false;
    }
    return true;
}

float RobotNodeSet::getMass() const
{
    float mass = 0.0f;
    for (NodeIndex n : spec_.nodes)
        mass += nodeAt(n)->getMass();
    return mass;
}

Eigen::Vector3f RobotNodeSet::getCoM() const
{
    float mass = 0.0f;
    Eigen::Vector3f weighted = Eigen::Vector3f::Zero();
    for (NodeIndex n : spec_.nodes)
    {
        const RobotNodePtr node = nodeAt(n);
        const float m = node->getMass();
        if (m <= 0.0f)
            continue;
        mass += m;
        weighted += m * node->getCoMGlobal();
    }
    return mass > 0.0f ? Eigen::Vector3f(weighted / mass) : getKinematicRoot()->getGlobalPosition();
}

std::vector<CollisionModelPtr> RobotNodeSet::getCollisionModels() const
{
    std::vector<CollisionModelPtr> result;
    for (NodeIndex n : spec_.nodes)
        if (CollisionModelPtr c = nodeAt(n)->getCollisionModel())
            result.push_back(std::move(c));
    return result;
}

std::string RobotNodeSet::toString() const
{
    std::ostringstream s;
    const simox::model::RobotModel& model = robot_->model();
    s << "RobotNodeSet <" << spec_.name << "> (" << spec_.nodes.size() << " nodes:";
    for (NodeIndex n : spec_.nodes)
        s << ' ' << model.node(n).name;
    s << "), kinematic root <" << getKinematicRoot()->getName() << ">, tcp <"
      << (spec_.tcp == kNoIndex ? std::string() : model.node(spec_.tcp).name) << ">";
    return s.str();
}

void RobotNodeSet::print() const
{
    std::cout << toString() << '\n';
}

} // namespace VirtualRobot
