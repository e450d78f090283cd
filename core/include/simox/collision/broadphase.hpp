#pragma once
// The broadphase: which boxes overlap, by sweep and prune along x. The collision world runs its
// narrowphase on what this finds; the brute-force reference is every pair.

#include <simox/core/export.hpp>
#include <simox/geometry/bounding_box.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace simox::collision
{

/// Calls `visit(a, b)` for each pair of the boxes named in `indices` (into boxMin / boxMax) that
/// overlap, in no particular order, until `visit` returns false. `order` is the caller's buffer
/// (kept between calls so that a query allocates nothing).
template <class Index, class Visit>
void sweepAndPrune(const std::vector<Index>& indices, const std::vector<Eigen::Vector3d>& boxMin,
                   const std::vector<Eigen::Vector3d>& boxMax, std::vector<Index>& order,
                   Visit&& visit)
{
    // Sorted by min x, a box can only meet the boxes that start before it ends.
    order.assign(indices.begin(), indices.end());
    std::sort(order.begin(), order.end(),
              [&](Index x, Index y) { return boxMin[x].x() < boxMin[y].x(); });
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        const Index a = order[i];
        const double endX = boxMax[a].x();
        for (std::size_t j = i + 1; j < order.size(); ++j)
        {
            const Index b = order[j];
            if (boxMin[b].x() > endX)
                break;
            if ((boxMin[a].array() <= boxMax[b].array()).all() &&
                (boxMin[b].array() <= boxMax[a].array()).all() && !visit(a, b))
                return;
        }
    }
}

using ObjectPair = std::pair<std::size_t, std::size_t>; ///< indices, first < second

/// Pairs whose boxes, grown by `margin` (mm), overlap, sorted; empty boxes overlap nothing.
SIMOX_CORE_EXPORT std::vector<ObjectPair>
sweepAndPrune(const std::vector<geometry::AxisAlignedBox>& boxes, double margin = 0.0);

} // namespace simox::collision
