#pragma once

#include <cstddef>
#include <simox/collision/collision_backend.hpp>
#include <simox/core/export.hpp>

namespace simox::collision
{

/// The built-in backend `pqp`, after Gottschalk, Lin and Manocha (OBBTree, SIGGRAPH 1996) and
/// Larsen et al. (fast distance queries, 1999): a flat tree of oriented boxes with rectangle
/// swept spheres, one triangle per leaf, built top-down by splitting along the longest axis at
/// the mean. Overlap: separating axis test per box pair, exact triangle test at the leaves.
/// Distance: the overlap traversal first (intersecting triangles answer 0), then best-first
/// branch and bound with box and RSS lower bounds, exact triangle distance at the leaves.
/// Models are immutable, queries are const and lock free.
class SIMOX_CORE_EXPORT PqpBackend : public CollisionBackend
{
  public:
    std::string name() const override { return "pqp"; }

  protected:
    std::shared_ptr<const CollisionModel>
    doCreateModel(const geometry::TriMesh& mesh) const override;
    CollisionResult doCollide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const CollisionRequest& request) const override;
    DistanceResult doDistance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const DistanceRequest& request) const override;
};

namespace pqp
{

/// Test access to the distance search's pruning bound (models made by PqpBackend).
struct NodeBoundCheck
{
    double lowerBound; ///< the bound the search prunes with
    double exact;      ///< the distance between the two nodes' triangles, by brute force
};

/// Number of nodes of a `pqp` model's tree.
SIMOX_CORE_EXPORT std::size_t treeNodeCount(const CollisionModel& model);

/// The lower bound and the exact distance for node `nodeA` of `a` and node `nodeB` of `b`,
/// with `b`'s frame at `bInA` in `a`'s. Throws simox::Exception on a node
/// index out of range or a model of another backend.
SIMOX_CORE_EXPORT NodeBoundCheck checkNodeDistanceLowerBound(const CollisionModel& a,
                                                             std::size_t nodeA,
                                                             const CollisionModel& b,
                                                             std::size_t nodeB,
                                                             const Eigen::Isometry3d& bInA);

} // namespace pqp

} // namespace simox::collision
