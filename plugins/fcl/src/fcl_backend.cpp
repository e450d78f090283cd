// The `fcl` collision backend: each model is one or more FCL geometries (an OBBRSS tree for a
// mesh, native boxes, spheres and cylinders for primitives) placed in the model's frame.

#include <simox/core/exception.hpp>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <simox/collision/collision_backend.hpp>
#include <simox/collision/triangle_tests.hpp>
#include <simox/plugin/plugin_descriptor.hpp>

namespace simox::collision
{

namespace
{

struct FclPart
{
    std::shared_ptr<fcl::CollisionGeometryd> geometry;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< in the model's frame
};

struct FclModel : CollisionModel
{
    std::vector<FclPart> parts;
};

const FclModel& asFcl(const CollisionModel& model)
{
    const auto* fclModel = dynamic_cast<const FclModel*>(&model);
    if (fclModel == nullptr)
        throw simox::Exception(
            "fcl: the collision model was made by another backend");
    return *fclModel;
}

std::shared_ptr<fcl::CollisionGeometryd> meshGeometry(const geometry::TriMesh& mesh)
{
    auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<Eigen::Vector3d> vertices;
    vertices.reserve(mesh.vertices.size());
    for (const Eigen::Vector3f& v : mesh.vertices)
        vertices.push_back(v.cast<double>());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const geometry::TriMesh::Triangle& t : mesh.triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
    bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
    bvh->addSubModel(vertices, triangles);
    bvh->endModel();
    bvh->computeLocalAABB();
    return bvh;
}

class FclBackend final : public CollisionBackend
{
  public:
    /// Parameters ([collision.fcl]): native_primitives, distance_relative_error,
    /// distance_absolute_error.
    FclBackend()
    {
        declareParam("native_primitives",
                     "boxes, spheres and cylinders as FCL shapes (false: tessellated meshes)",
                     nativePrimitives_);
        declareParam("distance_relative_error",
                     "distance queries may stop within this fraction of the true distance",
                     relativeError_, {0.0, 1.0});
        declareParam("distance_absolute_error",
                     "distance queries may stop within this many mm of the true distance",
                     absoluteError_, {0.0, 1e9});
    }

    std::string name() const override { return "fcl"; }

  protected:
    std::shared_ptr<const CollisionModel>
    doCreateModel(const geometry::TriMesh& mesh) const override
    {
        auto model = std::make_shared<FclModel>();
        if (!mesh.empty())
            model->parts.push_back({meshGeometry(mesh), Eigen::Isometry3d::Identity()});
        return model;
    }

    std::shared_ptr<const CollisionModel>
    doCreatePrimitiveModel(const std::vector<geometry::PlacedPrimitive>& primitives) const override
    {
        if (!nativePrimitives_)
            return doCreateModel(geometry::tessellate(primitives));
        auto model = std::make_shared<FclModel>();
        for (const geometry::PlacedPrimitive& primitive : primitives)
        {
            FclPart part;
            part.pose = primitive.pose;
            if (const auto* box = std::get_if<geometry::Box>(&primitive.shape))
                part.geometry = std::make_shared<fcl::Boxd>(box->width, box->height, box->depth);
            else if (const auto* sphere = std::get_if<geometry::Sphere>(&primitive.shape))
                part.geometry = std::make_shared<fcl::Sphered>(sphere->radius);
            else if (const auto* cylinder = std::get_if<geometry::Cylinder>(&primitive.shape))
            {
                // FCL's cylinder axis is z; Simox's (Coin's) is y.
                part.geometry =
                    std::make_shared<fcl::Cylinderd>(cylinder->radius, cylinder->height);
                part.pose =
                    primitive.pose * Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX());
            }
            part.geometry->computeLocalAABB();
            model->parts.push_back(part);
        }
        return model;
    }

    CollisionResult doCollide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const CollisionRequest& request) const override
    {
        const FclModel& ma = asFcl(a);
        const FclModel& mb = asFcl(b);
        CollisionResult result;
        if (request.securityMargin > 0.0)
        {
            const DistanceResult d = distanceOf(ma, poseA, mb, poseB, false, true);
            result.collision = d.distance <= request.securityMargin;
            return result;
        }
        fcl::CollisionRequestd fclRequest(std::max<std::size_t>(request.maxContacts, 1),
                                          request.computeContacts);
        for (const FclPart& pa : ma.parts)
            for (const FclPart& pb : mb.parts)
            {
                fcl::CollisionResultd fclResult;
                fcl::collide(pa.geometry.get(), poseA * pa.pose, pb.geometry.get(), poseB * pb.pose,
                             fclRequest, fclResult);
                if (!fclResult.isCollision())
                    continue;
                result.collision = true;
                if (!request.computeContacts)
                    return result;
                for (std::size_t i = 0; i < fclResult.numContacts(); ++i)
                {
                    const fcl::Contactd& c = fclResult.getContact(i);
                    Contact contact;
                    contact.position = c.pos;
                    contact.normal = c.normal;
                    contact.penetrationDepth = c.penetration_depth;
                    result.contacts.push_back(contact);
                    if (result.contacts.size() >= request.maxContacts)
                        return result;
                }
            }
        return result;
    }

