#include <array>
#include <simox/collision/brute_force.hpp>
#include <simox/collision/triangle_tests.hpp>
#include <vector>

namespace simox::collision
{

namespace
{

std::vector<std::array<Eigen::Vector3d, 3>> worldTriangles(const geometry::TriMesh& mesh,
                                                           const Eigen::Isometry3d& pose)
{
    std::vector<std::array<Eigen::Vector3d, 3>> result;
    result.reserve(mesh.triangles.size());
    for (const geometry::TriMesh::Triangle& t : mesh.triangles)
        result.push_back({pose * mesh.vertices.at(t[0]).cast<double>(),
                          pose * mesh.vertices.at(t[1]).cast<double>(),
                          pose * mesh.vertices.at(t[2]).cast<double>()});
    return result;
}

} // namespace

bool bruteForceCollide(const geometry::TriMesh& a, const Eigen::Isometry3d& poseA,
                       const geometry::TriMesh& b, const Eigen::Isometry3d& poseB)
{
    const auto ta = worldTriangles(a, poseA);
    const auto tb = worldTriangles(b, poseB);
    for (const auto& x : ta)
        for (const auto& y : tb)
            if (trianglesIntersect(x.data(), y.data()))
                return true;
    return false;
}

DistanceResult bruteForceDistance(const geometry::TriMesh& a, const Eigen::Isometry3d& poseA,
                                  const geometry::TriMesh& b, const Eigen::Isometry3d& poseB)
{
    const auto ta = worldTriangles(a, poseA);
    const auto tb = worldTriangles(b, poseB);
    DistanceResult result;
    Eigen::Vector3d onA, onB;
    for (const auto& x : ta)
        for (const auto& y : tb)
        {
            const double d = triangleDistance(x.data(), y.data(), onA, onB);
            if (d < result.distance)
            {
                result.distance = d;
                result.pointOnA = onA;
                result.pointOnB = onB;
            }
        }
    return result;
}

} // namespace simox::collision
