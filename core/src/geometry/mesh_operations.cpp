#include <simox/geometry/mesh_operations.hpp>

#include <simox/core/exception.hpp>

#include <cmath>
#include <cstring>
#include <unordered_map>

namespace simox::geometry
{

TriMesh transformed(const TriMesh& mesh, const Eigen::Isometry3f& pose)
{
    TriMesh out = mesh;
    transformInPlace(out, pose);
    return out;
}

void transformInPlace(TriMesh& mesh, const Eigen::Isometry3f& pose)
{
    for (Eigen::Vector3f& v : mesh.vertices)
        v = pose * v;
    const Eigen::Matrix3f rotation = pose.linear();
    for (Eigen::Vector3f& n : mesh.normals)
        n = rotation * n;
}

void scaleInPlace(TriMesh& mesh, float factor)
{
    for (Eigen::Vector3f& v : mesh.vertices)
        v *= factor;
    if (factor < 0.0f)
        for (Eigen::Vector3f& n : mesh.normals)
            n = -n;
}

void append(TriMesh& target, const TriMesh& other)
{
    if (other.triangles.empty() && other.vertices.empty())
        return;
    if (target.triangles.empty() && target.vertices.empty())
    {
        target = other;
        return;
    }
    const auto vertexOffset = static_cast<std::uint32_t>(target.vertices.size());
    const std::size_t targetTriangles = target.triangles.size();

    // Keep per-triangle arrays either complete or empty.
    const bool withNormals = !target.normals.empty() || !other.normals.empty();
    if (withNormals && target.normals.size() != targetTriangles)
        computeFaceNormals(target);
    const bool withMaterials = !target.triangleMaterial.empty() ||
                               !other.triangleMaterial.empty() || !other.materials.empty();
    if (withMaterials && target.triangleMaterial.empty())
    {
        if (target.materials.empty())
            target.materials.emplace_back();
        target.triangleMaterial.assign(targetTriangles, 0);
    }
    const auto materialOffset = static_cast<std::uint32_t>(target.materials.size());

    target.vertices.insert(target.vertices.end(), other.vertices.begin(), other.vertices.end());
    for (const TriMesh::Triangle& t : other.triangles)
        target.triangles.push_back({t[0] + vertexOffset, t[1] + vertexOffset, t[2] + vertexOffset});

    if (withNormals)
    {
        if (other.normals.size() == other.triangles.size())
            target.normals.insert(target.normals.end(), other.normals.begin(), other.normals.end());
        else
        {
            TriMesh copy = other;
            computeFaceNormals(copy);
            target.normals.insert(target.normals.end(), copy.normals.begin(), copy.normals.end());
        }
    }
    if (withMaterials)
    {
        if (other.materials.empty())
        {
            target.materials.emplace_back();
            target.triangleMaterial.insert(target.triangleMaterial.end(), other.triangles.size(),
                                           materialOffset);
        }
        else
        {
            target.materials.insert(target.materials.end(), other.materials.begin(),
                                    other.materials.end());
            if (other.triangleMaterial.empty())
                target.triangleMaterial.insert(target.triangleMaterial.end(),
                                               other.triangles.size(), materialOffset);
            else
                for (std::uint32_t m : other.triangleMaterial)
                    target.triangleMaterial.push_back(m + materialOffset);
        }
    }
}

TriMesh merged(const TriMesh& a, const TriMesh& b)
{
    TriMesh out = a;
    append(out, b);
    return out;
}

namespace
{

struct BitKey
{
    std::uint32_t x, y, z;
    bool operator==(const BitKey& o) const { return x == o.x && y == o.y && z == o.z; }
};

struct BitKeyHash
{
    std::size_t operator()(const BitKey& k) const
    {
        std::size_t h = k.x;
        h = h * 0x9E3779B97F4A7C15ull ^ k.y;
        h = h * 0x9E3779B97F4A7C15ull ^ k.z;
        return h ^ (h >> 29);
    }
};

std::uint32_t bitsOf(float value)
{
    if (value == 0.0f)
        value = 0.0f; // -0 and +0 are the same point
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

/// Maps each vertex to its representative; returns the new vertex list.
std::vector<Eigen::Vector3f> exactWeld(const std::vector<Eigen::Vector3f>& vertices,
                                       std::vector<std::uint32_t>& remap)
{
    std::unordered_map<BitKey, std::uint32_t, BitKeyHash> index;
    index.reserve(vertices.size());
    std::vector<Eigen::Vector3f> out;
    out.reserve(vertices.size());
    remap.resize(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
        const Eigen::Vector3f& v = vertices[i];
        const BitKey key{bitsOf(v.x()), bitsOf(v.y()), bitsOf(v.z())};
        auto [it, inserted] = index.emplace(key, static_cast<std::uint32_t>(out.size()));
        if (inserted)
            out.push_back(v);
        remap[i] = it->second;
    }
    return out;
}

std::vector<Eigen::Vector3f> toleranceWeld(const std::vector<Eigen::Vector3f>& vertices,
                                           float tolerance, std::vector<std::uint32_t>& remap)
{
    // Grid of cell size `tolerance`: a vertex's partner lies in one of the 27 neighbour cells.
    struct CellHash
    {
        std::size_t operator()(const Eigen::Vector3i& c) const
        {
            return (static_cast<std::size_t>(c.x()) * 73856093u) ^
                   (static_cast<std::size_t>(c.y()) * 19349663u) ^
                   (static_cast<std::size_t>(c.z()) * 83492791u);
        }
    };
    struct CellEqual
    {
        bool operator()(const Eigen::Vector3i& a, const Eigen::Vector3i& b) const { return a == b; }
    };
    std::unordered_map<Eigen::Vector3i, std::vector<std::uint32_t>, CellHash, CellEqual> grid;
    std::vector<Eigen::Vector3f> out;
    remap.resize(vertices.size());
    const float squared = tolerance * tolerance;
    for (std::size_t i = 0; i < vertices.size(); ++i)
    {
        const Eigen::Vector3f& v = vertices[i];
        const Eigen::Vector3i cell = (v / tolerance).array().floor().cast<int>();
        std::int64_t found = -1;
        for (int dx = -1; dx <= 1 && found < 0; ++dx)
            for (int dy = -1; dy <= 1 && found < 0; ++dy)
                for (int dz = -1; dz <= 1 && found < 0; ++dz)
                {
                    auto it = grid.find(cell + Eigen::Vector3i(dx, dy, dz));
                    if (it == grid.end())
                        continue;
                    for (std::uint32_t candidate : it->second)
                        if ((out[candidate] - v).squaredNorm() <= squared)
                        {
                            found = candidate;
                            break;
                        }
                }
        if (found < 0)
        {
            found = static_cast<std::int64_t>(out.size());
            out.push_back(v);
            grid[cell].push_back(static_cast<std::uint32_t>(found));
        }
        remap[i] = static_cast<std::uint32_t>(found);
    }
    return out;
}

} // namespace

std::size_t weldVertices(TriMesh& mesh, float tolerance)
{
    const std::size_t before = mesh.vertices.size();
    std::vector<std::uint32_t> remap;
    std::vector<Eigen::Vector3f> welded = tolerance > 0.0f
                                              ? toleranceWeld(mesh.vertices, tolerance, remap)
                                              : exactWeld(mesh.vertices, remap);

    const bool withNormals = mesh.normals.size() == mesh.triangles.size();
    const bool withMaterials = mesh.triangleMaterial.size() == mesh.triangles.size();
    std::vector<TriMesh::Triangle> triangles;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::uint32_t> materials;
    triangles.reserve(mesh.triangles.size());
    std::vector<std::uint32_t> used(welded.size(), 0);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    {
        const TriMesh::Triangle& t = mesh.triangles[i];
        const TriMesh::Triangle w{remap[t[0]], remap[t[1]], remap[t[2]]};
        triangles.push_back(w);
        used[w[0]] = used[w[1]] = used[w[2]] = 1;
        if (withNormals)
            normals.push_back(mesh.normals[i]);
        if (withMaterials)
            materials.push_back(mesh.triangleMaterial[i]);
    }

    // Drop unused vertices and compact the indices.
    std::vector<std::uint32_t> compact(welded.size(), 0);
    std::vector<Eigen::Vector3f> vertices;
    vertices.reserve(welded.size());
    for (std::size_t i = 0; i < welded.size(); ++i)
        if (used[i])
        {
            compact[i] = static_cast<std::uint32_t>(vertices.size());
            vertices.push_back(welded[i]);
        }
    for (TriMesh::Triangle& t : triangles)
        t = {compact[t[0]], compact[t[1]], compact[t[2]]};

    mesh.vertices = std::move(vertices);
    mesh.triangles = std::move(triangles);
    if (withNormals)
        mesh.normals = std::move(normals);
    if (withMaterials)
        mesh.triangleMaterial = std::move(materials);
    return before - mesh.vertices.size();
}

void computeFaceNormals(TriMesh& mesh)
{
    mesh.normals.resize(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    {
        const TriMesh::Triangle& t = mesh.triangles[i];
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
        const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
        const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
        const Eigen::Vector3d n = (b - a).cross(c - a);
        const double length = n.norm();
        mesh.normals[i] = length > 0.0 ? Eigen::Vector3f((n / length).cast<float>())
                                       : Eigen::Vector3f::Zero();
    }
}

void validate(const TriMesh& mesh, const std::string& source)
{
    const std::string prefix = source.empty() ? std::string("mesh: ") : source + ": ";
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
        if (!mesh.vertices[i].allFinite())
            throw simox::Exception(
                prefix + "vertex " + std::to_string(i) + " is not finite");
    const std::size_t n = mesh.vertices.size();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        for (std::uint32_t index : mesh.triangles[i])
            if (index >= n)
                throw simox::Exception(
                    prefix + "triangle " + std::to_string(i) + " uses vertex index " +
                    std::to_string(index) + ", expected less than " + std::to_string(n));
    if (!mesh.normals.empty() && mesh.normals.size() != mesh.triangles.size())
        throw simox::Exception(
            prefix + "expected 0 or " + std::to_string(mesh.triangles.size()) + " normals, got " +
            std::to_string(mesh.normals.size()));
    if (!mesh.triangleMaterial.empty())
    {
        if (mesh.triangleMaterial.size() != mesh.triangles.size())
            throw simox::Exception(
                prefix + "expected 0 or " + std::to_string(mesh.triangles.size()) +
                " triangle materials, got " + std::to_string(mesh.triangleMaterial.size()));
        for (std::size_t i = 0; i < mesh.triangleMaterial.size(); ++i)
            if (mesh.triangleMaterial[i] >= mesh.materials.size())
                throw simox::Exception(
                    prefix + "triangle " + std::to_string(i) + " uses material " +
                    std::to_string(mesh.triangleMaterial[i]) + ", expected less than " +
                    std::to_string(mesh.materials.size()));
    }
}

double surfaceArea(const TriMesh& mesh)
{
    double area = 0.0;
    for (const TriMesh::Triangle& t : mesh.triangles)
    {
        const Eigen::Vector3d a = mesh.vertices[t[0]].cast<double>();
        const Eigen::Vector3d b = mesh.vertices[t[1]].cast<double>();
        const Eigen::Vector3d c = mesh.vertices[t[2]].cast<double>();
        area += 0.5 * (b - a).cross(c - a).norm();
    }
    return area;
}

} // namespace simox::geometry
