#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <simox/collision/collision_world.hpp>
#include <vector>

namespace VirtualRobot
{

/// The manual's collision setup (3.2.5.5): pairs of objects or sets that must not collide.
///
/// Sets added with addCollisionModel() are checked against each other (not within
/// themselves); pairs added with addCollisionPair() are checked as given. An object is never
/// checked against itself. Queries read the objects' current poses.
class SIMOX_FACADE_EXPORT CDManager
{
  public:
    /// Uses `checker`, or when null a checker of its own with the backend the user's
    /// configuration selects (simox.toml, SIMOX_CONFIG; pqp by default), not the global one.
    explicit CDManager(CollisionCheckerPtr checker = nullptr);

    void addCollisionModel(const SceneObjectSetPtr& set);
    void addCollisionModel(const RobotNodeSetPtr& set);
    void addCollisionModel(const SceneObjectPtr& object);

    void addCollisionPair(const SceneObjectPtr& a, const SceneObjectPtr& b);
    void addCollisionPair(const SceneObjectSetPtr& a, const SceneObjectSetPtr& b);
    void addCollisionPair(const RobotNodeSetPtr& a, const RobotNodeSetPtr& b);
    void addCollisionPair(const RobotNodeSetPtr& a, const SceneObjectSetPtr& b);
    void addCollisionPair(const SceneObjectSetPtr& a, const RobotNodeSetPtr& b);
    void addCollisionPair(const SceneObjectPtr& a, const SceneObjectSetPtr& b);
    void addCollisionPair(const SceneObjectSetPtr& a, const SceneObjectPtr& b);
    void addCollisionPair(const SceneObjectPtr& a, const RobotNodeSetPtr& b);
    void addCollisionPair(const RobotNodeSetPtr& a, const SceneObjectPtr& b);

    bool isInCollision();
    /// The smallest distance over all pairs (mm); infinity when there are none.
    float getDistance();
    /// getDistance() with the closest points (global frame, mm).
    float getDistance(Eigen::Vector3f& p1, Eigen::Vector3f& p2);

    CollisionCheckerPtr getCollisionChecker() const { return checker_; }

    /// This setup as the engine's collision world, for planners (Saba's CSpace): `robot`'s links
    /// move (queried with a RobotData of its model, so that threads check at once), every other
    /// registered object is fixed at its current pose, and `pairs` are the pairs this manager
    /// checks, less those the world allows (adjacent links, IgnoreCollision).
    struct PlanningWorld
    {
        simox::collision::CollisionWorldPtr world;
        simox::collision::PairSet pairs;
    };
    PlanningWorld planningWorld(const Robot& robot) const;
    /// Whether any pair or set is registered.
    bool hasCollisionModels() const { return !sets_.empty() || !pairs_.empty(); }

  private:
    using Group = std::vector<SceneObjectPtr>;
    struct GroupPair
    {
        Group a;
        Group b;
    };
    /// Every pair to check: the explicit ones, then the sets against each other.
    std::vector<GroupPair> allPairs() const;
    /// allPairs() as the checker's model lists.
    std::vector<std::pair<std::vector<CollisionModelPtr>, std::vector<CollisionModelPtr>>>
    modelLists() const;

    CollisionCheckerPtr checker_;
    std::vector<Group> sets_;
    std::vector<GroupPair> pairs_;
};

} // namespace VirtualRobot
