#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/EndEffector/EndEffectorActor.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <iostream>
#include <sstream>

namespace VirtualRobot
{

EndEffector::EndEffector(Robot& robot, simox::model::EndEffectorSpec spec)
    : robot_(&robot), spec_(std::move(spec))
{
    for (const simox::model::ActorSpec& a : spec_.actors)
        actors_.emplace_back(new EndEffectorActor(robot, a));
}

EndEffector::~EndEffector() = default;

RobotPtr EndEffector::getRobot() const
{
    return std::const_pointer_cast<Robot>(
        std::static_pointer_cast<const Robot>(robot_->shared_from_this()));
}

EndEffectorPtr EndEffector::self() const
{
    return EndEffectorPtr(getRobot(), const_cast<EndEffector*>(this));
}

const std::string& EndEffector::getRobotType() const
{
    return robot_->getType();
}

RobotNodePtr EndEffector::nodeAt(simox::model::NodeIndex index) const
{
    return robot_->getRobotNodeAt(index);
}

RobotNodePtr EndEffector::getBase() const
{
    return nodeAt(spec_.base);
}

RobotNodePtr EndEffector::getTcp() const
{
    return nodeAt(spec_.tcp);
}

std::string EndEffector::getTcpName() const
{
    const RobotNodePtr tcp = getTcp();
    return tcp ? tcp->getName() : std::string();
}

RobotNodePtr EndEffector::getGCP() const
{
    return nodeAt(spec_.gcp);
}

std::vector<RobotNodePtr> EndEffector::getStatics() const
{
    std::vector<RobotNodePtr> result;
    for (simox::model::NodeIndex n : spec_.statics)
        result.push_back(nodeAt(n));
    return result;
}

std::vector<EndEffectorActorPtr> EndEffector::getActors() const
{
    const RobotPtr robot = getRobot();
    std::vector<EndEffectorActorPtr> result;
    for (const auto& a : actors_)
        result.emplace_back(robot, a.get());
    return result;
}

EndEffectorActorPtr EndEffector::getActor(const std::string& name) const
{
    for (const auto& a : actors_)
        if (a->getName() == name)
            return EndEffectorActorPtr(getRobot(), a.get());
    return nullptr;
}

bool EndEffector::hasActor(const std::string& name) const
{
    return getActor(name) != nullptr;
}

std::vector<RobotNodePtr> EndEffector::getAllNodes() const
{
    std::vector<RobotNodePtr> result = getStatics();
    for (const auto& a : actors_)
        for (RobotNodePtr& n : a->getRobotNodes())
            result.push_back(std::move(n));
    return result;
}

std::vector<CollisionModelPtr> EndEffector::getCollisionModels() const
{
    std::vector<CollisionModelPtr> result;
    for (const RobotNodePtr& n : getAllNodes())
        if (CollisionModelPtr c = n->getCollisionModel())
            result.push_back(std::move(c));
    return result;
}

RobotConfigPtr EndEffector::getPreshape(const std::string& name) const
{
    for (const simox::model::ConfigurationSpec& p : spec_.preshapes)
    {
        if (p.name != name)
            continue;
        auto config = std::make_shared<RobotConfig>(getRobot(), p.name);
        for (const auto& [node, value] : p.values)
            config->setConfig(node, static_cast<float>(value));
        config->setTCP(p.tcp);
        return config;
    }
    return nullptr;
}

std::vector<RobotConfigPtr> EndEffector::getPreshapes() const
{
    std::vector<RobotConfigPtr> result;
    for (const simox::model::ConfigurationSpec& p : spec_.preshapes)
        result.push_back(getPreshape(p.name));
    return result;
}

std::vector<std::string> EndEffector::getPreshapeNames() const
{
    std::vector<std::string> result;
    for (const simox::model::ConfigurationSpec& p : spec_.preshapes)
        result.push_back(p.name);
    return result;
}

bool EndEffector::hasPreshape(const std::string& name) const
{
    for (const simox::model::ConfigurationSpec& p : spec_.preshapes)
        if (p.name == name)
            return true;
    return false;
}

bool EndEffector::setPreshape(const std::string& name)
{
    const RobotConfigPtr config = getPreshape(name);
    return config && config->setJointValues();
}

RobotConfigPtr EndEffector::getConfiguration() const
{
    auto config = std::make_shared<RobotConfig>(getRobot(), spec_.name);
    for (const auto& a : actors_)
        for (const RobotNodePtr& n : a->getRobotNodes())
            config->setConfig(n->getName(), n->getJointValue());
    return config;
}

void EndEffector::openActors()
{
    for (const auto& a : actors_)
        a->open();
}

namespace
{
[[noreturn]] void closeActorsUnavailable()
{
    throw VirtualRobotException("closeActors needs a collision checker: not available yet");
}
} // namespace

std::vector<EndEffector::ContactInfo>
EndEffector::closeActors(const SceneObjectSetPtr& /*obstacles*/, float /*stepSize*/)
{
    closeActorsUnavailable();
}

std::vector<EndEffector::ContactInfo> EndEffector::closeActors(const SceneObjectPtr& /*obstacle*/,
                                                               float /*stepSize*/)
{
    closeActorsUnavailable();
}

std::vector<EndEffector::ContactInfo>
EndEffector::closeActors(const std::vector<SceneObjectPtr>& /*obstacles*/, float /*stepSize*/)
{
    closeActorsUnavailable();
}

std::string EndEffector::toString() const
{
    std::ostringstream s;
    s << "EndEffector <" << spec_.name << ">: base <" << getBase()->getName() << ">, tcp <"
      << getTcpName() << ">, gcp <" << getGCP()->getName() << ">, " << actors_.size() << " actors, "
      << spec_.statics.size() << " statics, " << spec_.preshapes.size() << " preshapes";
    return s.str();
}

void EndEffector::print() const
{
    std::cout << toString() << '\n';
}

} // namespace VirtualRobot
