#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <Eigen/Geometry>

#include <string>

namespace simox::geometry
{

/// The mesh with every vertex mapped by `pose` (normals rotated with it).
SIMOX_CORE_EXPORT TriMesh transformed(const TriMesh& mesh, const Eigen::Isometry3f& pose);

/// Maps every vertex of `mesh` by `pose` in place.
SIMOX_CORE_EXPORT void transformInPlace(TriMesh& mesh, const Eigen::Isometry3f& pose);

/// Multiplies every vertex by `factor` (a unit conversion or a user scaling).
SIMOX_CORE_EXPORT void scaleInPlace(TriMesh& mesh, float factor);

/// Appends `other` to `target`, re-indexing its triangles and materials. Normals and per-triangle
/// materials stay consistent: when only one side has them the other side's are filled in
/// (computed normals, the default material).
SIMOX_CORE_EXPORT void append(TriMesh& target, const TriMesh& other);

/// One mesh holding all triangles of `a` and `b`.
SIMOX_CORE_EXPORT TriMesh merged(const TriMesh& a, const TriMesh& b);

/// Merges vertices closer than `tolerance` (0: bit-identical coordinates only) and drops
/// vertices no triangle uses. Triangles are all kept, even those that become degenerate, so
/// counts stay those of the file. Returns the number of vertices removed.
SIMOX_CORE_EXPORT std::size_t weldVertices(TriMesh& mesh, float tolerance = 0.0f);

/// Sets mesh.normals to one normal per triangle, from its counter-clockwise winding.
/// Degenerate triangles (zero area) get the zero vector, so callers can tell them apart.
SIMOX_CORE_EXPORT void computeFaceNormals(TriMesh& mesh);

/// Checks what every consumer relies on and throws simox::Exception naming `source`
/// (usually the file) and the first offending element: finite vertices, indices in range,
/// normals and triangleMaterial empty or one per triangle, material indices in range.
SIMOX_CORE_EXPORT void validate(const TriMesh& mesh, const std::string& source);

/// Sum of the triangle areas, in mm².
SIMOX_CORE_EXPORT double surfaceArea(const TriMesh& mesh);

} // namespace simox::geometry
