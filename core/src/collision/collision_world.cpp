// Building the collision world: bodies from the robot's nodes and the caller's geometry, and the
// allowed-collision matrix from the model (adjacent links, IgnoreCollision, rigid groups).

#include <simox/collision/collision_world.hpp>
#include <simox/core/exception.hpp>

#include <algorithm>
#include <map>
#include <unordered_map>

namespace simox::collision
{

BodyGroup::BodyGroup(std::size_t worldBodies, std::vector<BodyIndex> bodies)
    : member_(worldBodies, 0)
{
    for (BodyIndex body : bodies)
    {
        if (body >= worldBodies)
            throw Exception("BodyGroup: expected body indices below " +
                            std::to_string(worldBodies) + ", got " + std::to_string(body));
        if (member_[body] == 0)
            bodies_.push_back(body);
        member_[body] = 1;
    }
    std::sort(bodies_.begin(), bodies_.end());
}

BodyGroup BodyGroup::united(const BodyGroup& other) const
{
    std::vector<BodyIndex> all = bodies_;
    all.insert(all.end(), other.bodies_.begin(), other.bodies_.end());
    return BodyGroup(std::max(member_.size(), other.member_.size()), std::move(all));
}

PairSet::PairSet(std::size_t worldBodies, std::vector<BodyPair> pairs)
    : worldBodies_(worldBodies), member_(worldBodies * worldBodies, 0)
{
    std::vector<std::uint8_t> involved(worldBodies, 0);
    for (BodyPair pair : pairs)
    {
        if (pair.first > pair.second)
            std::swap(pair.first, pair.second);
        if (pair.second >= worldBodies || pair.first == pair.second)
            throw Exception("PairSet: expected two different bodies below " +
                            std::to_string(worldBodies) + ", got " + std::to_string(pair.first) +
                            " and " + std::to_string(pair.second));
        std::uint8_t& entry =
            member_[static_cast<std::size_t>(pair.first) * worldBodies + pair.second];
        if (entry != 0)
            continue;
        entry = 1;
        member_[static_cast<std::size_t>(pair.second) * worldBodies + pair.first] = 1;
        pairs_.push_back(pair);
        involved[pair.first] = involved[pair.second] = 1;
    }
    std::sort(pairs_.begin(), pairs_.end());
    for (std::size_t i = 0; i < worldBodies; ++i)
        if (involved[i] != 0)
            bodies_.push_back(static_cast<BodyIndex>(i));
}

struct CollisionWorldBuilder::Impl
{
    std::shared_ptr<const CollisionBackend> backend;
    CollisionWorldOptions options;
    std::shared_ptr<const model::RobotModel> robot;
    std::vector<Body> bodies;
    /// Attached objects name their node; resolved at build().
    std::vector<std::pair<std::size_t, std::string>> attachments;
    std::vector<std::pair<std::string, std::string>> allowedByName;
    std::vector<SampledAllowedPairs> sampled;
    ModelSource source;
    /// One backend model per mesh, however many bodies share it.
    std::unordered_map<const geometry::TriMesh*, std::shared_ptr<const CollisionModel>> models;

    std::shared_ptr<const CollisionModel>
    modelOf(const std::shared_ptr<const geometry::TriMesh>& mesh)
    {
        auto found = models.find(mesh.get());
        if (found != models.end())
            return found->second;
        std::shared_ptr<const CollisionModel> model =
            source ? source(mesh) : backend->createModel(*mesh);
        if (!model)
            throw Exception("collision world: the model source gave no backend model");
        models.emplace(mesh.get(), model);
        return model;
    }

