#pragma once

#include <simox/geometry/mesh_loader.hpp>
#include <simox/plugins/coin/export.hpp>

namespace simox::coin
{

/// Open Inventor 1/2 and VRML 1/2 through Coin3D: every shape triangulated by a
/// SoCallbackAction, with the transforms, Units nodes and scales as Coin applies them.
///
/// Coin's unit is the metre, so the triangles come out ×1000 in mm: a file with
/// `Units { units MILLIMETERS }` or `Transform { scale 0.001 ... }` keeps its numbers, a file with
/// neither is read as metres (as Simox does). `File` includes resolve relative to the including
/// file's directory; a missing include throws. Materials are kept per triangle.
///
/// Coin is not thread-safe: loads are serialised by a process-wide lock.
class SIMOX_COIN_EXPORT CoinMeshLoader final : public geometry::MeshLoader
{
  public:
    static constexpr double kUnitScale = 1000.0;

    CoinMeshLoader();

    std::string name() const override { return "coin"; }
    std::vector<std::string> formats() const override;

  protected:
    bool doCanRead(const geometry::MeshFileHeader& header) const override;
    geometry::MeshLoadResult doLoad(const std::filesystem::path& path,
                                    const geometry::MeshLoadOptions& options) const override;

  public:
};

} // namespace simox::coin
