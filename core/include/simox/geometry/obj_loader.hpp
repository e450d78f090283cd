#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/mesh_loader.hpp>

namespace simox::geometry
{

/// Built-in Wavefront OBJ reader: `v` and `f` (polygons fan-triangulated; i, i/t, i//n, i/t/n
/// and negative indices), `mtllib`/`usemtl` mapped to materials (Kd, Ka, Ks, Ns, d, Tr).
/// OBJ carries no unit; it is read as metres like STL (docs/file-formats.md, "Mesh units").
class SIMOX_CORE_EXPORT ObjLoader final : public MeshLoader
{
  public:
    static constexpr double kUnitScale = 1000.0;

    std::string name() const override { return "obj"; }
    std::vector<std::string> formats() const override;

  protected:
    bool doCanRead(const MeshFileHeader& header) const override;
    MeshLoadResult doLoad(const std::filesystem::path& path,
                          const MeshLoadOptions& options) const override;
};

} // namespace simox::geometry
