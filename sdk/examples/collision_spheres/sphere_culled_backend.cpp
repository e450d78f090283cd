// A collision backend wrapping exact triangle-triangle tests: every pair of triangles is a
// candidate, and a bounding sphere per triangle (and per mesh) discards the pairs that are
// clearly apart. Quadratic, so only for small meshes, but its answers are exact: a reference for
// faster backends.
#include "triangle_queries.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <simox/collision/collision_backend.hpp>
#include <simox/plugin/plugin_descriptor.hpp>
#include <vector>

namespace
{

using namespace simox::collision;
using spheres_example::Triangle;

struct Sphere
{
    Eigen::Vector3d center;
    double radius;
};

Sphere boundingSphere(const std::vector<Eigen::Vector3d>& points)
{
    Eigen::Vector3d lower = points.front(), upper = points.front();
    for (const auto& p : points)
    {
        lower = lower.cwiseMin(p);
        upper = upper.cwiseMax(p);
    }
    const Eigen::Vector3d center = 0.5 * (lower + upper);
    double radius = 0;
    for (const auto& p : points)
        radius = std::max(radius, (p - center).norm());
    return {center, radius};
}

class SphereCulledModel final : public CollisionModel
{
  public:
    explicit SphereCulledModel(const simox::geometry::TriMesh& mesh)
    {
        for (const auto& indices : mesh.triangles)
        {
            Triangle triangle;
            for (int i = 0; i < 3; ++i)
                triangle[i] = mesh.vertices.at(indices[i]).cast<double>();
            triangles.push_back(triangle);
            triangleSpheres.push_back(boundingSphere({triangle.begin(), triangle.end()}));
        }
        std::vector<Eigen::Vector3d> points;
        for (const auto& vertex : mesh.vertices)
            points.push_back(vertex.cast<double>());
        meshSphere =
            points.empty() ? Sphere{Eigen::Vector3d::Zero(), -1.0} : boundingSphere(points);
    }

    /// The triangles and their spheres moved to `pose`.
    void placed(const Eigen::Isometry3d& pose, std::vector<Triangle>& outTriangles,
                std::vector<Sphere>& outSpheres) const
    {
        outTriangles.clear();
        outSpheres.clear();
        for (std::size_t i = 0; i < triangles.size(); ++i)
        {
            outTriangles.push_back(
                {pose * triangles[i][0], pose * triangles[i][1], pose * triangles[i][2]});
            outSpheres.push_back({pose * triangleSpheres[i].center, triangleSpheres[i].radius});
        }
    }

    std::vector<Triangle> triangles;
    std::vector<Sphere> triangleSpheres;
    Sphere meshSphere;
};

const SphereCulledModel& own(const CollisionModel& model)
{
    const auto* ours = dynamic_cast<const SphereCulledModel*>(&model);
    if (ours == nullptr)
        throw std::invalid_argument("the model was made by another collision backend");
    return *ours;
}

/// Lower bound of the distance between two spheres' contents.
double gap(const Sphere& a, const Sphere& b)
{
    return (a.center - b.center).norm() - a.radius - b.radius;
}

class SphereCulledBackend final : public CollisionBackend
{
  public:
    std::string name() const override { return "spheres"; }

  protected:
    std::shared_ptr<const CollisionModel>
    doCreateModel(const simox::geometry::TriMesh& mesh) const override
    {
        return std::make_shared<SphereCulledModel>(mesh);
    }

    CollisionResult doCollide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const CollisionRequest& request) const override
    {
        CollisionResult result;
        const SphereCulledModel& modelA = own(a);
        const SphereCulledModel& modelB = own(b);
        if (modelA.triangles.empty() || modelB.triangles.empty() ||
            gap({poseA * modelA.meshSphere.center, modelA.meshSphere.radius},
                {poseB * modelB.meshSphere.center, modelB.meshSphere.radius}) > 0)
            return result;
        std::vector<Triangle> trianglesA, trianglesB;
        std::vector<Sphere> spheresA, spheresB;
        modelA.placed(poseA, trianglesA, spheresA);
        modelB.placed(poseB, trianglesB, spheresB);
        const Eigen::Vector3d centerB = poseB * modelB.meshSphere.center;
        const std::size_t wanted = std::max<std::size_t>(1, request.maxContacts);
        for (std::size_t i = 0; i < trianglesA.size(); ++i)
            for (std::size_t j = 0; j < trianglesB.size(); ++j)
            {
                Eigen::Vector3d point;
                if (gap(spheresA[i], spheresB[j]) > 0 ||
                    !spheres_example::trianglesIntersect(trianglesA[i], trianglesB[j], point))
                    continue;
                result.collision = true;
                if (request.computeContacts)
                {
                    // The face normal of A's triangle, turned towards B; depth is not computed.
                    Eigen::Vector3d normal = (trianglesA[i][1] - trianglesA[i][0])
                                                 .cross(trianglesA[i][2] - trianglesA[i][0])
                                                 .normalized();
                    if (normal.dot(centerB - point) < 0)
                        normal = -normal;
                    result.contacts.push_back({point, normal, 0.0});
                }
                if (!request.computeContacts || result.contacts.size() >= wanted)
                    return result;
            }
        return result;
    }

    DistanceResult doDistance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const DistanceRequest& request) const override
    {
        DistanceResult result;
        const SphereCulledModel& modelA = own(a);
        const SphereCulledModel& modelB = own(b);
        std::vector<Triangle> trianglesA, trianglesB;
        std::vector<Sphere> spheresA, spheresB;
        modelA.placed(poseA, trianglesA, spheresA);
        modelB.placed(poseB, trianglesB, spheresB);
        double best = request.upperBound;
        for (std::size_t i = 0; i < trianglesA.size(); ++i)
            for (std::size_t j = 0; j < trianglesB.size(); ++j)
            {
                if (gap(spheresA[i], spheresB[j]) >= best)
                    continue;
                const auto closest =
                    spheres_example::triangleDistance(trianglesA[i], trianglesB[j]);
                if (closest.distance < best)
                {
                    best = closest.distance;
                    result = {closest.distance, closest.onFirst, closest.onSecond};
                    if (best == 0.0)
                        return result;
                }
            }
        return result;
    }
};

} // namespace

SIMOX_PLUGIN(simox::collision::CollisionBackend, SphereCulledBackend, "spheres",
             "Exact brute-force triangle tests culled by bounding spheres (SDK example)");
