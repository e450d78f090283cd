#include <simox/grasping/outward_normals.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <unordered_map>

namespace simox::grasping
{

std::vector<Eigen::Vector3d> outwardFaceNormals(const geometry::TriMesh& mesh)
{
    const std::size_t faces = mesh.triangles.size();
    // Edge (low, high vertex) -> the faces using it, with whether they run low -> high.
    struct Use
    {
        std::size_t face;
        bool forward;
    };
    std::unordered_map<std::uint64_t, std::vector<Use>> edges;
    edges.reserve(3 * faces);
    for (std::size_t f = 0; f < faces; ++f)
        for (int k = 0; k < 3; ++k)
        {
            const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
            const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
            edges[key].push_back({f, a < b});
        }
    std::vector<int> flip(faces, -1); // -1: not reached yet
    std::vector<std::size_t> stack, part;
    for (std::size_t seed = 0; seed < faces; ++seed)
    {
        if (flip[seed] >= 0)
            continue;
        flip[seed] = 0;
        stack.assign(1, seed);
        part.clear();
        while (!stack.empty())
        {
            const std::size_t f = stack.back();
            stack.pop_back();
            part.push_back(f);
            for (int k = 0; k < 3; ++k)
            {
                const std::uint32_t a = mesh.triangles[f][k], b = mesh.triangles[f][(k + 1) % 3];
                const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
                const std::vector<Use>& uses = edges[key];
                if (uses.size() != 2)
                    continue; // a border or non-manifold edge says nothing about orientation
                const Use& self = uses[0].face == f ? uses[0] : uses[1];
                const Use& other = uses[0].face == f ? uses[1] : uses[0];
                if (flip[other.face] >= 0)
                    continue;
                // Consistent neighbours run the shared edge in opposite directions.
                const bool sameDirection = self.forward == other.forward;
                flip[other.face] = flip[f] ^ (sameDirection ? 1 : 0);
                stack.push_back(other.face);
            }
        }
        // The part's enclosed volume (divergence theorem) decides its sign.
        double volume = 0.0;
        for (std::size_t f : part)
        {
            const geometry::TriMesh::Triangle& t = mesh.triangles[f];
            const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
            const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
            const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
            volume += (flip[f] ? -1.0 : 1.0) * a.dot(b.cross(c));
        }
        if (volume < 0.0)
            for (std::size_t f : part)
                flip[f] ^= 1;
    }
    std::vector<Eigen::Vector3d> normals(faces, Eigen::Vector3d::Zero());
    for (std::size_t f = 0; f < faces; ++f)
    {
        const geometry::TriMesh::Triangle& t = mesh.triangles[f];
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
        const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
        const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
        const Eigen::Vector3d n = (b - a).cross(c - a);
        if (n.norm() > 0.0)
            normals[f] = (flip[f] ? -1.0 : 1.0) * n.normalized();
    }
    return normals;
}

} // namespace simox::grasping
