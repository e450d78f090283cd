#include <simox/collision/pqp_backend.hpp>
#include <simox/core/exception.hpp>
#include <simox/grasping/hand_world.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace simox::grasping
{

namespace
{

const model::EndEffectorSpec& findEndEffector(const model::RobotModel& model,
                                              const std::string& name)
{
    if (const model::EndEffectorSpec* eef = model.findEndEffector(name))
        return *eef;
    std::string names;
    for (const model::EndEffectorSpec& e : model.endEffectors())
        names += (names.empty() ? "'" : ", '") + e.name + "'";
    throw simox::Exception("robot '" + model.name() + "': expected an end effector named one of " +
                           (names.empty() ? std::string("(none)") : names) + ", got '" + name +
                           "'");
}

void checkMesh(const HandTarget& target, const char* what)
{
    SIMOX_THROW_IF(!target.mesh, std::string(what) + " '" + target.name +
                                     "': expected a collision mesh, got none");
    SIMOX_THROW_IF(target.mesh->triangles.empty(),
                   std::string(what) + " '" + target.name +
                       "': expected a collision mesh with triangles, got 0 triangles");
    SIMOX_THROW_IF(!target.pose.matrix().allFinite(),
                   std::string(what) + " '" + target.name + "': its pose is not finite");
}

/// The farthest a point of `body` can be from the origin of `ancestor`'s frame, over every
/// value of the joints between them (mm): the fixed translations on the way, the prismatic
/// strokes, and the body's box seen from its node.
double reachFrom(const model::RobotModel& model, const collision::Body& body,
                 model::NodeIndex ancestor)
{
    double farthestCorner = 0.0;
    const Eigen::Vector3d lo = body.localBounds.min.cast<double>();
    const Eigen::Vector3d hi = body.localBounds.max.cast<double>();
    for (int c = 0; c < 8; ++c)
    {
        const Eigen::Vector3d corner((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(),
                                     (c & 4) ? hi.z() : lo.z());
        farthestCorner = std::max(farthestCorner, (body.pose * corner).norm());
    }
    double reach = farthestCorner;
    for (model::NodeIndex n = body.node; n != ancestor; n = model.node(n).parent)
    {
        const model::Node& node = model.node(n);
        reach += node.localTransform.translation().norm();
        if (node.joint.type == model::JointType::Prismatic)
            reach += std::max(std::abs(node.joint.limits.lo + node.joint.offset),
                              std::abs(node.joint.limits.hi + node.joint.offset)) *
                     node.joint.axis.norm();
    }
    return reach;
}

/// Per movable joint: the most it can move the two bodies of any pair towards each other per
/// unit of its value (a revolute joint moves a point at distance r from its origin by at most
/// r * |dq|, a prismatic one by |axis| * |dq|). Bodies without a node (targets) do not move.
std::vector<HandWorld::Reach> pairReach(const model::RobotModel& model,
                                        const collision::CollisionWorld& world,
                                        const collision::PairSet& pairs)
{
    std::vector<HandWorld::Reach> result;
    for (model::NodeIndex k = 0; k < static_cast<model::NodeIndex>(model.numberOfNodes()); ++k)
    {
        const model::Node& joint = model.node(k);
        if (!joint.joint.isMovable() || joint.jointIndex == model::kNoIndex)
            continue;
        SIMOX_THROW_IF(model::isMultiDof(joint.joint.type),
                       "grasping: node <" + joint.name + "> of the hand has a " + model::toString(joint.joint.type) +
                           " joint (expected revolute and prismatic finger joints)");
        auto bodyReach = [&](collision::BodyIndex b)
        {
            const collision::Body& body = world.body(b);
            if (body.node == model::kNoIndex || !model.isAncestorOrSelf(k, body.node))
                return 0.0;
            if (joint.joint.type == model::JointType::Prismatic)
                return joint.joint.axis.norm();
            return reachFrom(model, body, k);
        };
        double most = 0.0;
        for (const collision::BodyPair& pair : pairs.pairs())
            most = std::max(most, bodyReach(pair.first) + bodyReach(pair.second));
        if (most > 0.0)
            result.push_back({joint.jointIndex, most});
    }
    return result;
}

} // namespace

HandWorld::HandWorld(std::shared_ptr<const model::RobotModel> model, const std::string& endEffector,
                     std::shared_ptr<const collision::CollisionBackend> backend,
                     std::vector<HandTarget> targets, HandWorldOptions options)
    : model_(std::move(model)), targets_(std::move(targets))
{
    SIMOX_THROW_IF(!model_, "hand world: expected a robot model, got null");
    SIMOX_THROW_IF(!backend, "hand world: expected a collision backend, got null");
    eef_ = &findEndEffector(*model_, endEffector);
    for (const HandTarget& t : targets_)
        checkMesh(t, "grasp target");
    for (const HandTarget& o : options.obstacles)
        checkMesh(o, "obstacle");

    // The link rule of the facade's set queries: adjacent links and IgnoreCollision pairs are
    // skipped, rigid pairs are checked (a finger may be fixed to the palm it must not enter).
    collision::CollisionWorldOptions rules;
    rules.ignoreRigidPairs = false;
    collision::CollisionWorldBuilder builder(backend, rules);
    if (options.modelSource)
        builder.setModelSource(options.modelSource);
    std::vector<model::NodeIndex> handNodes(eef_->statics);
    for (const model::ActorSpec& a : eef_->actors)
        for (const model::ActorNodeSpec& n : a.nodes)
            handNodes.push_back(n.node);
    builder.setRobot(model_, handNodes);
    std::vector<collision::BodyIndex> targetBodies, obstacleBodies;
    for (std::size_t t = 0; t < targets_.size(); ++t)
        targetBodies.push_back(builder.addObject("#target " + std::to_string(t) + " " +
                                                     targets_[t].name,
                                                 targets_[t].mesh, targets_[t].pose));
    for (std::size_t o = 0; o < options.obstacles.size(); ++o)
        obstacleBodies.push_back(builder.addObstacle("#obstacle " + std::to_string(o) + " " +
                                                         options.obstacles[o].name,
                                                     options.obstacles[o].mesh,
                                                     options.obstacles[o].pose));
    world_ = builder.build();
    const std::size_t n = world_->numberOfBodies();

    auto bodyOf = [&](model::NodeIndex node) { return world_->linkBody(node); };
    for (model::NodeIndex s : eef_->statics)
        if (bodyOf(s) >= 0)
            staticBodies_.push_back(static_cast<collision::BodyIndex>(bodyOf(s)));
    std::vector<std::vector<collision::BodyIndex>> actorBodies(eef_->actors.size());
    for (std::size_t a = 0; a < eef_->actors.size(); ++a)
        for (const model::ActorNodeSpec& node : eef_->actors[a].nodes)
            if (bodyOf(node.node) >= 0)
                actorBodies[a].push_back(static_cast<collision::BodyIndex>(bodyOf(node.node)));

    const collision::BodyGroup targetGroup(n, targetBodies);
    for (std::size_t a = 0; a < eef_->actors.size(); ++a)
    {
        Actor actor;
        std::vector<collision::BodyIndex> touching, againstActors, againstStatics, others;
        for (const model::ActorNodeSpec& node : eef_->actors[a].nodes)
        {
            if (model_->node(node.node).joint.isMovable())
                actor.joints.push_back({node.node, node.direction});
            const long body = bodyOf(node.node);
            if (body < 0)
                continue;
            const auto b = static_cast<collision::BodyIndex>(body);
            if (node.considerCollisions != model::ConsiderNone)
                touching.push_back(b);
            if ((node.considerCollisions & model::ConsiderActors) != 0)
                againstActors.push_back(b);
            if ((node.considerCollisions & model::ConsiderStatic) != 0)
                againstStatics.push_back(b);
        }
        for (std::size_t other = 0; other < actorBodies.size(); ++other)
            if (other != a)
                others.insert(others.end(), actorBodies[other].begin(), actorBodies[other].end());
        actor.againstTargets = world_->pairsBetween(collision::BodyGroup(n, touching), targetGroup);
        std::vector<collision::BodyPair> hand =
            world_->pairsBetween(collision::BodyGroup(n, againstActors), collision::BodyGroup(n, others))
                .pairs();
        const collision::PairSet withStatics = world_->pairsBetween(
            collision::BodyGroup(n, againstStatics), collision::BodyGroup(n, staticBodies_));
        hand.insert(hand.end(), withStatics.pairs().begin(), withStatics.pairs().end());
        actor.againstHand = collision::PairSet(n, std::move(hand));
        actors_.push_back(std::move(actor));
    }
    // The contact measure's models: the world's own when it runs on pqp.
    const bool onPqp = dynamic_cast<const collision::PqpBackend*>(backend.get()) != nullptr;
    contactBackend_ = onPqp ? backend : std::make_shared<const collision::PqpBackend>();
    for (const collision::Body& body : world_->bodies())
    {
        SIMOX_THROW_IF(!onPqp && !body.mesh,
                       "hand world: body '" + body.name + "' has no mesh to measure contacts on");
        contactModels_.push_back(onPqp ? body.model : contactBackend_->createModel(*body.mesh));
    }
    clearanceMargin_ = onPqp ? 1e-3 : 1.0;
    for (Actor& actor : actors_)
    {
        actor.targetReach = pairReach(*model_, *world_, actor.againstTargets);
        actor.handReach = pairReach(*model_, *world_, actor.againstHand);
    }
    const collision::BodyGroup handGroup = world_->robotBodies();
    handAgainstTargets_ = world_->pairsBetween(handGroup, targetGroup);
    handAgainstObstacles_ = world_->pairsBetween(handGroup, collision::BodyGroup(n, obstacleBodies));
}

std::vector<Pose> HandWorld::targetPoses() const
{
    std::vector<Pose> poses;
    for (const HandTarget& t : targets_)
        poses.push_back(t.pose);
    return poses;
}

} // namespace simox::grasping
