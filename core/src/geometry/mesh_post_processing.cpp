#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/mesh_post_processing.hpp>

namespace simox::geometry
{

void finishLoadedMesh(TriMesh& mesh, double unitScale, const MeshLoadOptions& options,
                      const std::string& source)
{
    validate(mesh, source);
    if (options.weldVertices)
        weldVertices(mesh);
    if (unitScale != 1.0)
    {
        scaleInPlace(mesh, static_cast<float>(unitScale));
        validate(mesh, source);
    }
    if (options.computeNormals)
        computeFaceNormals(mesh);
}

} // namespace simox::geometry