    Body meshBody(std::string name, BodyKind kind, std::shared_ptr<const geometry::TriMesh> mesh,
                  const Pose& pose)
    {
        if (!mesh || mesh->empty())
            throw Exception("collision world: body '" + name + "' has no triangles");
        Body body;
        body.name = std::move(name);
        body.kind = kind;
        body.pose = pose;
        body.model = modelOf(mesh);
        body.localBounds = geometry::computeAABB(*mesh);
        body.mesh = std::move(mesh);
        return body;
    }
};

CollisionWorldBuilder::CollisionWorldBuilder(std::shared_ptr<const CollisionBackend> backend,
                                             CollisionWorldOptions options)
    : impl_(std::make_unique<Impl>())
{
    if (!backend)
        throw Exception("CollisionWorldBuilder: expected a collision backend, got null");
    impl_->backend = std::move(backend);
    impl_->options = options;
}

CollisionWorldBuilder::~CollisionWorldBuilder() = default;
CollisionWorldBuilder::CollisionWorldBuilder(CollisionWorldBuilder&&) noexcept = default;
CollisionWorldBuilder& CollisionWorldBuilder::operator=(CollisionWorldBuilder&&) noexcept = default;

CollisionWorldBuilder&
CollisionWorldBuilder::setRobot(std::shared_ptr<const model::RobotModel> robot)
{
    std::vector<model::NodeIndex> all;
    if (robot)
        for (std::size_t i = 0; i < robot->numberOfNodes(); ++i)
            all.push_back(static_cast<model::NodeIndex>(i));
    return setRobot(std::move(robot), all);
}

CollisionWorldBuilder&
CollisionWorldBuilder::setRobot(std::shared_ptr<const model::RobotModel> robot,
                                const std::vector<model::NodeIndex>& nodes)
{
    if (!robot)
        throw Exception("CollisionWorldBuilder::setRobot: expected a robot model, got null");
    if (impl_->robot)
        throw Exception("CollisionWorldBuilder::setRobot: the world has a robot already ('" +
                        impl_->robot->name() + "'); add others as obstacles");
    impl_->robot = robot;
    std::vector<std::uint8_t> taken(robot->numberOfNodes(), 0);
    for (model::NodeIndex index : nodes)
    {
        if (index < 0 || static_cast<std::size_t>(index) >= robot->numberOfNodes())
            throw Exception("CollisionWorldBuilder::setRobot: expected node indices below " +
                            std::to_string(robot->numberOfNodes()) + ", got " +
                            std::to_string(index));
        const model::Node& node = robot->node(index);
        if (!node.collision.hasMesh() || taken[static_cast<std::size_t>(index)] != 0)
            continue;
        taken[static_cast<std::size_t>(index)] = 1;
        Body body =
            impl_->meshBody(node.name, BodyKind::Link, node.collision.mesh, Pose::Identity());
        body.node = index;
        impl_->bodies.push_back(std::move(body));
    }
    return *this;
}

CollisionWorldBuilder& CollisionWorldBuilder::setModelSource(ModelSource source)
{
    impl_->source = std::move(source);
    return *this;
}

BodyIndex CollisionWorldBuilder::addObstacle(std::string name,
                                             std::shared_ptr<const geometry::TriMesh> mesh,
                                             const Pose& worldPose)
{
    return addBody(
        impl_->meshBody(std::move(name), BodyKind::Obstacle, std::move(mesh), worldPose));
}

BodyIndex CollisionWorldBuilder::addObstacle(std::string name,
                                             const std::vector<geometry::PlacedPrimitive>& shapes,
                                             const Pose& worldPose)
{
    if (shapes.empty())
        throw Exception("collision world: obstacle '" + name + "' has no shapes");
    Body body;
    body.name = std::move(name);
    body.kind = BodyKind::Obstacle;
    body.pose = worldPose;
    body.model = impl_->backend->createModel(shapes);
    body.mesh = std::make_shared<const geometry::TriMesh>(geometry::tessellate(shapes));
    body.localBounds = geometry::computeAABB(*body.mesh);
    return addBody(std::move(body));
}

BodyIndex CollisionWorldBuilder::addObject(std::string name,
                                           std::shared_ptr<const geometry::TriMesh> mesh,
                                           const Pose& defaultPose)
{
    return addBody(
        impl_->meshBody(std::move(name), BodyKind::Object, std::move(mesh), defaultPose));
}

BodyIndex CollisionWorldBuilder::attachObject(std::string name,
                                              std::shared_ptr<const geometry::TriMesh> mesh,
                                              std::string_view node, const Pose& inNodeFrame)
{
    const BodyIndex index =
        addBody(impl_->meshBody(std::move(name), BodyKind::Object, std::move(mesh), inNodeFrame));
    impl_->attachments.emplace_back(index, std::string(node));
    return index;
}

BodyIndex CollisionWorldBuilder::addBody(Body body)
{
    if (!body.model)
        throw Exception("collision world: body '" + body.name + "' has no backend model");
    if (body.localBounds.empty())
        throw Exception("collision world: body '" + body.name + "' has an empty bounding box");
    if (!body.pose.matrix().allFinite())
        throw Exception("collision world: the pose of body '" + body.name + "' is not finite");
    impl_->bodies.push_back(std::move(body));
    return static_cast<BodyIndex>(impl_->bodies.size() - 1);
}

CollisionWorldBuilder& CollisionWorldBuilder::allow(std::string first, std::string second)
{
    impl_->allowedByName.emplace_back(std::move(first), std::move(second));
    return *this;
}

CollisionWorldBuilder& CollisionWorldBuilder::allowSampled(SampledAllowedPairs pairs)
{
    impl_->sampled.push_back(std::move(pairs));
    return *this;
}

CollisionWorldPtr CollisionWorldBuilder::build() const
{
    std::shared_ptr<CollisionWorld> world(new CollisionWorld());
    world->backend_ = impl_->backend;
    world->robot_ = impl_->robot;
    world->bodies_ = impl_->bodies;
    std::vector<Body>& bodies = world->bodies_;
    const std::size_t n = bodies.size();

    std::map<std::string, BodyIndex, std::less<>> byName;
    for (std::size_t i = 0; i < n; ++i)
        if (!byName.emplace(bodies[i].name, static_cast<BodyIndex>(i)).second)
            throw Exception("collision world: two bodies are named '" + bodies[i].name + "'");

    const model::RobotModel* robot = impl_->robot.get();
    if (robot)
    {
        world->linkBodyOfNode_.assign(robot->numberOfNodes(), -1);
        for (std::size_t i = 0; i < n; ++i)
            if (bodies[i].kind == BodyKind::Link)
                world->linkBodyOfNode_[static_cast<std::size_t>(bodies[i].node)] =
                    static_cast<long>(i);
    }
    for (const auto& [index, nodeName] : impl_->attachments)
    {
        if (!robot)
            throw Exception("collision world: object '" + bodies[index].name +
                            "' is attached to node '" + nodeName + "', but the world has no robot");
        const model::NodeIndex node = robot->findNode(nodeName);
        if (node == model::kNoIndex)
            throw Exception("collision world: object '" + bodies[index].name +
                            "' is attached to node '" + nodeName + "', which robot '" +
                            robot->name() + "' does not have");
        bodies[index].node = node;
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        Body& body = bodies[i];
        body.poseIsIdentity = body.pose.matrix().isIdentity(0.0);
        if (body.kind == BodyKind::Object)
        {
            body.objectSlot = world->objectBodies_.size();
            world->objectBodies_.push_back(static_cast<BodyIndex>(i));
        }
    }

    AllowedCollisionMatrix& acm = world->acm_;
    acm = AllowedCollisionMatrix(n);
    // Links and the objects attached to them move with the robot.
    auto isRobotBody = [](const Body& body) { return body.node != model::kNoIndex; };

    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
        {
            const Body& a = bodies[i];
            const Body& b = bodies[j];
            const BodyIndex ai = static_cast<BodyIndex>(i);
            const BodyIndex bj = static_cast<BodyIndex>(j);
            if (a.kind == BodyKind::Link && b.kind == BodyKind::Link)
                acm.allow(ai, bj, linkPairReason(*robot, a.node, b.node, impl_->options));
            else if (isRobotBody(a) && isRobotBody(b))
            {
                // A held object touches the link that holds it, and is rigid with what that
                // link is rigid with.
                if (a.node == b.node)
                    acm.allow(ai, bj, AllowedReason::Adjacent);
                else if (impl_->options.ignoreRigidPairs &&
                         rigidlyConnected(*robot, a.node, b.node))
                    acm.allow(ai, bj, AllowedReason::FixedTogether);
            }
            else if (a.kind == BodyKind::Obstacle && b.kind == BodyKind::Obstacle)
                acm.allow(ai, bj, AllowedReason::FixedTogether);
        }
    auto indexOf = [&](const std::string& name, const std::string& context) -> BodyIndex
    {
        auto found = byName.find(name);
        if (found == byName.end())
            throw Exception("collision world: " + context + " names body '" + name +
                            "', which the world does not have");
        return found->second;
    };
    for (const SampledAllowedPairs& sampled : impl_->sampled)
    {
        const std::string context = "the sampled allowed pairs of robot '" + sampled.robot + "'";
        for (const SampledPair& pair : sampled.pairs)
            acm.allow(indexOf(pair.first, context), indexOf(pair.second, context), pair.reason);
    }
    for (const auto& [first, second] : impl_->allowedByName)
        acm.allow(indexOf(first, "allow()"), indexOf(second, "allow()"), AllowedReason::User);

    std::vector<BodyIndex> everyBody(n);
    for (std::size_t i = 0; i < n; ++i)
        everyBody[i] = static_cast<BodyIndex>(i);
    world->allPairs_ = world->pairsWithin(BodyGroup(n, std::move(everyBody)));
    return world;
}

BodyIndex CollisionWorld::findBody(std::string_view name) const
{
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].name == name)
            return static_cast<BodyIndex>(i);
    std::string some;
    for (std::size_t i = 0; i < bodies_.size() && i < 8; ++i)
        some += (some.empty() ? "" : ", ") + bodies_[i].name;
    throw Exception("collision world: no body named '" + std::string(name) + "' (bodies: " +
                    (some.empty() ? "(none)" : some) + (bodies_.size() > 8 ? ", ..." : "") + ")");
}

