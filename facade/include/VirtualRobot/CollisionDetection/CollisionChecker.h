#pragma once

#include <Eigen/Core>
#include <VirtualRobot/MathTools.h>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <mutex>
#include <simox/collision/collision_backend.hpp>
#include <simox/collision/collision_world.hpp>
#include <VirtualRobot/export.h>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace simox::plugin
{
class Config;
}

namespace VirtualRobot
{

/// The manual's collision checker (3.2.5): collision, distance and contact queries between
/// collision models, scene objects and sets of them, answered by one collision backend.
///
/// Each instance caches the backend's model of every mesh it has seen (built on first use,
/// dropped when the mesh dies). An instance is safe to use from several threads; give each
/// thread its own instance to avoid contention on the cache. getGlobalCollisionChecker() is a
/// convenience for single-threaded programs; nothing in the library uses it implicitly.
class SIMOX_FACADE_EXPORT CollisionChecker
{
  public:
    /// The built-in `pqp` backend.
    CollisionChecker();
    /// The named backend ("pqp", "fcl", "bullet"), found among the built-ins and the plugins of
    /// the default plugin folders. Throws VirtualRobotException when it is not available.
    explicit CollisionChecker(const std::string& backendName);
    explicit CollisionChecker(std::shared_ptr<const simox::collision::CollisionBackend> backend);
    ~CollisionChecker();
    CollisionChecker(const CollisionChecker&) = delete;
    CollisionChecker& operator=(const CollisionChecker&) = delete;

    /// A checker with the backend `config` selects (`[collision] backend = "..."`).
    static CollisionCheckerPtr fromConfig(const simox::plugin::Config& config);

    /// The manual's shared default: the backend of the user's configuration (simox.toml,
    /// SIMOX_CONFIG), built on first call. Thread-safe to obtain.
    static CollisionCheckerPtr getGlobalCollisionChecker();

    const std::shared_ptr<const simox::collision::CollisionBackend>& getBackend() const
    {
        return backend_;
    }
    std::string getBackendName() const { return backend_->name(); }

    /// Objects closer than this (mm) count as colliding in checkCollision (default 0).
    void setSecurityMargin(double mm);
    double getSecurityMargin() const { return securityMargin_; }

    bool checkCollision(const CollisionModelPtr& model1, const CollisionModelPtr& model2);
    bool checkCollision(const SceneObjectPtr& object1, const SceneObjectPtr& object2);
    bool checkCollision(const std::vector<CollisionModelPtr>& models1,
                        const std::vector<CollisionModelPtr>& models2);
    bool checkCollision(const SceneObjectSetPtr& set1, const SceneObjectSetPtr& set2);
    bool checkCollision(const RobotNodeSetPtr& set1, const RobotNodeSetPtr& set2);
    bool checkCollision(const RobotNodeSetPtr& set, const SceneObjectSetPtr& objects);
    bool checkCollision(const SceneObjectPtr& object, const SceneObjectSetPtr& objects);
    bool checkCollision(const SceneObjectPtr& object, const RobotNodeSetPtr& set);

    /// Two lists of models: a pair is one model of the first and one of the second.
    using ModelListPair = std::pair<std::vector<CollisionModelPtr>, std::vector<CollisionModelPtr>>;
    /// Whether any pair of any of the list pairs collides: one broadphase over all of them.
    bool checkCollision(const std::vector<ModelListPair>& lists);
    /// The minimum distance over every pair of the list pairs; p1 on a first-list model.
    float calculateDistance(const std::vector<ModelListPair>& lists, Eigen::Vector3f& p1,
                            Eigen::Vector3f& p2);

