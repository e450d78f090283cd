#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <cstdint>
#include <vector>

namespace simox::geometry
{

/// A closed convex triangle mesh around a point set.
struct SIMOX_CORE_EXPORT ConvexHull
{
    /// Outward counter-clockwise triangles with per-face normals; its vertices are copies of
    /// input points.
    TriMesh mesh;
    /// For each hull vertex, the index of the input point it was copied from.
    std::vector<std::uint32_t> inputIndices;
};

/// The 3D convex hull (quickhull). Points closer to a face than a tolerance relative to the
/// input's size count as inside. Throws simox::Exception when the points span no volume
/// (fewer than four, or all on one plane) or are not finite.
SIMOX_CORE_EXPORT ConvexHull computeConvexHull(const std::vector<Eigen::Vector3f>& points);
SIMOX_CORE_EXPORT ConvexHull computeConvexHull(const TriMesh& mesh);

} // namespace simox::geometry
