#pragma once
// Meshes shared by the geometry tests.

#include <simox/geometry/primitives.hpp>
#include <simox/geometry/tri_mesh.hpp>

namespace simox::test
{

/// Every triangle with three vertices of its own, as an STL file stores a mesh.
inline geometry::TriMesh triangleSoup(const geometry::TriMesh& mesh)
{
    geometry::TriMesh soup;
    for (const auto& t : mesh.triangles)
    {
        const auto first = static_cast<std::uint32_t>(soup.vertices.size());
        for (std::uint32_t i : t)
            soup.vertices.push_back(mesh.vertices[i]);
        soup.triangles.push_back({first, first + 1, first + 2});
    }
    return soup;
}

/// A 2 x 2 x 2 cube as 12 separate triangles (36 vertices).
inline geometry::TriMesh triangleSoupCube()
{
    return triangleSoup(geometry::tessellate(geometry::Box{2, 2, 2}));
}

} // namespace simox::test
