#pragma once
// The `pqp` backend's bounding volume hierarchy (internal to libsimox-core).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <simox/collision/collision_backend.hpp>
#include <vector>

namespace simox::collision::pqp
{

/// One node of the tree, in the model's frame: an oriented box (collision) and a rectangle
/// swept sphere (distance) sharing the box's axes. Children are stored next to each other.
struct ObbNode
{
    Eigen::Matrix3d axes; ///< columns: the box axes, axes.col(0) the longest, col(2) the shortest
    Eigen::Vector3d center;
    Eigen::Vector3d halfExtents; ///< along axes.col(0..2)
    /// The RSS: the rectangle centred at rssCenter with half lengths rssHalf along axes.col(0)
    /// and axes.col(1), swept by a sphere of radius rssRadius. It holds every vertex below.
    Eigen::Vector3d rssCenter;
    Eigen::Vector2d rssHalf;
    double rssRadius = 0.0;
    std::int32_t firstChild = -1; ///< -1 for a leaf; else children firstChild, firstChild + 1
    std::int32_t triangle = -1;   ///< a leaf's triangle (index into ObbTree::triangles)

    bool isLeaf() const { return firstChild < 0; }
    /// How much a pair traversal descends this box before the other one.
    double size() const { return halfExtents.maxCoeff(); }
};

struct ObbTree : CollisionModel
{
    using Triangle = std::array<Eigen::Vector3d, 3>;
    std::vector<Triangle> triangles; ///< in leaf order
    std::vector<ObbNode> nodes;      ///< nodes[0] is the root (when not empty)
};

/// Builds the tree top-down: each box from the area-weighted covariance of its triangles, its
/// RSS from the box (radius the half thickness, rectangle shrunk as far as the sphere allows),
/// split along the box's longest axis at the mean of the triangle centroids (median when the
/// mean splits nothing off).
ObbTree buildObbTree(const geometry::TriMesh& mesh);

} // namespace simox::collision::pqp
