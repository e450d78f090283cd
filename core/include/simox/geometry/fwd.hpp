#pragma once
// Forward declarations of the geometry module, so headers that only pass these around need
// not include their definitions.

namespace simox::geometry
{
struct Color;
struct Material;
struct TriMesh;
struct AxisAlignedBox;
struct OrientedBox;
struct ConvexHull;
struct Box;
struct Sphere;
struct Cylinder;
struct PlacedPrimitive;
struct TessellationOptions;
struct MeshFileHeader;
struct MeshLoadOptions;
struct MeshLoadResult;
class MeshLoader;
class MeshLoaderSet;
struct GeometryFile;
struct GeometrySource;
struct Geometry;
} // namespace simox::geometry
