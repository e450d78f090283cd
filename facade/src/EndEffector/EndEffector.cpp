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
#include <simox/collision/collision_world.hpp>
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
    for (const auto& a : actors_)
        a->open();
}

namespace
{

/// One joint of an actor while closing.
struct ClosingJoint
{
    RobotNodePtr node;
    float direction = 1.0f;
    bool moving = false;
    float travelled = 0.0f; ///< for limitless joints, which never reach a limit
};

/// One node with collision geometry of an actor, with the collisions that stop it.
struct ClosingBody
{
    RobotNodePtr node;
    std::uint8_t mode = simox::model::ConsiderAll;
};

struct ClosingActor
{
    EndEffectorActorPtr actor;
    std::vector<ClosingJoint> joints;
    std::vector<ClosingBody> bodies;
};

constexpr float kFullTurn = 6.2831853f;

} // namespace

std::vector<EndEffector::ContactInfo> EndEffector::closeActors(const SceneObjectSetPtr& obstacles,
                                                               float stepSize)
{
    return closeActors(obstacles ? obstacles->getSceneObjects() : std::vector<SceneObjectPtr>{},
                       stepSize);
}

std::vector<EndEffector::ContactInfo> EndEffector::closeActors(const SceneObjectPtr& obstacle,
                                                               float stepSize)
{
    return closeActors(
        obstacle ? std::vector<SceneObjectPtr>{obstacle} : std::vector<SceneObjectPtr>{}, stepSize);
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
EndEffector::closeActors(const std::vector<SceneObjectPtr>& obstacles, float stepSize)
{
    if (!(stepSize > 0.0f) || !std::isfinite(stepSize))
        throw VirtualRobotException("closeActors of end effector '" + spec_.name +
                                    "': expected a finite step size > 0, got " +
                                    std::to_string(stepSize));
    const CollisionCheckerPtr checker = getCollisionChecker();

    std::vector<SceneObjectPtr> targets;
    for (const SceneObjectPtr& o : obstacles)
        if (o && o->getCollisionModel())
            targets.push_back(o);
    std::vector<RobotNodePtr> statics;
    for (const RobotNodePtr& n : getStatics())
        if (n && n->getCollisionModel())
            statics.push_back(n);
    std::vector<ClosingActor> closing;
    for (const EndEffectorActorPtr& actor : getActors())
    {
        ClosingActor c;
        c.actor = actor;
        for (const EndEffectorActor::ActorDefinition& d : actor->getDefinition())
        {
            if (d.robotNode->isJoint())
                c.joints.push_back({d.robotNode, d.directionAndSpeed, false, 0.0f});
            if (d.robotNode->getCollisionModel())
                c.bodies.push_back({d.robotNode, static_cast<std::uint8_t>(d.colMode)});
        }
        closing.push_back(std::move(c));
    }

    // The hand as a collision world: the actors' and statics' links, the targets as objects at
    // their poses; the checker's cache supplies the backend models. The link rule is the set
    // queries' (adjacent links and IgnoreCollision; rigid pairs are checked).
    simox::collision::CollisionWorldOptions rules;
    rules.ignoreRigidPairs = false;
    simox::collision::CollisionWorldBuilder builder(checker->getBackend(), rules);
    builder.setModelSource([&checker](const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
                           { return checker->getBackendModel(mesh); });
    std::vector<simox::model::NodeIndex> handNodes;
    for (const ClosingActor& actor : closing)
        for (const ClosingBody& body : actor.bodies)
            handNodes.push_back(body.node->getIndex());
    for (const RobotNodePtr& s : statics)
        handNodes.push_back(s->getIndex());
    builder.setRobot(robot_->modelPtr(), handNodes);
    std::vector<simox::collision::BodyIndex> targetBodies;
    for (std::size_t t = 0; t < targets.size(); ++t)
        targetBodies.push_back(
            builder.addObject("#target " + std::to_string(t) + " " + targets[t]->getName(),
                              targets[t]->getCollisionModel()->getTriMeshModel(),
                              simox::math::fromMatrix4f(targets[t]->getGlobalPose())));
    const simox::collision::CollisionWorldPtr world = builder.build();
    auto bodyOf = [&](const RobotNodePtr& node)
    { return static_cast<simox::collision::BodyIndex>(world->linkBody(node->getIndex())); };
    // Per actor: its bodies against the targets, and against the other actors and the statics
    // (as the bodies' considerCollisions bits say).
    std::vector<simox::collision::PairSet> targetPairs, handPairs;
    for (std::size_t index = 0; index < closing.size(); ++index)
    {
        std::vector<simox::collision::BodyIndex> touching, againstActors, againstStatics, others,
            staticBodies;
        for (const ClosingBody& body : closing[index].bodies)
        {
            if (body.mode != simox::model::ConsiderNone)
                touching.push_back(bodyOf(body.node));
            if ((body.mode & simox::model::ConsiderActors) != 0)
                againstActors.push_back(bodyOf(body.node));
            if ((body.mode & simox::model::ConsiderStatic) != 0)
                againstStatics.push_back(bodyOf(body.node));
        }
        for (std::size_t other = 0; other < closing.size(); ++other)
            if (other != index)
                for (const ClosingBody& body : closing[other].bodies)
                    others.push_back(bodyOf(body.node));
        for (const RobotNodePtr& s : statics)
            staticBodies.push_back(bodyOf(s));
        const std::size_t n = world->numberOfBodies();
        targetPairs.push_back(world->pairsBetween(simox::collision::BodyGroup(n, touching),
                                                  simox::collision::BodyGroup(n, targetBodies)));
        const simox::collision::PairSet withActors = world->pairsBetween(
            simox::collision::BodyGroup(n, againstActors), simox::collision::BodyGroup(n, others));
        const simox::collision::PairSet withStatics =
            world->pairsBetween(simox::collision::BodyGroup(n, againstStatics),
                                simox::collision::BodyGroup(n, staticBodies));
        std::vector<simox::collision::BodyPair> both = withActors.pairs();
        both.insert(both.end(), withStatics.pairs().begin(), withStatics.pairs().end());
        handPairs.emplace_back(n, std::move(both));
    }
    simox::collision::WorldScratch scratch;
    // The collisions of actor `index` at the current joint values; the target hits are
    // collected in `hits` (body, target).
    auto actorCollides =
        [&](std::size_t index, std::vector<std::pair<RobotNodePtr, SceneObjectPtr>>& hits)
    {
        hits.clear();
        simox::collision::WorldCollisionRequest request;
        request.scope.pairs = &targetPairs[index];
        request.stopAtFirst = false;
        const simox::collision::WorldCollisionResult result =
            world->collide(robot_->data(), request, scratch);
        for (const simox::collision::BodyPair& pair : result.pairs)
        {
            const bool firstIsLink =
                world->body(pair.first).kind == simox::collision::BodyKind::Link;
            const simox::collision::Body& link =
                world->body(firstIsLink ? pair.first : pair.second);
            const simox::collision::Body& target =
                world->body(firstIsLink ? pair.second : pair.first);
            hits.emplace_back(nodeAt(link.node), targets[target.objectSlot]);
        }
        if (result.collision)
            return true;
        return world->inCollision(robot_->data(), &handPairs[index], scratch);
    };

    std::vector<ContactInfo> contacts;
    std::vector<std::pair<RobotNodePtr, SceneObjectPtr>> hits;
    // Each run that moved a joint brings it at least one step closer to its limit, so the
    // runs end; the cap only guards against a joint that a propagation keeps moving back.
    const int maxRuns = 2 + static_cast<int>(kFullTurn / stepSize);
    for (int run = 0; run < maxRuns; ++run)
    {
        contacts.clear();
        for (ClosingActor& actor : closing)
            for (ClosingJoint& joint : actor.joints)
            {
                joint.moving = true;
                joint.travelled = 0.0f;
            }
        int rounds = 0;
        for (bool anyMoving = true; anyMoving;)
        {
            anyMoving = false;
            ++rounds;
            for (std::size_t index = 0; index < closing.size(); ++index)
                for (ClosingJoint& joint : closing[index].joints)
                {
                    if (!joint.moving)
                        continue;
                    const float before = joint.node->getJointValue();
                    float after = before + stepSize * joint.direction;
                    bool lastStep = false;
                    if (joint.node->isLimitless())
                    {
                        joint.travelled += std::abs(after - before);
                        lastStep = joint.travelled >= kFullTurn;
                    }
                    else
                    {
                        // The last step ends on the limit, so that a free hand closes fully.
                        const float lo = joint.node->getJointLimitLo();
                        const float hi = joint.node->getJointLimitHi();
                        if ((joint.direction > 0.0f && before >= hi) ||
                            (joint.direction < 0.0f && before <= lo) || joint.direction == 0.0f)
                        {
                            joint.moving = false;
                            continue;
                        }
                        lastStep = after >= hi || after <= lo;
                        after = std::clamp(after, lo, hi);
                    }
                    joint.node->setJointValue(after);
                    if (actorCollides(index, hits))
                    {
                        joint.node->setJointValue(before);
                        joint.moving = false;
                        for (const auto& [body, obstacle] : hits)
                            addContact(contacts, closing[index].actor, joint.node, before, after,
                                       body, obstacle);
                        continue;
                    }
                    if (lastStep)
                        joint.moving = false;
                    anyMoving = anyMoving || joint.moving;
                }
        }
        if (rounds <= 2)
            break;
    }
    return contacts;
}

void EndEffector::addContact(std::vector<ContactInfo>& contacts, const EndEffectorActorPtr& actor,
                             const RobotNodePtr& joint, float before, float after,
                             const RobotNodePtr& body, const SceneObjectPtr& obstacle)
{
    for (const ContactInfo& c : contacts)
        if (c.robotNode == body && c.obstacle == obstacle)
            return; // one contact per (finger part, obstacle)
    ContactInfo contact;
    contact.eef = self();
    contact.actor = actor;
    contact.robotNode = body;
    contact.obstacle = obstacle;
    // Measured with the blocked step undone: a small positive distance.
    contact.distance = getCollisionChecker()->calculateDistance(
        body->getCollisionModel(), obstacle->getCollisionModel(), contact.contactPointFingerGlobal,
        contact.contactPointObstacleGlobal);
    const Eigen::Matrix4f toObject = obstacle->getGlobalPose().inverse();
    contact.contactPointFingerLocal =
        (toObject * contact.contactPointFingerGlobal.homogeneous()).head<3>();
    contact.contactPointObstacleLocal =
        (toObject * contact.contactPointObstacleGlobal.homogeneous()).head<3>();
    // Where the finger point goes with one more step of the blocked joint.
    const Eigen::Matrix4f bodyPose = body->getGlobalPose();
    const Eigen::Vector3f onBody =
        (bodyPose.inverse() * contact.contactPointFingerGlobal.homogeneous()).head<3>();
    joint->setJointValue(after);
    const Eigen::Vector3f moved = (body->getGlobalPose() * onBody.homogeneous()).head<3>();
    joint->setJointValue(before);
    const Eigen::Vector3f direction = moved - contact.contactPointFingerGlobal;
    if (direction.norm() > 0.0f)
        contact.approachDirectionGlobal = direction.normalized();
    contacts.push_back(std::move(contact));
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
