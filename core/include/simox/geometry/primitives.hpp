#pragma once
// Simox's <Primitives> (spec/simox-xml-format.md 3.9): exact shapes in millimetres, kept as
// such for backends with native primitives and tessellated for everything that needs triangles.

#include <simox/core/export.hpp>
#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <Eigen/Geometry>

#include <variant>
#include <vector>

namespace simox::geometry
{

/// A box centred on its frame: width along x, height along y, depth along z (mm).
struct Box
{
    float width = 0.0f;
    float height = 0.0f;
    float depth = 0.0f;
};

/// A sphere centred on its frame (mm).
struct Sphere
{
    float radius = 0.0f;
};

/// A cylinder centred on its frame with its axis along the local y axis (Coin's SoCylinder).
struct Cylinder
{
    float radius = 0.0f;
    float height = 0.0f;
};

using PrimitiveShape = std::variant<Box, Sphere, Cylinder>;

/// A shape and where it sits in the frame of the node or object that owns it.
struct PlacedPrimitive
{
    PrimitiveShape shape;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// Resolution of tessellated round shapes.
struct TessellationOptions
{
    /// Segments around the axis (cylinder) or around y (sphere); at least 3. A multiple of 4
    /// puts vertices on the ±x and ±z extremes, so the mesh's box equals the exact one.
    int slices = 32;
    /// Segments from pole to pole of a sphere; at least 2. Even: a ring on the equator.
    int stacks = 16;
};

/// Places primitives the way Simox does: each `<Transform>` is relative to the previous
/// primitive's frame, so primitive k sits at local[0] * local[1] * ... * local[k].
SIMOX_CORE_EXPORT std::vector<PlacedPrimitive>
placePrimitives(const std::vector<PrimitiveShape>& shapes,
                const std::vector<Eigen::Isometry3d>& localTransforms);

/// Throws simox::Exception unless every dimension is finite and positive.
SIMOX_CORE_EXPORT void validate(const PrimitiveShape& shape);

/// Triangles of the shape in its own frame. Box: 8 vertices, 12 triangles. Sphere: a UV sphere
/// with 2 + (stacks-1)·slices vertices and 2·slices·(stacks-1) triangles. Cylinder:
/// 2·slices + 2 vertices and 4·slices triangles. All vertices lie on the exact surface.
SIMOX_CORE_EXPORT TriMesh tessellate(const PrimitiveShape& shape,
                                     const TessellationOptions& options = {});
SIMOX_CORE_EXPORT TriMesh tessellate(const PlacedPrimitive& primitive,
                                     const TessellationOptions& options = {});
/// All primitives merged into one mesh.
SIMOX_CORE_EXPORT TriMesh tessellate(const std::vector<PlacedPrimitive>& primitives,
                                     const TessellationOptions& options = {});

/// The exact axis-aligned box of the placed shape (not of its tessellation).
SIMOX_CORE_EXPORT AxisAlignedBox exactBounds(const PlacedPrimitive& primitive);

/// The shape's volume in mm³.
SIMOX_CORE_EXPORT double volume(const PrimitiveShape& shape);

} // namespace simox::geometry
