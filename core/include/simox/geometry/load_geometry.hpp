#pragma once
// One merged mesh from the <File>s or <Primitives> of a Visualization or CollisionModel.

#include <simox/core/diagnostics.hpp>
#include <simox/core/export.hpp>
#include <simox/geometry/mesh_loader_set.hpp>
#include <simox/geometry/primitives.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace simox::geometry
{

struct GeometryFile
{
    std::filesystem::path path;
    /// boundingbox="true": the file's mesh is replaced by its axis-aligned box.
    bool boundingBox = false;
};

/// Files or primitives (never both, as in Simox), and a scaling applied after unit conversion.
struct GeometrySource
{
    std::vector<GeometryFile> files;
    std::vector<PlacedPrimitive> primitives;
    float scaling = 1.0f;
    TessellationOptions tessellation;
    MeshLoadOptions loadOptions;
};

struct Geometry
{
    /// Everything merged, in mm.
    TriMesh mesh;
    /// The exact shapes (scaled), for backends with native primitives; empty for files.
    std::vector<PlacedPrimitive> primitives;
    /// For each file, the loader that read it.
    std::vector<std::string> loaders;
};

/// Loads and merges the source. Throws simox::Exception (naming the file) when a file is
/// missing or bad, or when both files and primitives are given; warnings of the loaders go to
/// `warnings` (nothing is reported when it is empty).
SIMOX_CORE_EXPORT Geometry loadGeometry(const GeometrySource& source, const MeshLoaderSet& loaders,
                                        const WarningSink& warnings = {});

/// Convenience: files only.
SIMOX_CORE_EXPORT Geometry loadGeometry(const std::vector<GeometryFile>& files,
                                        const MeshLoaderSet& loaders, float scaling = 1.0f,
                                        const WarningSink& warnings = {});

} // namespace simox::geometry
