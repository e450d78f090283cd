#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/mesh_loader.hpp>

namespace simox::geometry
{

/// Built-in STL reader, ASCII and binary. Coordinates are metres (as Simox reads them) and come
/// out in mm. Binary is recognised by its size (84 + 50·n bytes for the n triangles the header
/// declares), so binary files whose 80-byte header begins with "solid" still read as binary.
class SIMOX_CORE_EXPORT StlLoader final : public MeshLoader
{
  public:
    static constexpr double kUnitScale = 1000.0;

    std::string name() const override { return "stl"; }
    std::vector<std::string> formats() const override;

  protected:
    bool doCanRead(const MeshFileHeader& header) const override;
    MeshLoadResult doLoad(const std::filesystem::path& path,
                          const MeshLoadOptions& options) const override;

  public:
    /// True when the size matches the triangle count of a binary header.
    static bool isBinaryStl(const MeshFileHeader& header);
};

} // namespace simox::geometry
