#pragma once

#include <simox/geometry/mesh_loader.hpp>
#include <simox/plugins/assimp/export.hpp>

namespace simox::assimp
{

/// COLLADA, PLY, 3DS, glTF/GLB, OBJ, STL, OFF, FBX, DirectX and more through the Open Asset
/// Import Library, every node transform applied and polygons triangulated.
///
/// Units: COLLADA's `<unit meter=...>` is applied by assimp, so its geometry arrives in metres;
/// glTF is metres by its specification; the formats without units (STL, OBJ, PLY, 3DS, OFF, ...)
/// are taken as metres like Simox's STL. Everything comes out ×1000 in mm. The file's up axis
/// is kept (assimp's conversion of Z-up COLLADA to Y-up is switched off), as ROS tools do.
/// The format is recognised from the file's first bytes; the extension only picks assimp's
/// importer when it agrees with them.
class SIMOX_ASSIMP_EXPORT AssimpMeshLoader final : public geometry::MeshLoader
{
  public:
    static constexpr double kUnitScale = 1000.0;

    std::string name() const override { return "assimp"; }
    std::vector<std::string> formats() const override;

  protected:
    bool doCanRead(const geometry::MeshFileHeader& header) const override;
    geometry::MeshLoadResult doLoad(const std::filesystem::path& path,
                                    const geometry::MeshLoadOptions& options) const override;

  public:
    /// The format the header shows ("collada", "ply", "gltf", "glb", "3ds", "stl", "obj", "off",
    /// "fbx", "x", "ac", "ase", "blend"), or "" when none; also the file extension assimp wants.
    static std::string detectFormat(const geometry::MeshFileHeader& header);
};

} // namespace simox::assimp
