#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <iostream>
#include <simox/model/kinematics.hpp>
#include <sstream>

namespace VirtualRobot
{

RobotConfig::RobotConfig(const RobotWeakPtr& robot, const std::string& name)
    : robot_(robot), name_(name)
{
}

RobotConfig::RobotConfig(const RobotWeakPtr& robot, const std::string& name,
                         const std::vector<Configuration>& configs, const std::string& tcpName)
    : RobotConfig(robot, name)
{
    for (const Configuration& c : configs)
        setConfig(c);
    tcpName_ = tcpName;
}

RobotConfig::RobotConfig(const RobotWeakPtr& robot, const std::string& name,
                         const std::map<std::string, float>& values, const std::string& tcpName)
    : RobotConfig(robot, name)
{
    for (const auto& [node, value] : values)
        setConfig(node, value);
    tcpName_ = tcpName;
}

bool RobotConfig::setConfig(const std::string& nodeName, float value)
{
    const RobotPtr robot = robot_.lock();
    if (!robot || !robot->hasRobotNode(nodeName))
        return false;
    auto it = std::find_if(values_.begin(), values_.end(),
                           [&](const auto& e) { return e.first == nodeName; });
    if (it == values_.end())
        values_.emplace_back(nodeName, value);
    else
        it->second = value;
    return true;
}

bool RobotConfig::setConfig(const RobotNodePtr& node, float value)
{
    return node && setConfig(node->getName(), value);
}

bool RobotConfig::hasConfig(const std::string& nodeName) const
{
    return std::any_of(values_.begin(), values_.end(),
                       [&](const auto& e) { return e.first == nodeName; });
}

float RobotConfig::getConfig(const std::string& nodeName) const
{
    for (const auto& [name, value] : values_)
        if (name == nodeName)
            return value;
    throw VirtualRobotException("RobotConfig <" + name_ + "> has no value for node <" + nodeName +
                                ">");
}

std::vector<std::string> RobotConfig::getNodeNames() const
{
    std::vector<std::string> result;
    for (const auto& e : values_)
        result.push_back(e.first);
    return result;
}

std::vector<RobotNodePtr> RobotConfig::getNodes() const
{
    std::vector<RobotNodePtr> result;
    if (const RobotPtr robot = robot_.lock())
        for (const auto& e : values_)
            if (RobotNodePtr n = robot->getRobotNode(e.first))
                result.push_back(std::move(n));
    return result;
}

std::map<std::string, float> RobotConfig::getRobotNodeJointValueMap() const
{
    return std::map<std::string, float>(values_.begin(), values_.end());
}

RobotNodePtr RobotConfig::getTCP() const
{
    const RobotPtr robot = robot_.lock();
    return robot && hasTCP() ? robot->getRobotNode(tcpName_) : nullptr;
}

bool RobotConfig::setJointValues()
{
    return setJointValues(robot_.lock());
}

bool RobotConfig::setJointValues(const RobotPtr& robot) const
{
    if (!robot)
        return false;
    std::vector<simox::model::NodeIndex> nodes;
    Eigen::VectorXd q(static_cast<Eigen::Index>(values_.size()));
    for (const auto& [name, value] : values_)
    {
        const simox::model::NodeIndex n = robot->model().findNode(name);
        if (n == simox::model::kNoIndex)
            continue; // another robot may lack some nodes; Simox skips them too
        q[static_cast<Eigen::Index>(nodes.size())] = value;
        nodes.push_back(n);
    }
    q.conservativeResize(static_cast<Eigen::Index>(nodes.size()));
    simox::model::setJointValues(robot->model(), robot->data(), nodes, q);
    return true;
}

RobotConfigPtr RobotConfig::clone(const RobotPtr& newRobot) const
{
    auto copy = std::make_shared<RobotConfig>(newRobot ? RobotWeakPtr(newRobot) : robot_, name_);
    copy->tcpName_ = tcpName_;
    for (const auto& [name, value] : values_)
        copy->setConfig(name, value);
    return copy;
}

std::string RobotConfig::createXMLString(const std::map<std::string, float>& values,
                                         const std::string& name, const std::string& tcpName,
                                         int tabs)
{
    const std::string t(static_cast<std::size_t>(std::max(tabs, 0)), '\t');
    std::ostringstream s;
    s << t << "<Configuration name='" << name << "'";
    if (!tcpName.empty())
        s << " tcp='" << tcpName << "'";
    s << ">\n";
    s.precision(9);
    for (const auto& [node, value] : values)
        s << t << "\t<Node name='" << node << "' unit='radian' value='" << value << "'/>\n";
    s << t << "</Configuration>\n";
    return s.str();
}

std::string RobotConfig::toXML(int tabs) const
{
    return createXMLString(getRobotNodeJointValueMap(), name_, tcpName_, tabs);
}

void RobotConfig::print() const
{
    std::cout << "RobotConfig <" << name_ << ">";
    if (hasTCP())
        std::cout << " tcp <" << tcpName_ << ">";
    std::cout << '\n';
    for (const auto& [name, value] : values_)
        std::cout << "  " << name << " = " << value << '\n';
}

} // namespace VirtualRobot
