#pragma once
// An end effector and the objects it grasps as one collision world, built once and then const:
// any number of threads close the hand in it, each with its own RobotData and WorldScratch.

#include <simox/collision/collision_world.hpp>
#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_model.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::grasping
{

/// An object the hand may touch: its geometry in its own frame (mm) and its pose in the world.
struct HandTarget
{
    std::string name;
    std::shared_ptr<const geometry::TriMesh> mesh;
    Pose pose = Pose::Identity();
};

struct HandWorldOptions
{
    /// Where the backend models of meshes come from (e.g. a cache that outlives the world);
    /// by default each is built here.
    collision::CollisionWorldBuilder::ModelSource modelSource;
    /// Fixed obstacles that are no grasp targets (a table): the planner refuses a hand pose
    /// that touches them; closing ignores them.
    std::vector<HandTarget> obstacles;
};

/// The hand's links (statics and actors of one end effector of `model`), the targets as movable
/// objects (object slot = target index, so a query may move them) and the obstacles.
class SIMOX_CORE_EXPORT HandWorld
{
  public:
    /// One joint of an actor and its signed closing speed.
    struct ActorJoint
    {
        model::NodeIndex node = model::kNoIndex;
        double direction = 1.0;
    };
    /// How far a joint's motion can move the bodies of a pair set: a change dq of joint
    /// `joint` (an index into RobotData::q) moves the two bodies of any pair towards each
    /// other by at most perUnit * |dq| (mm), whatever the other joints' values.
    struct Reach
    {
        model::JointIndex joint = model::kNoIndex;
        double perUnit = 0.0;
    };
    /// What closing one actor checks.
    struct Actor
    {
        std::vector<ActorJoint> joints;
        /// The actor's bodies (considerCollisions not None) against every target.
        collision::PairSet againstTargets;
        /// Bodies with the Actors bit against the other actors, with the Static bit against
        /// the statics.
        collision::PairSet againstHand;
        /// The joints that move the bodies of againstTargets / againstHand, with their reach
        /// (closeActors skips the queries that a measured clearance already answers).
        std::vector<Reach> targetReach;
        std::vector<Reach> handReach;
    };

    /// Throws simox::Exception for a null model or backend, an unknown end effector ("expected
    /// one of: ..."), a target or obstacle without a mesh or with a mesh without triangles.
    HandWorld(std::shared_ptr<const model::RobotModel> model, const std::string& endEffector,
              std::shared_ptr<const collision::CollisionBackend> backend,
              std::vector<HandTarget> targets, HandWorldOptions options = {});

    const model::RobotModel& model() const { return *model_; }
    const std::shared_ptr<const model::RobotModel>& modelPtr() const { return model_; }
    const model::EndEffectorSpec& endEffector() const { return *eef_; }
    const collision::CollisionWorld& world() const { return *world_; }

    std::size_t numberOfTargets() const { return targets_.size(); }
    const HandTarget& target(std::size_t t) const { return targets_[t]; }
    collision::BodyIndex targetBody(std::size_t t) const { return world_->objectBody(t); }

    const std::vector<Actor>& actors() const { return actors_; }
    /// The bodies of the static parts (statics with geometry).
    const std::vector<collision::BodyIndex>& staticBodies() const { return staticBodies_; }
    /// Every hand body against every target (does the hand touch the object?).
    const collision::PairSet& handAgainstTargets() const { return handAgainstTargets_; }
    /// Every hand body against the obstacles (empty without obstacles).
    const collision::PairSet& handAgainstObstacles() const { return handAgainstObstacles_; }

    /// The world poses of the targets as added (WorldQueryScope::objectPoses order).
    std::vector<Pose> targetPoses() const;

    /// Contacts are measured by the built-in `pqp` distance whatever backend decides the
    /// collisions: where a finger face lies flat on the object the closest points are a whole
    /// patch, and each backend picks another point of it; one measure keeps contacts (and so
    /// grasp qualities) independent of the backend. These are its models, by body index.
    const collision::CollisionBackend& contactBackend() const { return *contactBackend_; }
    const collision::CollisionModel& contactModel(collision::BodyIndex body) const
    {
        return *contactModels_[body];
    }
    /// The clearance (mm) a measured distance must keep beyond the bodies' possible motion
    /// before closeActors takes a collision query as answered "free": 1e-3 on pqp (its
    /// distance and collision tests share the triangles), 1 on other backends (their collision
    /// margins).
    double clearanceMargin() const { return clearanceMargin_; }

  private:
    std::shared_ptr<const model::RobotModel> model_;
    const model::EndEffectorSpec* eef_ = nullptr;
    std::vector<HandTarget> targets_;
    collision::CollisionWorldPtr world_;
    std::vector<Actor> actors_;
    std::vector<collision::BodyIndex> staticBodies_;
    collision::PairSet handAgainstTargets_;
    collision::PairSet handAgainstObstacles_;
    std::shared_ptr<const collision::CollisionBackend> contactBackend_;
    std::vector<std::shared_ptr<const collision::CollisionModel>> contactModels_;
    double clearanceMargin_ = 1.0;
};

using HandWorldPtr = std::shared_ptr<const HandWorld>;

} // namespace simox::grasping
