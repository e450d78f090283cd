#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/CollisionDetection/SelfCollisionFilter.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <limits>
#include <simox/collision/collision_world.hpp>
#include <simox/collision/plane_contacts.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/math/pose.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

namespace VirtualRobot
{

namespace
{

/// The model's pose without a round trip through float where the owner keeps doubles (a robot
/// node's pose comes straight from its robot's RobotData).
simox::Pose exactPose(const CollisionModel& model)
{
    if (const auto* node = dynamic_cast<const RobotNode*>(model.getOwner()))
        return node->globalPose();
    return simox::math::fromMatrix4f(model.getGlobalPose());
}

std::shared_ptr<const simox::collision::CollisionBackend>
createBackend(const std::string& name, const simox::plugin::Config& config)
{
    // The [collision.NAME] options reach the backend (createConfigured / applyOptions).
    if (name == "pqp")
    {
        auto pqp = std::make_shared<simox::collision::PqpBackend>();
        simox::plugin::applyOptions(*pqp, config, name);
        return pqp;
    }
    simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(config);
    if (!registry.contains(simox::collision::CollisionBackend::kPluginKind, name))
    {
        std::string found;
        for (const std::string& n : registry.names(simox::collision::CollisionBackend::kPluginKind))
            found += (found.empty() ? "" : ", ") + n;
        throw VirtualRobotException(
            "collision backend '" + name +
            "' is not available (found: " + (found.empty() ? std::string("(none)") : found) + ")" +
            registry.refusalsFor(simox::collision::CollisionBackend::kPluginKind, name));
    }
    // The returned object keeps its plugin library loaded (PluginRegistry::create).
    return simox::plugin::createConfigured<simox::collision::CollisionBackend>(registry, config,
                                                                               name);
}

void appendModel(std::vector<CollisionModelPtr>& models, const SceneObjectPtr& object)
{
    if (object && object->getCollisionModel())
        models.push_back(object->getCollisionModel());
}

} // namespace

std::vector<CollisionModelPtr> collisionModelsOf(const SceneObjectSetPtr& set)
{
    std::vector<CollisionModelPtr> models;
    if (set)
        for (const SceneObjectPtr& object : set->getSceneObjects())
            appendModel(models, object);
    return models;
}

std::vector<CollisionModelPtr> collisionModelsOf(const RobotNodeSetPtr& set)
{
    std::vector<CollisionModelPtr> models;
    if (set)
        for (const RobotNodePtr& node : set->getAllRobotNodes())
            appendModel(models, node);
    return models;
}

std::vector<CollisionModelPtr> collisionModelsOf(const SceneObjectPtr& object)
{
    std::vector<CollisionModelPtr> models;
    appendModel(models, object);
    return models;
}

CollisionChecker::CollisionChecker()
    : backend_(std::make_shared<const simox::collision::PqpBackend>())
{
}

CollisionChecker::CollisionChecker(const std::string& backendName)
    : backend_(createBackend(backendName, simox::plugin::Config()))
{
}

CollisionChecker::CollisionChecker(
    std::shared_ptr<const simox::collision::CollisionBackend> backend)
    : backend_(std::move(backend))
{
    if (!backend_)
        throw VirtualRobotException("CollisionChecker: expected a collision backend, got null");
}

CollisionChecker::~CollisionChecker() = default;

CollisionCheckerPtr CollisionChecker::fromConfig(const simox::plugin::Config& config)
{
    const std::string name = config.backend(simox::collision::CollisionBackend::kPluginKind);
    return std::make_shared<CollisionChecker>(createBackend(name.empty() ? "pqp" : name, config));
}

CollisionCheckerPtr CollisionChecker::getGlobalCollisionChecker()
{
    // The manual's one shared default; built once, thread-safe by the static's initialisation.
    static const CollisionCheckerPtr global =
        fromConfig(simox::plugin::loadConfig(simox::plugin::ConfigSearch::fromEnvironment()));
    return global;
}

void CollisionChecker::setSecurityMargin(double mm)
{
    if (!(mm >= 0.0) || !std::isfinite(mm))
        throw VirtualRobotException(
            "CollisionChecker: expected a finite security margin >= 0, got " + std::to_string(mm));
    securityMargin_ = mm;
}

std::shared_ptr<const simox::collision::CollisionModel>
CollisionChecker::backendModel(const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
{
    std::lock_guard<std::mutex> lock(cacheMutex_);
    return cachedModel(mesh);
}

const std::shared_ptr<const simox::collision::CollisionModel>&
CollisionChecker::cachedModel(const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
{
    return cachedEntry(mesh).model;
}

const CollisionChecker::CachedModel&
CollisionChecker::cachedEntry(const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
{
    auto found = cache_.find(mesh.get());
    if (found != cache_.end() && !found->second.mesh.expired())
        return found->second;
    if (cache_.size() >= pruneAt_)
    {
        for (auto it = cache_.begin(); it != cache_.end();)
            it = it->second.mesh.expired() ? cache_.erase(it) : std::next(it);
        pruneAt_ = std::max<std::size_t>(64, 2 * cache_.size());
    }
    // Built under the lock: a model is built once per checker, and builds are rare.
    std::shared_ptr<const simox::collision::CollisionModel> model = backend_->createModel(*mesh);
    CachedModel& entry = cache_[mesh.get()];
    entry = CachedModel{mesh, std::move(model), simox::geometry::computeAABB(*mesh)};
    return entry;
}

std::shared_ptr<const simox::collision::CollisionModel>
CollisionChecker::getBackendModel(const CollisionModelPtr& model)
{
    if (!model)
        throw VirtualRobotException("CollisionChecker: expected a collision model, got null");
    return backendModel(model->getTriMeshModel());
}

std::shared_ptr<const simox::collision::CollisionModel>
CollisionChecker::getBackendModel(const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
{
    if (!mesh)
        throw VirtualRobotException("CollisionChecker: expected a mesh, got null");
    return backendModel(mesh);
}

std::pair<const simox::collision::CollisionModel*, const simox::collision::CollisionModel*>
CollisionChecker::backendModels(const CollisionModelPtr& model1, const CollisionModelPtr& model2)
{
    if (!model1 || !model2)
        throw VirtualRobotException("CollisionChecker: expected two collision models, got null");
    // Plain pointers, one lock: a cache entry lives while its mesh does, and the callers'
    // models hold their meshes for the whole query.
    std::lock_guard<std::mutex> lock(cacheMutex_);
    const simox::collision::CollisionModel* a = cachedModel(model1->getTriMeshModel()).get();
    const simox::collision::CollisionModel* b = cachedModel(model2->getTriMeshModel()).get();
    return {a, b};
}

bool CollisionChecker::checkCollision(const CollisionModelPtr& model1,
                                      const CollisionModelPtr& model2)
{
    const auto [a, b] = backendModels(model1, model2);
    simox::collision::CollisionRequest request;
    request.securityMargin = securityMargin_;
    return backend_->collide(*a, exactPose(*model1), *b, exactPose(*model2), request).collision;
}

bool CollisionChecker::checkCollision(const SceneObjectPtr& object1, const SceneObjectPtr& object2)
{
    if (!object1 || !object2)
        throw VirtualRobotException("checkCollision: expected two scene objects, got null");
    // An object without collision geometry collides with nothing.
    if (!object1->getCollisionModel() || !object2->getCollisionModel())
        return false;
    return checkCollision(object1->getCollisionModel(), object2->getCollisionModel());
}

bool CollisionChecker::checkCollision(const std::vector<CollisionModelPtr>& models1,
                                      const std::vector<CollisionModelPtr>& models2)
{
    return checkCollision(std::vector<ModelListPair>{{models1, models2}});
}

bool CollisionChecker::checkCollision(const std::vector<ModelListPair>& lists)
{
    const ModelQuery query = modelQuery(lists);
    if (query.pairs.empty())
        return false;
    simox::collision::WorldCollisionRequest request;
    request.scope.pairs = &query.pairs;
    request.securityMargin = securityMargin_;
    return query.world->collide(simox::model::RobotData(), request).collision;
}

bool CollisionChecker::checkCollision(const SceneObjectSetPtr& set1, const SceneObjectSetPtr& set2)
{
    return checkCollision(collisionModelsOf(set1), collisionModelsOf(set2));
}

bool CollisionChecker::checkCollision(const RobotNodeSetPtr& set1, const RobotNodeSetPtr& set2)
{
    return checkCollision(collisionModelsOf(set1), collisionModelsOf(set2));
}

bool CollisionChecker::checkCollision(const RobotNodeSetPtr& set, const SceneObjectSetPtr& objects)
{
    return checkCollision(collisionModelsOf(set), collisionModelsOf(objects));
}

bool CollisionChecker::checkCollision(const SceneObjectPtr& object,
                                      const SceneObjectSetPtr& objects)
{
    return checkCollision(collisionModelsOf(object), collisionModelsOf(objects));
}

bool CollisionChecker::checkCollision(const SceneObjectPtr& object, const RobotNodeSetPtr& set)
{
    return checkCollision(collisionModelsOf(object), collisionModelsOf(set));
}

float CollisionChecker::calculateDistance(const CollisionModelPtr& model1,
                                          const CollisionModelPtr& model2, Eigen::Vector3f& p1,
                                          Eigen::Vector3f& p2)
{
    const auto [a, b] = backendModels(model1, model2);
    const simox::collision::DistanceResult result =
        backend_->distance(*a, exactPose(*model1), *b, exactPose(*model2), {});
    p1 = result.pointOnA.cast<float>();
    p2 = result.pointOnB.cast<float>();
    return static_cast<float>(result.distance);
}

float CollisionChecker::calculateDistance(const CollisionModelPtr& model1,
                                          const CollisionModelPtr& model2)
{
    Eigen::Vector3f p1, p2;
    return calculateDistance(model1, model2, p1, p2);
}

float CollisionChecker::calculateDistance(const SceneObjectPtr& object1,
                                          const SceneObjectPtr& object2, Eigen::Vector3f& p1,
                                          Eigen::Vector3f& p2)
{
    return calculateDistance(collisionModelsOf(object1), collisionModelsOf(object2), p1, p2);
}

float CollisionChecker::calculateDistance(const SceneObjectPtr& object1,
                                          const SceneObjectPtr& object2)
{
    Eigen::Vector3f p1, p2;
    return calculateDistance(object1, object2, p1, p2);
}

float CollisionChecker::calculateDistance(const std::vector<CollisionModelPtr>& models1,
                                          const std::vector<CollisionModelPtr>& models2,
                                          Eigen::Vector3f& p1, Eigen::Vector3f& p2)
{
    return calculateDistance(std::vector<ModelListPair>{{models1, models2}}, p1, p2);
}

float CollisionChecker::calculateDistance(const std::vector<ModelListPair>& lists,
                                          Eigen::Vector3f& p1, Eigen::Vector3f& p2)
{
    const ModelQuery query = modelQuery(lists);
    if (query.pairs.empty())
        return std::numeric_limits<float>::infinity();
    simox::collision::WorldDistanceRequest request;
    request.scope.pairs = &query.pairs;
    const simox::collision::WorldDistanceResult nearest =
        query.world->distance(simox::model::RobotData(), request);
    // p1 lies on the model of the first list.
    const bool straight = query.straight.at(query.key(nearest.pair));
    p1 = (straight ? nearest.pointOnFirst : nearest.pointOnSecond).cast<float>();
    p2 = (straight ? nearest.pointOnSecond : nearest.pointOnFirst).cast<float>();
    return static_cast<float>(nearest.distance);
}

float CollisionChecker::calculateDistance(const std::vector<CollisionModelPtr>& models1,
                                          const std::vector<CollisionModelPtr>& models2)
{
    Eigen::Vector3f p1, p2;
    return calculateDistance(models1, models2, p1, p2);
}

float CollisionChecker::calculateDistance(const RobotNodeSetPtr& set,
                                          const SceneObjectSetPtr& objects)
{
    return calculateDistance(collisionModelsOf(set), collisionModelsOf(objects));
}

float CollisionChecker::calculateDistance(const SceneObjectSetPtr& set1,
                                          const SceneObjectSetPtr& set2)
{
    return calculateDistance(collisionModelsOf(set1), collisionModelsOf(set2));
}

float CollisionChecker::calculateDistance(const RobotNodeSetPtr& set1, const RobotNodeSetPtr& set2)
{
    return calculateDistance(collisionModelsOf(set1), collisionModelsOf(set2));
}

float CollisionChecker::calculateDistance(const SceneObjectPtr& object,
                                          const SceneObjectSetPtr& objects)
{
    return calculateDistance(collisionModelsOf(object), collisionModelsOf(objects));
}

CollisionChecker::ModelQuery CollisionChecker::modelQuery(const std::vector<ModelListPair>& lists)
{
    // One free body per model at its current pose; the pairs are one model of each list, less
    // the pairs a robot's self-collision skips (the engine's rule, isIgnoredCollisionPair).
    simox::collision::CollisionWorldBuilder builder(backend_);
    std::unordered_map<const CollisionModel*, long> bodyOf;
    auto bodyIndex = [&](const CollisionModelPtr& model) -> long
    {
        if (!model || model->getTriMeshModel()->empty())
            return -1;
        auto found = bodyOf.find(model.get());
        if (found != bodyOf.end())
            return found->second;
        simox::collision::Body body;
        body.name = std::to_string(bodyOf.size()) + ":" + model->getName();
        body.kind = simox::collision::BodyKind::Object;
        body.pose = exactPose(*model);
        {
            std::lock_guard<std::mutex> lock(cacheMutex_);
            const CachedModel& cached = cachedEntry(model->getTriMeshModel());
            body.model = cached.model;
            body.localBounds = cached.bounds;
        }
        body.mesh = model->getTriMeshModel();
        const long index = static_cast<long>(builder.addBody(std::move(body)));
        bodyOf.emplace(model.get(), index);
        return index;
    };
    ModelQuery query;
    std::vector<simox::collision::BodyPair> pairs;
    std::vector<std::pair<simox::collision::BodyPair, bool>> orientation;
    for (const ModelListPair& list : lists)
        for (const CollisionModelPtr& a : list.first)
        {
            const long ia = bodyIndex(a);
            if (ia < 0)
                continue;
            for (const CollisionModelPtr& b : list.second)
            {
                const long ib = bodyIndex(b);
                if (ib < 0 || ib == ia || isIgnoredCollisionPair(a->getOwner(), b->getOwner()))
                    continue;
                const simox::collision::BodyPair pair{
                    static_cast<simox::collision::BodyIndex>(std::min(ia, ib)),
                    static_cast<simox::collision::BodyIndex>(std::max(ia, ib))};
                pairs.push_back(pair);
                orientation.emplace_back(pair, ia < ib);
            }
        }
    query.world = builder.build();
    query.pairs = simox::collision::PairSet(query.world->numberOfBodies(), std::move(pairs));
    for (const auto& [pair, straight] : orientation)
        query.straight.emplace(query.key(pair), straight); // the first listing wins
    return query;
}

void CollisionChecker::getContacts(const MathTools::Plane& plane, const CollisionModelPtr& colModel,
                                   std::vector<MathTools::ContactPoint>& points, float maxDist)
{
    if (!colModel)
        throw VirtualRobotException("getContacts: expected a collision model, got null");
    for (const simox::collision::Contact& c : simox::collision::planeContacts(
             *colModel->getTriMeshModel(), exactPose(*colModel), plane.p.cast<double>(),
             plane.n.cast<double>().normalized(), maxDist))
    {
        MathTools::ContactPoint contact;
        contact.p = c.position.cast<float>();
        contact.n = plane.n;
        points.push_back(contact);
    }
}

} // namespace VirtualRobot