long CollisionWorld::linkBody(model::NodeIndex node) const
{
    if (node < 0 || static_cast<std::size_t>(node) >= linkBodyOfNode_.size())
        return -1;
    return linkBodyOfNode_[static_cast<std::size_t>(node)];
}

BodyGroup CollisionWorld::robotBodies() const
{
    std::vector<BodyIndex> members;
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].node != model::kNoIndex)
            members.push_back(static_cast<BodyIndex>(i));
    return BodyGroup(bodies_.size(), std::move(members));
}

BodyGroup CollisionWorld::environmentBodies() const
{
    std::vector<BodyIndex> members;
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].node == model::kNoIndex)
            members.push_back(static_cast<BodyIndex>(i));
    return BodyGroup(bodies_.size(), std::move(members));
}

BodyGroup CollisionWorld::bodiesOfNodes(const std::vector<model::NodeIndex>& nodes) const
{
    std::vector<std::uint8_t> wanted(robot_ ? robot_->numberOfNodes() : 0, 0);
    for (model::NodeIndex node : nodes)
    {
        if (node < 0 || static_cast<std::size_t>(node) >= wanted.size())
            throw Exception("collision world: expected a node index below " +
                            std::to_string(wanted.size()) + ", got " + std::to_string(node));
        wanted[static_cast<std::size_t>(node)] = 1;
    }
    std::vector<BodyIndex> members;
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].node != model::kNoIndex &&
            wanted[static_cast<std::size_t>(bodies_[i].node)] != 0)
            members.push_back(static_cast<BodyIndex>(i));
    return BodyGroup(bodies_.size(), std::move(members));
}

