#pragma once
// Simox's defaults for <Physics> (spec/simox-xml-format.md 3.10): the centre of mass at the
// centre of the mesh's bounding box and the inertia of that box when none is given.

#include <simox/core/export.hpp>
#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <Eigen/Core>

namespace simox::geometry
{

/// The centre of the mesh's axis-aligned box in mesh coordinates (mm), as
/// CoM location="VisualizationBBoxCenter" asks. Zero for an empty mesh.
SIMOX_CORE_EXPORT Eigen::Vector3f boundingBoxCenter(const TriMesh& mesh);

/// Inertia (kg·m², about the box centre) of a solid box of `massKg` filling `boxMm`:
/// diag(m(ly²+lz²)/12, m(lx²+lz²)/12, m(lx²+ly²)/12) with the edge lengths l in metres.
SIMOX_CORE_EXPORT Eigen::Matrix3f boxInertia(float massKg, const AxisAlignedBox& boxMm);

/// The inertia Simox uses when the file gives none: identity when mass <= 0, the box inertia of
/// the mesh's bounding box, or 0.01·m·I when there is no mesh (nullptr or no triangles).
SIMOX_CORE_EXPORT Eigen::Matrix3f defaultInertia(float massKg, const TriMesh* mesh);

} // namespace simox::geometry
