#pragma once
// What every mesh loader (STL, OBJ, and the coin and assimp plugins) does after reading a file.

#include <simox/core/export.hpp>
#include <simox/geometry/mesh_loader.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <string>

namespace simox::geometry
{

/// Turns the triangles as read (in the file's units) into the loader's result, in this order:
/// validate (so that nothing indexes with a bad index; errors name `source`), merge bit-identical
/// vertices when options.weldVertices (before scaling: coincident corners are bit-identical in
/// the file's own numbers), scale by `unitScale` to millimetres, validate again when scaled (a
/// coordinate may overflow), and per-face normals when options.computeNormals. Triangles are all
/// kept, degenerate ones too, so counts stay those of the file.
SIMOX_CORE_EXPORT void finishLoadedMesh(TriMesh& mesh, double unitScale,
                                        const MeshLoadOptions& options, const std::string& source);

} // namespace simox::geometry
