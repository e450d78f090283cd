#pragma once

#include <simox/core/export.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace simox::geometry
{

/// An RGBA colour with components in [0, 1].
struct Color
{
    float r = 0.8f, g = 0.8f, b = 0.8f, a = 1.0f;
};

/// A material as viewers need it; meshes without one are drawn with the default.
struct Material
{
    Color diffuse;
    Color ambient{0.2f, 0.2f, 0.2f, 1.0f};
    Color specular{0.0f, 0.0f, 0.0f, 1.0f};
    float shininess = 0.2f;
    float transparency = 0.0f;
};

/// A triangle mesh in millimetres, in the frame of the object or node that owns it.
///
/// Triangles index into `vertices` counter-clockwise seen from outside. `normals` is either
/// empty or holds one unit normal per triangle. `triangleMaterial` is either empty (every
/// triangle uses materials[0] or the default) or holds one index into `materials` per triangle.
struct SIMOX_CORE_EXPORT TriMesh
{
    using Triangle = std::array<std::uint32_t, 3>;

    std::vector<Eigen::Vector3f> vertices;
    std::vector<Triangle> triangles;
    std::vector<Eigen::Vector3f> normals;
    std::vector<Material> materials;
    std::vector<std::uint32_t> triangleMaterial;

    std::size_t numberOfTriangles() const { return triangles.size(); }
    std::size_t numberOfVertices() const { return vertices.size(); }
    bool empty() const { return triangles.empty(); }
};

} // namespace simox::geometry
