#pragma once
// Remembers which <Visualization>/<CollisionModel> declaration (files or primitives) a loaded
// mesh came from, so that a saved object refers to the same files again. The facade's
// VisualizationNode and CollisionModel keep only the mesh; meshes are immutable and shared by
// clones, so the mesh pointer identifies the declaration. Entries hold the mesh weakly and
// disappear with it. Internal to the library; thread-safe.

#include <simox/geometry/tri_mesh.hpp>
#include <simox/model/geometry_spec.hpp>

#include <memory>
#include <optional>

namespace VirtualRobot::xmlio
{

/// Records `spec` (its mesh must be set) as the declaration of spec.mesh.
void rememberGeometrySource(const simox::model::GeometrySpec& spec);
/// The declaration `mesh` was loaded from (mesh set to `mesh`), if it was loaded from XML.
std::optional<simox::model::GeometrySpec>
geometrySourceOf(const std::shared_ptr<const simox::geometry::TriMesh>& mesh);

} // namespace VirtualRobot::xmlio
