#include "facade_contact.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/EndEffector/EndEffectorActor.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <simox/grasping/close_actors.hpp>
#include <simox/math/pose.hpp>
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
    simox::grasping::openActorsToLimits(robot_->model(), spec_, robot_->data());
}

namespace
{

std::vector<SceneObjectPtr> asVector(const SceneObjectSetPtr& set)
{
    return set ? set->getSceneObjects() : std::vector<SceneObjectPtr>{};
}

std::vector<SceneObjectPtr> asVector(const SceneObjectPtr& object)
{
    return object ? std::vector<SceneObjectPtr>{object} : std::vector<SceneObjectPtr>{};
}

/// The obstacles with a collision model, as grasp targets at their current poses.
std::vector<simox::grasping::HandTarget> targetsOf(const std::vector<SceneObjectPtr>& objects)
{
    std::vector<simox::grasping::HandTarget> targets;
    for (const SceneObjectPtr& o : objects)
        targets.push_back({o->getName(), o->getCollisionModel()->getTriMeshModel(),
                           simox::math::fromMatrix4f(o->getGlobalPose())});
    return targets;
}

std::vector<SceneObjectPtr> withCollisionModel(const std::vector<SceneObjectPtr>& objects)
{
    std::vector<SceneObjectPtr> result;
    for (const SceneObjectPtr& o : objects)
        if (o && o->getCollisionModel() && o->getCollisionModel()->getTriMeshModel())
            result.push_back(o);
    return result;
}

} // namespace

std::vector<EndEffector::ContactInfo> EndEffector::openActors(const SceneObjectSetPtr& obstacles,
                                                              float stepSize)
{
    return moveActors(asVector(obstacles), stepSize, false);
}

std::vector<EndEffector::ContactInfo> EndEffector::openActors(const SceneObjectPtr& obstacle,
                                                              float stepSize)
{
    return moveActors(asVector(obstacle), stepSize, false);
}

std::vector<EndEffector::ContactInfo> EndEffector::closeActors(const SceneObjectSetPtr& obstacles,
                                                               float stepSize)
{
    return moveActors(asVector(obstacles), stepSize, true);
}

std::vector<EndEffector::ContactInfo> EndEffector::closeActors(const SceneObjectPtr& obstacle,
                                                               float stepSize)
{
    return moveActors(asVector(obstacle), stepSize, true);
}

std::vector<EndEffector::ContactInfo>
EndEffector::closeActors(const std::vector<SceneObjectPtr>& obstacles, float stepSize)
{
    return moveActors(obstacles, stepSize, true);
}

void EndEffector::setCollisionChecker(CollisionCheckerPtr checker)
{
    checker_ = std::move(checker);
}

CollisionCheckerPtr EndEffector::getCollisionChecker()
{
    if (!checker_)
        checker_ = std::make_shared<CollisionChecker>();
    return checker_;
}

std::vector<EndEffector::ContactInfo>
EndEffector::moveActors(const std::vector<SceneObjectPtr>& obstacles, float stepSize, bool close)
{
    if (!(stepSize > 0.0f) || !std::isfinite(stepSize))
        throw VirtualRobotException(std::string(close ? "closeActors" : "openActors") +
                                    " of end effector '" + spec_.name +
                                    "': expected a finite step size > 0, got " +
                                    std::to_string(stepSize));
    const CollisionCheckerPtr checker = getCollisionChecker();
    const std::vector<SceneObjectPtr> targets = withCollisionModel(obstacles);
    // The checker's cache supplies the backend models, so repeated closing builds none.
    simox::grasping::HandWorldOptions options;
    options.modelSource = [&checker](const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
    { return checker->getBackendModel(mesh); };
    const simox::grasping::HandWorld hand(robot_->modelPtr(), spec_.name, checker->getBackend(),
                                          targetsOf(targets), options);
    simox::grasping::CloseActorsRequest request;
    request.stepSize = stepSize;
    request.motion = close ? simox::grasping::ActorMotion::Close : simox::grasping::ActorMotion::Open;
    simox::collision::WorldScratch scratch;
    const simox::grasping::CloseActorsResult result =
        simox::grasping::moveActors(hand, robot_->data(), request, scratch);

    const std::vector<EndEffectorActorPtr> actors = getActors();
    std::vector<ContactInfo> contacts;
    for (const simox::grasping::ContactInfo& c : result.contacts)
        contacts.push_back(facadeContact(c, self(),
                                         c.actor < actors.size() ? actors[c.actor] : nullptr,
                                         nodeAt(c.link), targets[c.target]));
    return contacts;
}

void EndEffector::addStaticPartContacts(const SceneObjectPtr& obstacle,
                                        std::vector<ContactInfo>& contacts,
                                        const Eigen::Vector3f& approachDir, float maxDistance)
{
    const std::vector<SceneObjectPtr> targets = withCollisionModel(asVector(obstacle));
    THROW_VR_EXCEPTION_IF(targets.empty(), "addStaticPartContacts of end effector '" + spec_.name +
                                               "': expected an obstacle with a collision model");
    const CollisionCheckerPtr checker = getCollisionChecker();
    simox::grasping::HandWorldOptions options;
    options.modelSource = [&checker](const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
    { return checker->getBackendModel(mesh); };
    const simox::grasping::HandWorld hand(robot_->modelPtr(), spec_.name, checker->getBackend(),
                                          targetsOf(targets), options);
    std::vector<simox::grasping::ContactInfo> found;
    for (const ContactInfo& c : contacts)
        if (c.obstacle == obstacle && c.robotNode)
        {
            simox::grasping::ContactInfo existing;
            existing.link = c.robotNode->getIndex();
            found.push_back(existing);
        }
    const std::size_t before = found.size();
    simox::grasping::addStaticPartContacts(hand, robot_->data(), 0,
                                           -approachDir.cast<double>(), found, maxDistance);
    for (std::size_t i = before; i < found.size(); ++i)
        contacts.push_back(
            facadeContact(found[i], self(), nullptr, nodeAt(found[i].link), obstacle));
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
