#pragma once
// The mesh-loader plugin kind: reads one mesh file into a TriMesh in millimetres.

#include <simox/core/diagnostics.hpp>
#include <simox/core/export.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/plugin/parameters.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace simox::geometry
{

/// What loaders look at to decide whether they can read a file: its first bytes and its size.
/// Formats are told apart by content, never by extension (Simox data has VRML files named .iv).
struct SIMOX_CORE_EXPORT MeshFileHeader
{
    static constexpr std::size_t kHeadSize = 4096;

    std::filesystem::path path;
    std::uintmax_t fileSize = 0;
    /// The first min(kHeadSize, fileSize) bytes.
    std::string head;

    /// Reads the header; throws simox::Exception naming the file when it does not exist,
    /// is not a regular file or cannot be opened.
    static MeshFileHeader read(const std::filesystem::path& path);

    /// True when head (after leading whitespace) starts with `prefix`.
    bool startsWith(const std::string& prefix) const;
    /// The file name's extension in lower case, with the dot (a hint for error messages only).
    std::string lowerExtension() const;
};

struct MeshLoadOptions
{
    /// Merge bit-identical vertices (Simox does for STL: a 12-triangle cube has 8 vertices).
    bool weldVertices = true;
    /// Fill TriMesh::normals with per-face normals.
    bool computeNormals = true;
};

struct MeshLoadResult
{
    /// The triangles in millimetres, in the file's own frame.
    TriMesh mesh;
    /// The format read, e.g. "stl-binary", "stl-ascii", "obj", "inventor", "vrml2", "collada".
    std::string format;
    /// MeshLoader::name() of the loader that read it.
    std::string loader;
    /// The factor applied to the file's coordinates to get mm (1000 for metre formats).
    double unitScale = 1.0;
    /// Non-fatal findings (ignored nodes, missing material libraries).
    std::vector<Warning> warnings;
};

/// Reads mesh files of some formats. Implementations are stateless or guard their state, so one
/// loader may be used from several threads. Loaders declare their settings with declareParam
/// (plugin::Parameterized), set from a config's [mesh-loader.NAME] table.
class SIMOX_CORE_EXPORT MeshLoader : public plugin::Parameterized<MeshLoader>
{
  public:
    static constexpr const char* kPluginKind = "mesh-loader";

    MeshLoader() = default;
    virtual ~MeshLoader();

    /// The name configs select the loader by ("stl", "obj", "coin", "assimp").
    virtual std::string name() const = 0;
    /// Human-readable names of the formats the loader reads ("STL (ASCII, binary)").
    virtual std::vector<std::string> formats() const = 0;
    /// Whether the file's content looks like a format this loader reads.
    bool canRead(const MeshFileHeader& header) const
    {
        return plugin::guardedCall(kPluginKind, name(), [&] { return doCanRead(header); });
    }
    /// Reads the file. Throws simox::Exception naming the file for every kind of bad input
    /// (truncated, inconsistent counts, non-finite coordinates, indices out of range, missing
    /// includes). The returned mesh passes validate(). Whatever the loader throws reaches the
    /// caller as a simox::Exception thrown anew here, on the caller's side of the plugin
    /// boundary (see guardedCall), so it outlives the loader's library.
    MeshLoadResult load(const std::filesystem::path& path,
                        const MeshLoadOptions& options = {}) const
    {
        return plugin::guardedCall(kPluginKind, name(), [&] { return doLoad(path, options); });
    }

  protected:
    virtual bool doCanRead(const MeshFileHeader& header) const = 0;
    virtual MeshLoadResult doLoad(const std::filesystem::path& path,
                                  const MeshLoadOptions& options) const = 0;
};

} // namespace simox::geometry
