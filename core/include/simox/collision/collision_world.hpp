#pragma once
// The collision world: one robot's links, static obstacles and movable objects as backend
// models, queried with a RobotData. Built once, then const: any number of threads query one
// world, each with its own RobotData (and, for speed, its own WorldScratch).

#include <simox/collision/allowed_collision_matrix.hpp>
#include <simox/collision/collision_backend.hpp>
#include <simox/collision/link_pair_rules.hpp>
#include <simox/collision/world_queries.hpp>
#include <simox/core/export.hpp>
#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/primitives.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace simox::collision
{

enum class BodyKind : std::uint8_t
{
    Link,     ///< geometry of a robot node; moves with the RobotData
    Obstacle, ///< fixed in the world
    Object,   ///< movable: at its own pose unless a query gives another (WorldQueryScope)
};

/// One rigid piece of geometry of the world.
struct Body
{
    std::string name;
    BodyKind kind = BodyKind::Obstacle;
    /// Link: the node that carries the geometry; an object attached to a link: that link.
    model::NodeIndex node = model::kNoIndex;
    /// Link or attached object: the geometry's pose in the node frame. Obstacle or free object:
    /// its pose in the world.
    Pose pose = Pose::Identity();
    bool poseIsIdentity = true;
    /// Object: its index among the world's movable objects (WorldQueryScope::objectPoses).
    std::size_t objectSlot = 0;
    std::shared_ptr<const CollisionModel> model;
    /// The triangles the model was built from (the geometry's own frame), for contacts and
    /// references; may be null when the caller gave a backend model directly.
    std::shared_ptr<const geometry::TriMesh> mesh;
    geometry::AxisAlignedBox localBounds;
};

/// A set of bodies (by index), e.g. "the right arm and hand" or "the obstacles".
class SIMOX_CORE_EXPORT BodyGroup
{
  public:
    BodyGroup() = default;
    BodyGroup(std::size_t worldBodies, std::vector<BodyIndex> bodies);

    const std::vector<BodyIndex>& bodies() const { return bodies_; }
    bool contains(BodyIndex body) const { return body < member_.size() && member_[body] != 0; }
    bool empty() const { return bodies_.empty(); }
    /// The bodies of both groups.
    BodyGroup united(const BodyGroup& other) const;

  private:
    std::vector<BodyIndex> bodies_;
    std::vector<std::uint8_t> member_;
};

/// A precomputed list of checked pairs (the matrix already applied), for one kind of query:
/// self-collision, arm against torso, robot against the scene. Build once, query often.
class SIMOX_CORE_EXPORT PairSet
{
  public:
    PairSet() = default;
    PairSet(std::size_t worldBodies, std::vector<BodyPair> pairs);

    const std::vector<BodyPair>& pairs() const { return pairs_; }
    /// The bodies some pair involves, sorted.
    const std::vector<BodyIndex>& bodies() const { return bodies_; }
    bool contains(BodyIndex a, BodyIndex b) const
    {
        return member_[static_cast<std::size_t>(a) * worldBodies_ + b] != 0;
    }
    bool empty() const { return pairs_.empty(); }
    std::size_t size() const { return pairs_.size(); }
    /// The number of bodies of the world the set was made for.
    std::size_t worldBodies() const { return worldBodies_; }

  private:
    std::size_t worldBodies_ = 0;
    std::vector<BodyPair> pairs_;
    std::vector<BodyIndex> bodies_;
    std::vector<std::uint8_t> member_; ///< symmetric worldBodies x worldBodies
};

/// Per-thread buffers of the queries (world poses and boxes of the bodies, broadphase lists).
/// Reusing one per thread keeps queries free of allocations; never share one between threads.
struct WorldScratch
{
    std::vector<Pose> poses;
    std::vector<Eigen::Vector3d> boxMin;
    std::vector<Eigen::Vector3d> boxMax;
    std::vector<BodyIndex> order;
    struct Candidate
    {
        double gap; ///< the box gap (distance queries sort by it)
        BodyPair pair;
    };
    std::vector<Candidate> candidates;
    /// The pairs that collided lately, most recent first: a first-hit query tries them before
    /// the broadphase, since consecutive queries (a planner's edge, a closing hand, a sampler)
    /// tend to hit the same few pairs again.
    static constexpr std::size_t kRecentHits = 8;
    std::array<BodyPair, kRecentHits> recentHits{};
    std::size_t recentCount = 0;
    /// Remembers `pair` as the most recent hit.
    void rememberHit(const BodyPair& pair)
    {
        std::size_t i = 0;
        while (i < recentCount && recentHits[i] != pair)
            ++i;
        if (i == recentCount && recentCount < kRecentHits)
            ++recentCount;
        for (std::size_t j = std::min(i, kRecentHits - 1); j > 0; --j)
            recentHits[j] = recentHits[j - 1];
        recentHits[0] = pair;
    }
};

/// Options of CollisionWorldBuilder: which of the model's link pairs are never checked.
using CollisionWorldOptions = LinkPairRules;

class CollisionWorld;
using CollisionWorldPtr = std::shared_ptr<const CollisionWorld>;

/// Collects a robot, obstacles and objects, then builds the immutable world.
class SIMOX_CORE_EXPORT CollisionWorldBuilder
{
  public:
    explicit CollisionWorldBuilder(std::shared_ptr<const CollisionBackend> backend,
                                   CollisionWorldOptions options = {});
    ~CollisionWorldBuilder();
    CollisionWorldBuilder(CollisionWorldBuilder&&) noexcept;
    CollisionWorldBuilder& operator=(CollisionWorldBuilder&&) noexcept;

    /// Every node of `robot` with a collision mesh becomes a Link body named like the node.
    /// One robot per world (the one its RobotData describes). Throws on a second call.
    CollisionWorldBuilder& setRobot(std::shared_ptr<const model::RobotModel> robot);
    /// Only the given nodes' geometry (those without a mesh are skipped), e.g. a hand.
    CollisionWorldBuilder& setRobot(std::shared_ptr<const model::RobotModel> robot,
                                    const std::vector<model::NodeIndex>& nodes);

    /// Where the backend models of meshes come from (e.g. a cache that outlives the world);
    /// by default each mesh's model is built here. Set it before adding geometry.
    using ModelSource = std::function<std::shared_ptr<const CollisionModel>(
        const std::shared_ptr<const geometry::TriMesh>&)>;
    CollisionWorldBuilder& setModelSource(ModelSource source);

    /// A static body at `worldPose`; returns its index.
    BodyIndex addObstacle(std::string name, std::shared_ptr<const geometry::TriMesh> mesh,
                          const Pose& worldPose);
    /// A static body of exact shapes (native primitives where the backend has them).
    BodyIndex addObstacle(std::string name, const std::vector<geometry::PlacedPrimitive>& shapes,
                          const Pose& worldPose);
    /// A movable body, at `defaultPose` unless a query says where it is.
    BodyIndex addObject(std::string name, std::shared_ptr<const geometry::TriMesh> mesh,
                        const Pose& defaultPose);
    /// A body that moves with robot node `node` (a grasped object, a tool) at `inNodeFrame`.
    BodyIndex attachObject(std::string name, std::shared_ptr<const geometry::TriMesh> mesh,
                           std::string_view node, const Pose& inNodeFrame);
    /// Bodies whose backend model the caller built already (with this builder's backend);
    /// `localBounds` is the box around its geometry in its own frame.
    BodyIndex addBody(Body body);

    /// Pairs never checked, by body name (both must exist at build()).
    CollisionWorldBuilder& allow(std::string first, std::string second);
    /// The sampled entries of a saved matrix (loadSampledAllowedPairs); unknown names are an
    /// error at build() naming the file's robot.
    CollisionWorldBuilder& allowSampled(SampledAllowedPairs pairs);

    /// Throws simox::Exception for unknown names or a body without geometry.
    CollisionWorldPtr build() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The world itself. Every query is const and thread-safe.
class SIMOX_CORE_EXPORT CollisionWorld
{
  public:
    const CollisionBackend& backend() const { return *backend_; }
    const std::shared_ptr<const CollisionBackend>& backendPtr() const { return backend_; }
    /// Null for a world without a robot.
    const std::shared_ptr<const model::RobotModel>& robot() const { return robot_; }

    const std::vector<Body>& bodies() const { return bodies_; }
    const Body& body(BodyIndex index) const { return bodies_[index]; }
    std::size_t numberOfBodies() const { return bodies_.size(); }
    std::size_t numberOfObjects() const { return objectBodies_.size(); }
    /// The body of a name; throws simox::Exception listing a few names when there is none.
    BodyIndex findBody(std::string_view name) const;
    /// The Link body of a robot node, or -1 when the node has no geometry.
    long linkBody(model::NodeIndex node) const;
    /// The body of object slot `slot`.
    BodyIndex objectBody(std::size_t slot) const { return objectBodies_[slot]; }

    const AllowedCollisionMatrix& allowedCollisions() const { return acm_; }

    // Groups.
    BodyGroup robotBodies() const;
    BodyGroup environmentBodies() const; ///< obstacles and free objects
    /// The Link bodies (and objects attached to them) of the given nodes; nodes without
    /// geometry are skipped. Throws for an unknown node name.
    BodyGroup bodiesOfNodes(const std::vector<std::string>& nodeNames) const;
    BodyGroup bodiesOfNodes(const std::vector<model::NodeIndex>& nodes) const;
    BodyGroup group(const std::vector<std::string>& bodyNames) const;

    // Pair sets (matrix applied).
    /// Every checked pair: robot self-collision, robot and attached objects against the
    /// environment, movable objects against everything.
    const PairSet& allPairs() const { return allPairs_; }
    /// Pairs within the robot (links and attached objects).
    PairSet selfPairs() const;
    /// Pairs of one body from `a` and one from `b` (a body in both groups is not paired with
    /// itself; a pair that appears both ways counts once).
    PairSet pairsBetween(const BodyGroup& a, const BodyGroup& b) const;
    /// Pairs within one group.
    PairSet pairsWithin(const BodyGroup& group) const;

    // Queries. `data` describes the world's robot (ignored when there is none).
    WorldCollisionResult collide(const model::RobotData& data, const WorldCollisionRequest& request,
                                 WorldScratch& scratch) const;
    WorldCollisionResult collide(const model::RobotData& data,
                                 const WorldCollisionRequest& request = {}) const;
    /// The planners' question: is any pair of `pairs` (null: all) in collision?
    bool inCollision(const model::RobotData& data, const PairSet* pairs,
                     WorldScratch& scratch) const;
    bool inCollision(const model::RobotData& data, const PairSet* pairs = nullptr) const;

    WorldDistanceResult distance(const model::RobotData& data, const WorldDistanceRequest& request,
                                 WorldScratch& scratch) const;
    WorldDistanceResult distance(const model::RobotData& data,
                                 const WorldDistanceRequest& request = {}) const;

    /// The world pose of a body at `data` (and `objectPoses`, see WorldQueryScope).
    Pose bodyPose(BodyIndex body, const model::RobotData& data,
                  const std::vector<Pose>* objectPoses = nullptr) const;

  private:
    friend class CollisionWorldBuilder;
    CollisionWorld() = default;

    void checkQuery(const model::RobotData& data, const WorldQueryScope& scope) const;
    /// Poses and boxes of the pair set's bodies into scratch.
    void placeBodies(const PairSet& pairs, const model::RobotData& data,
                     const std::vector<Pose>* objectPoses, double grow,
                     WorldScratch& scratch) const;

    std::shared_ptr<const CollisionBackend> backend_;
    std::shared_ptr<const model::RobotModel> robot_;
    std::vector<Body> bodies_;
    std::vector<BodyIndex> objectBodies_;
    std::vector<long> linkBodyOfNode_;
    AllowedCollisionMatrix acm_;
    PairSet allPairs_;
};

} // namespace simox::collision