    DistanceResult doDistance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const DistanceRequest&) const override
    {
        return distanceOf(asFcl(a), poseA, asFcl(b), poseB, true, false);
    }

  private:
    bool nativePrimitives_ = true;
    double relativeError_ = 0.0;
    double absoluteError_ = 0.0;

    /// For two meshes FCL names the intersecting triangles (b1, b2): a common point of those
    /// two is a witness on both surfaces, far cheaper than a second (collision) traversal.
    static bool commonPointOfMeshes(const FclPart& pa, const Eigen::Isometry3d& poseA,
                                    const FclPart& pb, const Eigen::Isometry3d& poseB,
                                    const fcl::DistanceResultd& fclResult, DistanceResult& result)
    {
        using Mesh = fcl::BVHModel<fcl::OBBRSSd>;
        const auto* meshA = dynamic_cast<const Mesh*>(pa.geometry.get());
        const auto* meshB = dynamic_cast<const Mesh*>(pb.geometry.get());
        if (meshA == nullptr || meshB == nullptr || fclResult.b1 < 0 || fclResult.b2 < 0 ||
            fclResult.b1 >= meshA->num_tris || fclResult.b2 >= meshB->num_tris)
            return false;
        auto worldTriangle = [](const Mesh& mesh, std::intptr_t index,
                                const Eigen::Isometry3d& pose, Eigen::Vector3d(&out)[3])
        {
            const fcl::Triangle& triangle = mesh.tri_indices[index];
            for (int k = 0; k < 3; ++k)
                out[k] = pose * mesh.vertices[triangle[static_cast<std::size_t>(k)]];
        };
        Eigen::Vector3d triangleA[3], triangleB[3];
        worldTriangle(*meshA, fclResult.b1, poseA * pa.pose, triangleA);
        worldTriangle(*meshB, fclResult.b2, poseB * pb.pose, triangleB);
        Eigen::Vector3d onA, onB;
        if (triangleDistance(triangleA, triangleB, onA, onB) > 0.0)
            return false;
        result.pointOnA = result.pointOnB = onA;
        return true;
    }

    /// `exact`: ignore the configured error bounds (a security-margin test must not be fooled).
    DistanceResult distanceOf(const FclModel& ma, const Eigen::Isometry3d& poseA,
                              const FclModel& mb, const Eigen::Isometry3d& poseB,
                              bool nearestPoints, bool exact) const
    {
        DistanceResult result;
        fcl::DistanceRequestd fclRequest(nearestPoints);
        if (!exact)
        {
            fclRequest.rel_err = relativeError_;
            fclRequest.abs_err = absoluteError_;
        }
        for (const FclPart& pa : ma.parts)
            for (const FclPart& pb : mb.parts)
            {
                fcl::DistanceResultd fclResult;
                fcl::distance(pa.geometry.get(), poseA * pa.pose, pb.geometry.get(),
                              poseB * pb.pose, fclRequest, fclResult);
                // FCL reports penetration as a negative distance for some shape pairs.
                const double d = std::max(0.0, fclResult.min_distance);
                if (d < result.distance)
                {
                    result.distance = d;
                    result.pointOnA = fclResult.nearest_points[0];
                    result.pointOnB = fclResult.nearest_points[1];
                    if (d <= 0.0 && nearestPoints &&
                        !commonPointOfMeshes(pa, poseA, pb, poseB, fclResult, result))
                    {
                        // FCL's nearest points of overlapping objects are not common points;
                        // a contact point is (it lies on both surfaces).
                        fcl::CollisionRequestd contactRequest(1, true);
                        fcl::CollisionResultd contacts;
                        fcl::collide(pa.geometry.get(), poseA * pa.pose, pb.geometry.get(),
                                     poseB * pb.pose, contactRequest, contacts);
                        if (contacts.numContacts() > 0)
                            result.pointOnA = result.pointOnB = contacts.getContact(0).pos;
                    }
                    if (d <= 0.0)
                        return result;
                }
            }
        return result;
    }
};

} // namespace

} // namespace simox::collision

SIMOX_PLUGIN(simox::collision::CollisionBackend, simox::collision::FclBackend, "fcl",
             "FCL 0.7: OBBRSS mesh trees, native boxes, spheres and cylinders");