BodyGroup CollisionWorld::bodiesOfNodes(const std::vector<std::string>& nodeNames) const
{
    if (!robot_ && !nodeNames.empty())
        throw Exception("collision world: node '" + nodeNames.front() +
                        "' asked for, but the world has no robot");
    std::vector<model::NodeIndex> nodes;
    for (const std::string& name : nodeNames)
    {
        const model::NodeIndex node = robot_->findNode(name);
        if (node == model::kNoIndex)
            throw Exception("collision world: robot '" + robot_->name() + "' has no node '" + name +
                            "'");
        nodes.push_back(node);
    }
    return bodiesOfNodes(nodes);
}

BodyGroup CollisionWorld::group(const std::vector<std::string>& bodyNames) const
{
    std::vector<BodyIndex> members;
    for (const std::string& name : bodyNames)
        members.push_back(findBody(name));
    return BodyGroup(bodies_.size(), std::move(members));
}

PairSet CollisionWorld::selfPairs() const
{
    return pairsWithin(robotBodies());
}

PairSet CollisionWorld::pairsBetween(const BodyGroup& a, const BodyGroup& b) const
{
    std::vector<BodyPair> pairs;
    for (BodyIndex x : a.bodies())
        for (BodyIndex y : b.bodies())
            if (x != y && !acm_.allows(x, y))
                pairs.emplace_back(std::min(x, y), std::max(x, y));
    return PairSet(bodies_.size(), std::move(pairs));
}

PairSet CollisionWorld::pairsWithin(const BodyGroup& group) const
{
    std::vector<BodyPair> pairs;
    const std::vector<BodyIndex>& members = group.bodies();
    for (std::size_t i = 0; i < members.size(); ++i)
        for (std::size_t j = i + 1; j < members.size(); ++j)
            if (!acm_.allows(members[i], members[j]))
                pairs.emplace_back(members[i], members[j]);
    return PairSet(bodies_.size(), std::move(pairs));
}

} // namespace simox::collision
