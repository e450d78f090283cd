#include <simox/geometry/mesh_operations.hpp>
#include <simox/geometry/primitives.hpp>

#include <simox/core/exception.hpp>

#include <cmath>

namespace simox::geometry
{
namespace
{

template <class... Ts>
struct Overloaded : Ts...
{
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

void requirePositive(float value, const char* shape, const char* dimension)
{
    if (!std::isfinite(value) || value <= 0.0f)
        throw simox::Exception(std::string("primitive ") + shape + ": " +
                                                  dimension + " must be finite and positive, got " +
                                                  std::to_string(value));
}

void checkResolution(const TessellationOptions& options)
{
    if (options.slices < 3 || options.stacks < 2)
        throw simox::Exception(
            "tessellation: expected slices >= 3 and stacks >= 2, got slices " +
            std::to_string(options.slices) + ", stacks " + std::to_string(options.stacks));
}

// cos/sin of k·2π/n, exact at the quarter turns so extremes land on the true bounds.
std::pair<double, double> unitCircle(int k, int n)
{
    if ((4 * k) % n == 0)
    {
        switch ((4 * k / n) % 4)
        {
        case 0: return {1.0, 0.0};
        case 1: return {0.0, 1.0};
        case 2: return {-1.0, 0.0};
        default: return {0.0, -1.0};
        }
    }
    const double angle = 2.0 * M_PI * k / n;
    return {std::cos(angle), std::sin(angle)};
}

TriMesh tessellateBox(const Box& box)
{
    AxisAlignedBox aabb;
    aabb.min = Eigen::Vector3f(-box.width / 2, -box.height / 2, -box.depth / 2);
    aabb.max = -aabb.min;
    return aabb.toMesh();
}

TriMesh tessellateSphere(const Sphere& sphere, const TessellationOptions& options)
{
    const int slices = options.slices, stacks = options.stacks;
    const double r = sphere.radius;
    TriMesh mesh;
    mesh.vertices.emplace_back(0.0f, sphere.radius, 0.0f); // north pole, +y
    for (int i = 1; i < stacks; ++i)
    {
        // Polar angle from +y; exact zero on the equator for even stacks.
        const auto [cy, sy] = unitCircle(i, 2 * stacks);
        for (int j = 0; j < slices; ++j)
        {
            const auto [cx, sz] = unitCircle(j, slices);
            mesh.vertices.emplace_back(static_cast<float>(r * sy * cx), static_cast<float>(r * cy),
                                       static_cast<float>(-r * sy * sz));
        }
    }
    mesh.vertices.emplace_back(0.0f, -sphere.radius, 0.0f); // south pole
    const auto ring = [slices](int i, int j) {
        return static_cast<std::uint32_t>(1 + (i - 1) * slices + (j % slices));
    };
    const auto south = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
    for (int j = 0; j < slices; ++j)
        mesh.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < slices; ++j)
        {
            mesh.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            mesh.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    for (int j = 0; j < slices; ++j)
        mesh.triangles.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    computeFaceNormals(mesh);
    return mesh;
}

TriMesh tessellateCylinder(const Cylinder& cylinder, const TessellationOptions& options)
{
    const int slices = options.slices;
    const float h = cylinder.height / 2;
    TriMesh mesh;
    // Vertex 2j on the top rim, 2j+1 on the bottom rim; then the two cap centres.
    for (int j = 0; j < slices; ++j)
    {
        const auto [cx, sz] = unitCircle(j, slices);
        const auto x = static_cast<float>(cylinder.radius * cx);
        const auto z = static_cast<float>(-cylinder.radius * sz);
        mesh.vertices.emplace_back(x, h, z);
        mesh.vertices.emplace_back(x, -h, z);
    }
    const auto top = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.emplace_back(0.0f, h, 0.0f);
    mesh.vertices.emplace_back(0.0f, -h, 0.0f);
    const std::uint32_t bottom = top + 1;
    for (int j = 0; j < slices; ++j)
    {
        const auto t0 = static_cast<std::uint32_t>(2 * j);
        const auto b0 = t0 + 1;
        const auto t1 = static_cast<std::uint32_t>(2 * ((j + 1) % slices));
        const auto b1 = t1 + 1;
        mesh.triangles.push_back({t0, b0, b1});
        mesh.triangles.push_back({t0, b1, t1});
        mesh.triangles.push_back({top, t0, t1});
        mesh.triangles.push_back({bottom, b1, b0});
    }
    computeFaceNormals(mesh);
    return mesh;
}

} // namespace

std::vector<PlacedPrimitive> placePrimitives(const std::vector<PrimitiveShape>& shapes,
                                             const std::vector<Eigen::Isometry3d>& localTransforms)
{
    if (shapes.size() != localTransforms.size())
        throw simox::Exception(
            "placePrimitives: expected one transform per shape (" + std::to_string(shapes.size()) +
            "), got " + std::to_string(localTransforms.size()));
    std::vector<PlacedPrimitive> out;
    Eigen::Isometry3d accumulated = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < shapes.size(); ++i)
    {
        accumulated = accumulated * localTransforms[i];
        out.push_back({shapes[i], accumulated});
    }
    return out;
}

void validate(const PrimitiveShape& shape)
{
    std::visit(Overloaded{[](const Box& b) {
                              requirePositive(b.width, "Box", "width");
                              requirePositive(b.height, "Box", "height");
                              requirePositive(b.depth, "Box", "depth");
                          },
                          [](const Sphere& s) { requirePositive(s.radius, "Sphere", "radius"); },
                          [](const Cylinder& c) {
                              requirePositive(c.radius, "Cylinder", "radius");
                              requirePositive(c.height, "Cylinder", "height");
                          }},
               shape);
}

TriMesh tessellate(const PrimitiveShape& shape, const TessellationOptions& options)
{
    validate(shape);
    checkResolution(options);
    return std::visit(
        Overloaded{[](const Box& b) { return tessellateBox(b); },
                   [&](const Sphere& s) { return tessellateSphere(s, options); },
                   [&](const Cylinder& c) { return tessellateCylinder(c, options); }},
        shape);
}

TriMesh tessellate(const PlacedPrimitive& primitive, const TessellationOptions& options)
{
    TriMesh mesh = tessellate(primitive.shape, options);
    transformInPlace(mesh, primitive.pose.cast<float>());
    return mesh;
}

TriMesh tessellate(const std::vector<PlacedPrimitive>& primitives,
                   const TessellationOptions& options)
{
    TriMesh mesh;
    for (const PlacedPrimitive& p : primitives)
        append(mesh, tessellate(p, options));
    return mesh;
}

AxisAlignedBox exactBounds(const PlacedPrimitive& primitive)
{
    validate(primitive.shape);
    const Eigen::Matrix3d rotation = primitive.pose.linear();
    const Eigen::Vector3d center = primitive.pose.translation();
    Eigen::Vector3d half = std::visit(
        Overloaded{[&](const Box& b) -> Eigen::Vector3d {
                       const Eigen::Vector3d h(b.width / 2.0, b.height / 2.0, b.depth / 2.0);
                       return rotation.cwiseAbs() * h;
                   },
                   [](const Sphere& s) -> Eigen::Vector3d {
                       return Eigen::Vector3d::Constant(s.radius);
                   },
                   [&](const Cylinder& c) -> Eigen::Vector3d {
                       // Axis a: the caps' discs reach r·sqrt(1 - a_i²) beyond the axis ends.
                       const Eigen::Vector3d axis = rotation.col(1);
                       Eigen::Vector3d h;
                       for (int i = 0; i < 3; ++i)
                           h[i] = c.height / 2.0 * std::abs(axis[i]) +
                                  c.radius * std::sqrt(std::max(0.0, 1.0 - axis[i] * axis[i]));
                       return h;
                   }},
        primitive.shape);
    AxisAlignedBox box;
    box.min = (center - half).cast<float>();
    box.max = (center + half).cast<float>();
    return box;
}

double volume(const PrimitiveShape& shape)
{
    return std::visit(
        Overloaded{[](const Box& b) { return double(b.width) * b.height * b.depth; },
                   [](const Sphere& s) { return 4.0 / 3.0 * M_PI * std::pow(double(s.radius), 3); },
                   [](const Cylinder& c) {
                       return M_PI * double(c.radius) * c.radius * c.height;
                   }},
        shape);
}

} // namespace simox::geometry
