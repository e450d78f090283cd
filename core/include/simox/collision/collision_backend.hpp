#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <simox/geometry/primitives.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/plugin/parameters.hpp>
#include <string>
#include <utility>
#include <vector>

namespace simox::collision
{

/// A backend's own representation of one rigid triangle mesh (a BVH, a sphere tree, ...).
/// Only the backend that made it can use it.
class CollisionModel
{
  public:
    virtual ~CollisionModel() = default;
};

/// One point of contact between two objects, in world coordinates (mm).
struct Contact
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Unit normal pointing from object A towards object B.
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    /// How far the objects overlap at this contact along `normal` (mm, >= 0): the distance to
    /// push them apart locally. Mesh backends estimate it from the touching faces; with a
    /// security margin it is the margin minus the distance.
    double penetrationDepth = 0.0;
};

struct CollisionRequest
{
    /// Stop after this many contacts; 1 answers "do they collide?" as fast as possible.
    std::size_t maxContacts = 1;
    /// Whether to fill CollisionResult::contacts at all.
    bool computeContacts = false;
    /// Objects closer than this (mm) count as colliding; 0 means surface contact only.
    double securityMargin = 0.0;
};

struct CollisionResult
{
    bool collision = false;
    std::vector<Contact> contacts;
};

struct DistanceRequest
{
    /// A backend may stop refining once it knows the distance exceeds this bound (mm).
    double upperBound = std::numeric_limits<double>::infinity();
};

struct DistanceResult
{
    /// Minimum distance in mm; 0 when the objects touch or overlap.
    double distance = std::numeric_limits<double>::infinity();
    /// The closest points on A and on B, in world coordinates (mm).
    Eigen::Vector3d pointOnA = Eigen::Vector3d::Zero();
    Eigen::Vector3d pointOnB = Eigen::Vector3d::Zero();
};

/// Plugin kind "collision": builds collision models from meshes and answers pairwise queries.
///
/// Non-virtual public calls wrap the virtual do* hooks so that an exception from a backend
/// reaches the caller as a simox::Exception naming the backend. Queries are const and
/// must be safe to call from several threads at once. Backends declare their settings with
/// declareParam (plugin::Parameterized); a config's [collision.NAME] table sets them before the
/// first model is made.
class CollisionBackend : public std::enable_shared_from_this<CollisionBackend>,
                         public plugin::Parameterized<CollisionBackend>
{
  public:
    static constexpr const char* kPluginKind = "collision";

    virtual ~CollisionBackend() = default;

    /// The name configs select this backend by.
    virtual std::string name() const = 0;

    /// A model of `mesh` (in its own frame, mm). The model keeps this backend, and through it
    /// the plugin library, alive when the backend is owned by a std::shared_ptr.
    std::shared_ptr<const CollisionModel> createModel(const geometry::TriMesh& mesh) const
    {
        checkMesh(mesh);
        return keepBackendAlive(guarded([&] { return doCreateModel(mesh); }));
    }

    /// A model of exact shapes (in the model's own frame). Backends with native primitives use
    /// them; the default tessellates them into one mesh.
    std::shared_ptr<const CollisionModel>
    createModel(const std::vector<geometry::PlacedPrimitive>& primitives) const
    {
        for (const geometry::PlacedPrimitive& primitive : primitives)
            geometry::validate(primitive.shape);
        return keepBackendAlive(guarded([&] { return doCreatePrimitiveModel(primitives); }));
    }

    CollisionResult collide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                            const CollisionModel& b, const Eigen::Isometry3d& poseB,
                            const CollisionRequest& request) const
    {
        checkPose(poseA, "A");
        checkPose(poseB, "B");
        if (!(request.securityMargin >= 0.0) || !std::isfinite(request.securityMargin))
            throw simox::Exception(
                "collision request: expected a finite security margin >= 0, got " +
                std::to_string(request.securityMargin));
        return guarded([&] { return doCollide(a, poseA, b, poseB, request); });
    }

    DistanceResult distance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                            const CollisionModel& b, const Eigen::Isometry3d& poseB,
                            const DistanceRequest& request) const
    {
        checkPose(poseA, "A");
        checkPose(poseB, "B");
        return guarded([&] { return doDistance(a, poseA, b, poseB, request); });
    }

  protected:
    virtual std::shared_ptr<const CollisionModel>
    doCreateModel(const geometry::TriMesh& mesh) const = 0;
    virtual std::shared_ptr<const CollisionModel>
    doCreatePrimitiveModel(const std::vector<geometry::PlacedPrimitive>& primitives) const
    {
        return doCreateModel(geometry::tessellate(primitives));
    }
    virtual CollisionResult doCollide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                                      const CollisionModel& b, const Eigen::Isometry3d& poseB,
                                      const CollisionRequest& request) const = 0;
    virtual DistanceResult doDistance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                                      const CollisionModel& b, const Eigen::Isometry3d& poseB,
                                      const DistanceRequest& request) const = 0;

  private:
    template <class Call> auto guarded(Call&& call) const -> decltype(call())
    {
        return plugin::guardedCall(kPluginKind, name(), std::forward<Call>(call));
    }

    /// Bad input is refused here, once for every backend, so none of them crashes or hangs on it.
    static void checkPose(const Eigen::Isometry3d& pose, const char* which)
    {
        if (!pose.matrix().allFinite())
            throw simox::Exception("collision query: the pose of object " +
                                                      std::string(which) +
                                                      " is not finite (NaN or infinity)");
    }

    static void checkMesh(const geometry::TriMesh& mesh)
    {
        for (const Eigen::Vector3f& vertex : mesh.vertices)
            if (!vertex.allFinite())
                throw simox::Exception(
                    "collision model: the mesh has a vertex that is not finite (NaN or infinity)");
        for (const geometry::TriMesh::Triangle& triangle : mesh.triangles)
            for (std::uint32_t index : triangle)
                if (index >= mesh.vertices.size())
                    throw simox::Exception(
                        "collision model: expected vertex indices below " +
                        std::to_string(mesh.vertices.size()) + ", got " + std::to_string(index));
    }

    std::shared_ptr<const CollisionModel>
    keepBackendAlive(std::shared_ptr<const CollisionModel> model) const
    {
        std::shared_ptr<const CollisionBackend> self = weak_from_this().lock();
        if (!self || !model)
            return model;
        struct Holder
        {
            std::shared_ptr<const CollisionBackend> backend; // destroyed last
            std::shared_ptr<const CollisionModel> model;
        };
        auto holder = std::make_shared<Holder>(Holder{std::move(self), model});
        return std::shared_ptr<const CollisionModel>(holder, model.get());
    }
};

} // namespace simox::collision
