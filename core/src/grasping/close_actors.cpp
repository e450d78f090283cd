#include <simox/core/exception.hpp>
#include <simox/grasping/close_actors.hpp>
#include <simox/model/kinematics.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace simox::grasping
{

namespace
{

constexpr double kFullTurn = 2.0 * M_PI;

void checkRequest(const HandWorld& hand, const model::RobotData& data,
                  const CloseActorsRequest& request)
{
    SIMOX_THROW_IF(!(request.stepSize > 0.0) || !std::isfinite(request.stepSize),
                   "closeActors of end effector '" + hand.endEffector().name +
                       "': expected a finite step size > 0, got " +
                       std::to_string(request.stepSize));
    SIMOX_THROW_IF(data.q.size() != hand.model().nq(),
                   "closeActors of end effector '" + hand.endEffector().name + "': expected " +
                       std::to_string(hand.model().nq()) + " joint values, got " +
                       std::to_string(data.q.size()));
    SIMOX_THROW_IF(request.targetPoses && request.targetPoses->size() != hand.numberOfTargets(),
                   "closeActors of end effector '" + hand.endEffector().name + "': expected " +
                       std::to_string(hand.numberOfTargets()) + " target poses, got " +
                       std::to_string(request.targetPoses->size()));
}

/// The contact of `body` with the target body `targetBody`, measured at the current (unblocked)
/// configuration; `after` is the blocked joint value, to find the approach direction.
ContactInfo measureContact(const HandWorld& hand, model::RobotData& data,
                           const std::vector<Pose>* targetPoses, collision::BodyIndex body,
                           collision::BodyIndex targetBody, model::NodeIndex joint, double after)
{
    const collision::CollisionWorld& world = hand.world();
    const collision::Body& link = world.body(body);
    const collision::Body& target = world.body(targetBody);
    const Pose linkPose = world.bodyPose(body, data, targetPoses);
    const Pose targetPose = world.bodyPose(targetBody, data, targetPoses);
    const collision::DistanceResult d = hand.contactBackend().distance(
        hand.contactModel(body), linkPose, hand.contactModel(targetBody), targetPose, {});
    ContactInfo contact;
    contact.link = link.node;
    contact.joint = joint;
    contact.target = target.objectSlot;
    contact.distance = d.distance;
    contact.contactPointFingerGlobal = d.pointOnA;
    contact.contactPointObstacleGlobal = d.pointOnB;
    // The target's own frame (its mesh's frame is the object's).
    const Pose toObject = (targetPoses ? (*targetPoses)[target.objectSlot]
                                       : hand.target(target.objectSlot).pose)
                              .inverse(Eigen::Isometry);
    contact.contactPointFingerLocal = toObject * d.pointOnA;
    contact.contactPointObstacleLocal = toObject * d.pointOnB;
    // Where the finger point goes with one more step of the blocked joint.
    const model::RobotModel& model = hand.model();
    const Eigen::Vector3d onLink = data.globalPose(link.node).inverse(Eigen::Isometry) * d.pointOnA;
    const double before = model::jointValue(model, data, joint);
    model::setJointValue(model, data, joint, after);
    const Eigen::Vector3d moved = data.globalPose(link.node) * onLink;
    model::setJointValue(model, data, joint, before);
    const Eigen::Vector3d direction = moved - d.pointOnA;
    if (direction.norm() > 0.0)
        contact.approachDirectionGlobal = direction.normalized();
    return contact;
}

bool hasContact(const std::vector<ContactInfo>& contacts, model::NodeIndex link, std::size_t target)
{
    return std::any_of(contacts.begin(), contacts.end(), [&](const ContactInfo& c)
                       { return c.link == link && c.target == target; });
}

/// A measured clearance of one pair set: while the joints' motion since the measurement cannot
/// have closed it (HandWorld::Reach), a collision query of the set would say "free" and is
/// skipped. Close to contact (less than two rounds of steps left) the queries are made again;
/// measuring resumes after a run of free queries, waiting longer each time it was in vain.
struct Clearance
{
    bool known = false;
    bool measuring = true;
    double distance = 0.0;
    Eigen::VectorXd reference;
    int freeQueries = 0;
    int wait = 4;

    double motionSince(const std::vector<HandWorld::Reach>& reach, const Eigen::VectorXd& q) const
    {
        double moved = 0.0;
        for (const HandWorld::Reach& r : reach)
            moved += r.perUnit * std::abs(q[r.joint] - reference[r.joint]);
        return moved;
    }
};

/// Whether a collision query of `pairs` (movable by `reach`) can be answered "free" without
/// the backend; measures the clearance when it is due. Counts distance queries in `queries`.
bool certainlyFree(const HandWorld& hand, const model::RobotData& data,
                   const collision::PairSet& pairs, const std::vector<HandWorld::Reach>& reach,
                   const std::vector<Pose>* targetPoses, double roundMotion, Clearance& c,
                   std::size_t& queries, collision::WorldScratch& scratch, bool enabled)
{
    if (!enabled)
        return false;
    const double margin = hand.clearanceMargin();
    if (c.known && c.motionSince(reach, data.q) < c.distance - margin)
        return true;
    if (!c.measuring)
        return false;
    collision::WorldDistanceRequest request;
    request.scope.pairs = &pairs;
    request.scope.objectPoses = targetPoses;
    // Farther than some 50 rounds of motion needs no exact answer (cheaper to measure).
    if (roundMotion > 0.0)
        request.upperBound = 50.0 * roundMotion + margin;
    ++queries;
    const collision::WorldDistanceResult d = hand.world().distance(data, request, scratch);
    c.known = true;
    c.distance = std::min(d.distance, request.upperBound);
    c.reference = data.q;
    if (c.distance < 2.0 * roundMotion + margin)
    {
        c.measuring = false;
        c.freeQueries = 0;
    }
    return c.distance > margin;
}

/// After a query the backend answered: a run of free answers while close resumes measuring.
void answered(Clearance& c, bool collides)
{
    if (c.measuring)
        return;
    c.freeQueries = collides ? 0 : c.freeQueries + 1;
    if (c.freeQueries >= c.wait)
    {
        c.measuring = true;
        c.wait *= 2;
    }
}

struct MovingJoint
{
    model::NodeIndex node;
    double direction;
    bool moving = false;
    double travelled = 0.0; ///< for limitless joints, which never reach a limit
};

} // namespace

CloseActorsResult moveActors(const HandWorld& hand, model::RobotData& data,
                             const CloseActorsRequest& request, collision::WorldScratch& scratch)
{
    checkRequest(hand, data, request);
    const model::RobotModel& model = hand.model();
    const collision::CollisionWorld& world = hand.world();
    const double sign = request.motion == ActorMotion::Close ? 1.0 : -1.0;
    const double step = request.stepSize;
    std::vector<std::vector<MovingJoint>> joints;
    for (const HandWorld::Actor& actor : hand.actors())
    {
        joints.emplace_back();
        for (const HandWorld::ActorJoint& j : actor.joints)
            joints.back().push_back({j.node, sign * j.direction});
    }

    // What one round of steps of each actor can move its pairs at most.
    std::vector<double> targetRound(joints.size(), 0.0), handRound(joints.size(), 0.0);
    for (std::size_t a = 0; a < joints.size(); ++a)
        for (const MovingJoint& j : joints[a])
        {
            const model::JointIndex q = model.node(j.node).jointIndex;
            for (const HandWorld::Reach& r : hand.actors()[a].targetReach)
                if (r.joint == q)
                    targetRound[a] += r.perUnit * step;
            for (const HandWorld::Reach& r : hand.actors()[a].handReach)
                if (r.joint == q)
                    handRound[a] += r.perUnit * step;
        }
    std::vector<Clearance> targetClearance(joints.size()), handClearance(joints.size());

    CloseActorsResult result;
    collision::WorldCollisionRequest targetQuery;
    targetQuery.scope.objectPoses = request.targetPoses;
    targetQuery.stopAtFirst = false;
    // Each run that moved a joint brings it at least one step closer to its limit, so the
    // runs end; the cap only guards against a joint that a propagation keeps moving back.
    const int maxRuns = 2 + static_cast<int>(kFullTurn / step);
    for (int run = 0; run < maxRuns; ++run)
    {
        ++result.runs;
        result.contacts.clear();
        for (std::vector<MovingJoint>& actor : joints)
            for (MovingJoint& joint : actor)
            {
                joint.moving = true;
                joint.travelled = 0.0;
            }
        int rounds = 0;
        for (bool anyMoving = true; anyMoving;)
        {
            anyMoving = false;
            ++rounds;
            for (std::size_t a = 0; a < joints.size(); ++a)
                for (MovingJoint& joint : joints[a])
                {
                    if (!joint.moving)
                        continue;
                    const model::Joint& spec = model.node(joint.node).joint;
                    const double before = model::jointValue(model, data, joint.node);
                    double after = before + step * joint.direction;
                    bool lastStep = false;
                    if (spec.limits.limitless)
                    {
                        joint.travelled += std::abs(after - before);
                        lastStep = joint.travelled >= kFullTurn;
                    }
                    else
                    {
                        // The last step ends on the limit, so that a free hand closes fully.
                        const double lo = spec.limits.lo;
                        const double hi = spec.limits.hi;
                        if ((joint.direction > 0.0 && before >= hi) ||
                            (joint.direction < 0.0 && before <= lo) || joint.direction == 0.0)
                        {
                            joint.moving = false;
                            continue;
                        }
                        lastStep = after >= hi || after <= lo;
                        after = std::clamp(after, lo, hi);
                    }
                    model::setJointValue(model, data, joint.node, after);
                    const HandWorld::Actor& actor = hand.actors()[a];
                    targetQuery.scope.pairs = &actor.againstTargets;
                    collision::WorldCollisionResult hits;
                    if (!actor.againstTargets.empty() &&
                        !certainlyFree(hand, data, actor.againstTargets, actor.targetReach,
                                       request.targetPoses, targetRound[a], targetClearance[a],
                                       result.distanceQueries, scratch, request.useClearance))
                    {
                        ++result.collisionQueries;
                        hits = world.collide(data, targetQuery, scratch);
                        answered(targetClearance[a], hits.collision);
                    }
                    bool collides = hits.collision;
                    if (!collides && !actor.againstHand.empty() &&
                        !certainlyFree(hand, data, actor.againstHand, actor.handReach,
                                       request.targetPoses, handRound[a], handClearance[a],
                                       result.distanceQueries, scratch, request.useClearance))
                    {
                        ++result.collisionQueries;
                        collides = world.inCollision(data, &actor.againstHand, scratch);
                        answered(handClearance[a], collides);
                    }
                    if (collides)
                    {
                        model::setJointValue(model, data, joint.node, before);
                        joint.moving = false;
                        for (const collision::BodyPair& pair : hits.pairs)
                        {
                            const bool firstIsLink =
                                world.body(pair.first).kind == collision::BodyKind::Link;
                            const collision::BodyIndex link = firstIsLink ? pair.first : pair.second;
                            const collision::BodyIndex target = firstIsLink ? pair.second : pair.first;
                            if (hasContact(result.contacts, world.body(link).node,
                                           world.body(target).objectSlot))
                                continue; // one contact per (finger part, target)
                            ContactInfo contact = measureContact(hand, data, request.targetPoses,
                                                                 link, target, joint.node, after);
                            contact.actor = a;
                            result.contacts.push_back(contact);
                        }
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
    return result;
}

CloseActorsResult closeActors(const HandWorld& hand, model::RobotData& data, double stepSize,
                              collision::WorldScratch& scratch)
{
    CloseActorsRequest request;
    request.stepSize = stepSize;
    return moveActors(hand, data, request, scratch);
}

CloseActorsResult openActors(const HandWorld& hand, model::RobotData& data, double stepSize,
                             collision::WorldScratch& scratch)
{
    CloseActorsRequest request;
    request.stepSize = stepSize;
    request.motion = ActorMotion::Open;
    return moveActors(hand, data, request, scratch);
}

void openActorsToLimits(const model::RobotModel& model, const model::EndEffectorSpec& eef,
                        model::RobotData& data)
{
    std::vector<model::NodeIndex> nodes;
    std::vector<double> values;
    for (const model::ActorSpec& actor : eef.actors)
        for (const model::ActorNodeSpec& n : actor.nodes)
        {
            const model::Joint& joint = model.node(n.node).joint;
            if (!joint.isMovable())
                continue;
            // Closing moves along `direction`, so opening ends at the opposite limit.
            nodes.push_back(n.node);
            values.push_back(n.direction > 0 ? joint.limits.lo : joint.limits.hi);
        }
    model::setJointValues(model, data, nodes,
                          Eigen::Map<const Eigen::VectorXd>(values.data(),
                                                            static_cast<Eigen::Index>(values.size())));
}

void addStaticPartContacts(const HandWorld& hand, const model::RobotData& data, std::size_t target,
                           const Eigen::Vector3d& approachDirection,
                           std::vector<ContactInfo>& contacts, double maxDistance,
                           const std::vector<Pose>* targetPoses)
{
    SIMOX_THROW_IF(target >= hand.numberOfTargets(),
                   "addStaticPartContacts: expected a target index below " +
                       std::to_string(hand.numberOfTargets()) + ", got " + std::to_string(target));
    SIMOX_THROW_IF(!approachDirection.allFinite() || approachDirection.norm() == 0.0,
                   "addStaticPartContacts: expected a finite, non-zero approach direction");
    const collision::CollisionWorld& world = hand.world();
    const collision::BodyIndex targetBody = hand.targetBody(target);
    const Pose targetPose = world.bodyPose(targetBody, data, targetPoses);
    const Pose toObject = targetPose.inverse(Eigen::Isometry);
    for (collision::BodyIndex body : hand.staticBodies())
    {
        const collision::Body& part = world.body(body);
        if (hasContact(contacts, part.node, target))
            continue;
        collision::DistanceRequest request;
        request.upperBound = maxDistance;
        const collision::DistanceResult d = hand.contactBackend().distance(
            hand.contactModel(body), world.bodyPose(body, data, targetPoses),
            hand.contactModel(targetBody), targetPose, request);
        if (!(d.distance <= maxDistance))
            continue;
        ContactInfo contact;
        contact.link = part.node;
        contact.target = target;
        contact.distance = d.distance;
        contact.contactPointFingerGlobal = d.pointOnA;
        contact.contactPointObstacleGlobal = d.pointOnB;
        contact.contactPointFingerLocal = toObject * d.pointOnA;
        contact.contactPointObstacleLocal = toObject * d.pointOnB;
        contact.approachDirectionGlobal = approachDirection.normalized();
        contacts.push_back(contact);
    }
}

} // namespace simox::grasping