    /// Shortest distance between the two surfaces (0 when they touch or overlap); p1 and p2
    /// receive the closest points on model1 and model2 (global frame, mm).
    float calculateDistance(const CollisionModelPtr& model1, const CollisionModelPtr& model2,
                            Eigen::Vector3f& p1, Eigen::Vector3f& p2);
    float calculateDistance(const CollisionModelPtr& model1, const CollisionModelPtr& model2);
    float calculateDistance(const SceneObjectPtr& object1, const SceneObjectPtr& object2);
    float calculateDistance(const SceneObjectPtr& object1, const SceneObjectPtr& object2,
                            Eigen::Vector3f& p1, Eigen::Vector3f& p2);
    /// Minimum over all pairs (one model from each side); infinity when a side is empty.
    float calculateDistance(const std::vector<CollisionModelPtr>& models1,
                            const std::vector<CollisionModelPtr>& models2, Eigen::Vector3f& p1,
                            Eigen::Vector3f& p2);
    float calculateDistance(const std::vector<CollisionModelPtr>& models1,
                            const std::vector<CollisionModelPtr>& models2);
    float calculateDistance(const RobotNodeSetPtr& set, const SceneObjectSetPtr& objects);
    float calculateDistance(const SceneObjectSetPtr& set1, const SceneObjectSetPtr& set2);
    float calculateDistance(const RobotNodeSetPtr& set1, const RobotNodeSetPtr& set2);
    float calculateDistance(const SceneObjectPtr& object, const SceneObjectSetPtr& objects);

    /// The model's vertices (global frame) at most `maxDist` above `plane` (or below it),
    /// each with the plane's normal: where an object rests on a floor or a table.
    void getContacts(const MathTools::Plane& plane, const CollisionModelPtr& colModel,
                     std::vector<MathTools::ContactPoint>& points, float maxDist = 1.0f);

    /// The backend's model of `model`'s mesh (cached), for engine-level queries.
    std::shared_ptr<const simox::collision::CollisionModel>
    getBackendModel(const CollisionModelPtr& model);
    /// The backend's model of a mesh (cached), e.g. as a collision world's model source.
    std::shared_ptr<const simox::collision::CollisionModel>
    getBackendModel(const std::shared_ptr<const simox::geometry::TriMesh>& mesh);

  private:
    struct CachedModel
    {
        std::weak_ptr<const simox::geometry::TriMesh> mesh;
        std::shared_ptr<const simox::collision::CollisionModel> model;
        simox::geometry::AxisAlignedBox bounds;
    };
    /// Lists of models as a collision world of free bodies, and the pairs to check.
    struct ModelQuery
    {
        simox::collision::CollisionWorldPtr world;
        simox::collision::PairSet pairs;
        /// Per pair: whether its first body is on the first list's side.
        std::unordered_map<std::uint64_t, bool> straight;
        std::uint64_t key(const simox::collision::BodyPair& pair) const
        {
            return (static_cast<std::uint64_t>(pair.first) << 32) | pair.second;
        }
    };
    ModelQuery modelQuery(const std::vector<ModelListPair>& lists);
    /// The cache entry of `mesh`, built on first use; the caller holds cacheMutex_.
    const CachedModel& cachedEntry(const std::shared_ptr<const simox::geometry::TriMesh>& mesh);

    std::shared_ptr<const simox::collision::CollisionModel>
    backendModel(const std::shared_ptr<const simox::geometry::TriMesh>& mesh);
    /// The cache entry of `mesh`, built on first use; the caller holds cacheMutex_.
    const std::shared_ptr<const simox::collision::CollisionModel>&
    cachedModel(const std::shared_ptr<const simox::geometry::TriMesh>& mesh);
    /// Both backend models of one query under one lock, without reference counting.
    std::pair<const simox::collision::CollisionModel*, const simox::collision::CollisionModel*>
    backendModels(const CollisionModelPtr& model1, const CollisionModelPtr& model2);

    std::shared_ptr<const simox::collision::CollisionBackend> backend_;
    double securityMargin_ = 0.0;
    std::mutex cacheMutex_;
    std::unordered_map<const simox::geometry::TriMesh*, CachedModel> cache_;
    std::size_t pruneAt_ = 64;
};

/// Collision models of the things the manual passes around (null objects and objects without
/// a model are left out).
SIMOX_FACADE_EXPORT std::vector<CollisionModelPtr> collisionModelsOf(const SceneObjectSetPtr& set);
SIMOX_FACADE_EXPORT std::vector<CollisionModelPtr> collisionModelsOf(const RobotNodeSetPtr& set);
SIMOX_FACADE_EXPORT std::vector<CollisionModelPtr> collisionModelsOf(const SceneObjectPtr& object);

} // namespace VirtualRobot
