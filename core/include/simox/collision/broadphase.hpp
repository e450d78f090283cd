#pragma once
// Queries over many objects: a sweep-and-prune broadphase on world boxes, pair filtering, and
// the backend's narrowphase for the pairs that remain.

#include <cstddef>
#include <memory>
#include <set>
#include <simox/collision/collision_backend.hpp>
#include <simox/core/export.hpp>
#include <simox/geometry/bounding_box.hpp>
#include <utility>
#include <vector>

namespace simox::collision
{

/// One object of a multi-object query: a backend model at a world pose, and the box around its
/// geometry in its own frame (for the broadphase).
struct CollisionObject
{
    std::shared_ptr<const CollisionModel> model;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    geometry::AxisAlignedBox localBounds;
};

using ObjectPair = std::pair<std::size_t, std::size_t>; ///< indices, first < second

/// Which object pairs a query considers: every pair except ignored ones (adjacent links,
/// IgnoreCollision), or, once any pair is allowed explicitly, only the allowed ones.
class SIMOX_CORE_EXPORT PairFilter
{
  public:
    void ignore(std::size_t a, std::size_t b);
    void allow(std::size_t a, std::size_t b);
    bool accepts(std::size_t a, std::size_t b) const;

  private:
    static ObjectPair ordered(std::size_t a, std::size_t b);
    std::set<ObjectPair> ignored_;
    std::set<ObjectPair> allowed_;
};

/// Pairs whose world boxes, grown by `margin` (mm), overlap: sort by min x, sweep.
SIMOX_CORE_EXPORT std::vector<ObjectPair>
sweepAndPrune(const std::vector<geometry::AxisAlignedBox>& worldBounds, double margin = 0.0);

/// The boxes of the objects at their poses.
SIMOX_CORE_EXPORT std::vector<geometry::AxisAlignedBox>
worldBounds(const std::vector<CollisionObject>& objects);

struct MultiCollisionResult
{
    bool collision = false;
    /// The colliding pairs found (all of them unless the query stopped at the first).
    std::vector<ObjectPair> pairs;
};

/// Colliding pairs among `objects` that `filter` accepts.
SIMOX_CORE_EXPORT MultiCollisionResult collideAll(const CollisionBackend& backend,
                                                  const std::vector<CollisionObject>& objects,
                                                  const PairFilter& filter,
                                                  const CollisionRequest& request,
                                                  bool stopAtFirst = true);

struct MultiDistanceResult
{
    DistanceResult nearest; ///< infinity when no pair is accepted
    ObjectPair pair{0, 0};
};

/// The smallest distance over the accepted pairs; pairs whose boxes are already farther apart
/// than the best distance so far are skipped.
SIMOX_CORE_EXPORT MultiDistanceResult distanceAll(const CollisionBackend& backend,
                                                  const std::vector<CollisionObject>& objects,
                                                  const PairFilter& filter);

} // namespace simox::collision
