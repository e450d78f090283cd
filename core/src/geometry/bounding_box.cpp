#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/convex_hull.hpp>

#include <simox/core/exception.hpp>

#include <Eigen/Eigenvalues>

namespace simox::geometry
{

void AxisAlignedBox::extend(const Eigen::Vector3f& point)
{
    min = min.cwiseMin(point);
    max = max.cwiseMax(point);
}

void AxisAlignedBox::extend(const AxisAlignedBox& other)
{
    if (other.empty())
        return;
    extend(other.min);
    extend(other.max);
}

Eigen::Vector3f AxisAlignedBox::extents() const
{
    return empty() ? Eigen::Vector3f::Zero() : Eigen::Vector3f(max - min);
}

bool AxisAlignedBox::contains(const Eigen::Vector3f& point, float tolerance) const
{
    return (point.array() >= min.array() - tolerance).all() &&
           (point.array() <= max.array() + tolerance).all();
}

std::array<Eigen::Vector3f, 8> AxisAlignedBox::corners() const
{
    std::array<Eigen::Vector3f, 8> out;
    for (int i = 0; i < 8; ++i)
        out[static_cast<std::size_t>(i)] = Eigen::Vector3f(
            (i & 1) ? max.x() : min.x(), (i & 2) ? max.y() : min.y(), (i & 4) ? max.z() : min.z());
    return out;
}

AxisAlignedBox AxisAlignedBox::transformed(const Eigen::Isometry3f& pose) const
{
    AxisAlignedBox out;
    if (empty())
        return out;
    for (const Eigen::Vector3f& c : corners())
        out.extend(pose * c);
    return out;
}

TriMesh AxisAlignedBox::toMesh() const
{
    TriMesh mesh;
    if (empty())
        return mesh;
    const std::array<Eigen::Vector3f, 8> c = corners();
    mesh.vertices.assign(c.begin(), c.end());
    // Corner i has bit 0 = x, bit 1 = y, bit 2 = z; two outward CCW triangles per face.
    mesh.triangles = {{0, 2, 3}, {0, 3, 1},  // -z
                      {4, 5, 7}, {4, 7, 6},  // +z
                      {0, 1, 5}, {0, 5, 4},  // -y
                      {2, 6, 7}, {2, 7, 3},  // +y
                      {0, 4, 6}, {0, 6, 2},  // -x
                      {1, 3, 7}, {1, 7, 5}}; // +x
    mesh.normals = {{0, 0, -1}, {0, 0, -1}, {0, 0, 1},  {0, 0, 1},  {0, -1, 0}, {0, -1, 0},
                    {0, 1, 0},  {0, 1, 0},  {-1, 0, 0}, {-1, 0, 0}, {1, 0, 0},  {1, 0, 0}};
    return mesh;
}

bool OrientedBox::contains(const Eigen::Vector3f& point, float tolerance) const
{
    const Eigen::Vector3f local = axes.transpose() * (point - center);
    return (local.cwiseAbs().array() <= halfExtents.array() + tolerance).all();
}

std::array<Eigen::Vector3f, 8> OrientedBox::corners() const
{
    std::array<Eigen::Vector3f, 8> out;
    for (int i = 0; i < 8; ++i)
    {
        const Eigen::Vector3f sign((i & 1) ? 1.0f : -1.0f, (i & 2) ? 1.0f : -1.0f,
                                   (i & 4) ? 1.0f : -1.0f);
        out[static_cast<std::size_t>(i)] = center + axes * sign.cwiseProduct(halfExtents);
    }
    return out;
}

AxisAlignedBox computeAABB(const TriMesh& mesh)
{
    AxisAlignedBox box;
    // Only referenced vertices count: loaders may keep unused ones.
    for (const TriMesh::Triangle& t : mesh.triangles)
        for (std::uint32_t i : t)
            box.extend(mesh.vertices[i]);
    return box;
}

AxisAlignedBox computeAABB(const std::vector<Eigen::Vector3f>& points)
{
    AxisAlignedBox box;
    for (const Eigen::Vector3f& p : points)
        box.extend(p);
    return box;
}

namespace
{

OrientedBox fitAlongAxes(const std::vector<Eigen::Vector3f>& points, Eigen::Matrix3f axes)
{
    if (axes.determinant() < 0.0f)
        axes.col(2) = -axes.col(2);
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
    for (const Eigen::Vector3f& p : points)
    {
        const Eigen::Vector3f local = axes.transpose() * p;
        lo = lo.cwiseMin(local);
        hi = hi.cwiseMax(local);
    }
    OrientedBox box;
    box.axes = axes;
    box.center = axes * (0.5f * (lo + hi));
    box.halfExtents = 0.5f * (hi - lo);
    return box;
}

} // namespace

OrientedBox computeOBB(const std::vector<Eigen::Vector3f>& points)
{
    if (points.empty())
        return OrientedBox{};
    std::vector<Eigen::Vector3f> support = points;
    try
    {
        // The hull's vertices weight the shape by its outline, not by how densely it is meshed.
        support = computeConvexHull(points).mesh.vertices;
    }
    catch (const simox::Exception&)
    {
        // Flat or tiny point sets: principal axes of the points themselves.
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3f& p : support)
        mean += p.cast<double>();
    mean /= static_cast<double>(support.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3f& p : support)
    {
        const Eigen::Vector3d d = p.cast<double>() - mean;
        covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const OrientedBox principal = fitAlongAxes(points, solver.eigenvectors().cast<float>());
    const OrientedBox aligned = fitAlongAxes(points, Eigen::Matrix3f::Identity());
    return principal.volume() < aligned.volume() ? principal : aligned;
}

OrientedBox computeOBB(const TriMesh& mesh)
{
    return computeOBB(mesh.vertices);
}

} // namespace simox::geometry
