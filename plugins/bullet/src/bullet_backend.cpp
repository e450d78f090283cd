// The `bullet` collision backend: Bullet's GImpact box trees (btGImpactQuantizedBvh, traversed
// with Bullet's box-box test) give the candidate triangle pairs; Bullet's GJK (btGjkPairDetector,
// zero margins, EPA for penetration) decides each pair and measures its distance. Bullet has no
// mesh-mesh distance query, so distance is a branch and bound over the two box trees with GJK at
// the leaves.

#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <simox/core/exception.hpp>
#include <array>
#include <simox/collision/collision_backend.hpp>
#include <simox/plugin/plugin_descriptor.hpp>

namespace simox::collision
{

namespace
{

using BulletTriangle = std::array<btVector3, 3>;

struct BulletModel : CollisionModel
{
    std::unique_ptr<btTriangleMesh> mesh;
    std::unique_ptr<btGImpactMeshShape> shape;
    std::vector<BulletTriangle> triangles; ///< in the order the box tree's leaves refer to

    const btGImpactQuantizedBvh* boxes() const
    {
        return shape ? shape->getMeshPart(0)->getBoxSet() : nullptr;
    }
};

const BulletModel& asBullet(const CollisionModel& model)
{
    const auto* bulletModel = dynamic_cast<const BulletModel*>(&model);
    if (bulletModel == nullptr)
        throw simox::Exception(
            "bullet: the collision model was made by another backend");
    return *bulletModel;
}

btTransform toBullet(const Eigen::Isometry3d& pose)
{
    const Eigen::Matrix3d& r = pose.linear();
    const Eigen::Vector3d& t = pose.translation();
    return btTransform(btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                   r(2, 1), r(2, 2)),
                       btVector3(t.x(), t.y(), t.z()));
}

Eigen::Vector3d toEigen(const btVector3& v)
{
    return Eigen::Vector3d(v.x(), v.y(), v.z());
}

struct PairDistance
{
    double distance; ///< negative: penetration
    Eigen::Vector3d onA;
    Eigen::Vector3d onB;
};

/// GJK between two triangles (model frames, placed by the transforms), margins zero.
PairDistance triangleDistance(const BulletTriangle& a, const btTransform& poseA,
                              const BulletTriangle& b, const btTransform& poseB)
{
    btTriangleShape shapeA(a[0], a[1], a[2]);
    btTriangleShape shapeB(b[0], b[1], b[2]);
    shapeA.setMargin(0.0);
    shapeB.setMargin(0.0);
    btVoronoiSimplexSolver simplex;
    btGjkEpaPenetrationDepthSolver penetration;
    btGjkPairDetector gjk(&shapeA, &shapeB, &simplex, &penetration);
    btGjkPairDetector::ClosestPointInput input;
    input.m_transformA = poseA;
    input.m_transformB = poseB;
    btPointCollector output;
    gjk.getClosestPoints(input, output, nullptr);
    if (!output.m_hasResult)
    {
        // GJK found the origin inside the difference and EPA gave no depth: overlapping.
        const Eigen::Vector3d p = toEigen(poseA * a[0]);
        return {-0.0, p, p};
    }
    const Eigen::Vector3d onB = toEigen(output.m_pointInWorld);
    const Eigen::Vector3d onA =
        onB + toEigen(output.m_normalOnBInWorld) * static_cast<double>(output.m_distance);
    return {output.m_distance, onA, onB};
}

/// Bullet's GJK stops at a relative tolerance: call pairs closer than this touching (mm).
constexpr double kTouching = 1e-9;

class BulletBackend final : public CollisionBackend
{
  public:
    /// Parameters ([collision.bullet]): margin.
    BulletBackend()
    {
        declareParam("margin",
                     "collision margin (mm): objects closer than this collide, added to every "
                     "request's security margin",
                     margin_, {0.0, 1e6});
    }

    std::string name() const override { return "bullet"; }

  protected:
    std::shared_ptr<const CollisionModel>
    doCreateModel(const geometry::TriMesh& mesh) const override
    {
        auto model = std::make_shared<BulletModel>();
        if (mesh.empty())
            return model;
        model->mesh = std::make_unique<btTriangleMesh>(true, false);
        for (const geometry::TriMesh::Triangle& t : mesh.triangles)
        {
            BulletTriangle triangle;
            for (int k = 0; k < 3; ++k)
            {
                const Eigen::Vector3f& v = mesh.vertices[t[k]];
                triangle[k] = btVector3(v.x(), v.y(), v.z());
            }
            model->mesh->addTriangle(triangle[0], triangle[1], triangle[2], false);
            model->triangles.push_back(triangle);
        }
        model->shape = std::make_unique<btGImpactMeshShape>(model->mesh.get());
        model->shape->setMargin(0.0);
        model->shape->updateBound(); // builds the box trees
        return model;
    }

    CollisionResult doCollide(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const CollisionRequest& request) const override
    {
        const BulletModel& ma = asBullet(a);
        const BulletModel& mb = asBullet(b);
        CollisionResult result;
        if (!ma.boxes() || !mb.boxes())
            return result;
        const double margin = request.securityMargin + margin_;
        if (margin > 0.0)
        {
            result.collision = search(ma, poseA, mb, poseB, margin).distance <= margin;
            return result;
        }
        const btTransform ta = toBullet(poseA);
        const btTransform tb = toBullet(poseB);
        // Depth-first over both GImpact trees with Bullet's box-box test (as find_collision
        // does), stopping at the wanted number of colliding triangle pairs.
        const btGImpactQuantizedBvh& ba = *ma.boxes();
        const btGImpactQuantizedBvh& bb = *mb.boxes();
        BT_BOX_BOX_TRANSFORM_CACHE bToA;
        bToA.calc_from_homogenic(ta, tb);
        const std::size_t wanted = std::max<std::size_t>(request.maxContacts, 1);
        std::size_t found = 0;
        std::vector<std::pair<int, int>> stack{{0, 0}};
        while (!stack.empty())
        {
            const auto [na, nb] = stack.back();
            stack.pop_back();
            btAABB boxA, boxB;
            ba.getNodeBound(na, boxA);
            bb.getNodeBound(nb, boxB);
            if (!boxA.overlapping_trans_cache(boxB, bToA, true))
                continue;
            const bool leafA = ba.isLeafNode(na);
            const bool leafB = bb.isLeafNode(nb);
            if (!leafA && (leafB || (boxA.m_max - boxA.m_min).length2() >=
                                        (boxB.m_max - boxB.m_min).length2()))
            {
                stack.emplace_back(ba.getRightNode(na), nb);
                stack.emplace_back(ba.getLeftNode(na), nb);
                continue;
            }
            if (!leafB)
            {
                stack.emplace_back(na, bb.getRightNode(nb));
                stack.emplace_back(na, bb.getLeftNode(nb));
                continue;
            }
            const PairDistance d = triangleDistance(ma.triangles[ba.getNodeData(na)], ta,
                                                    mb.triangles[bb.getNodeData(nb)], tb);
            if (d.distance > kTouching)
                continue;
            result.collision = true;
            if (request.computeContacts)
            {
                Contact contact;
                contact.position = 0.5 * (d.onA + d.onB);
                if ((d.onB - d.onA).norm() > 0.0)
                    contact.normal = (d.onA - d.onB).normalized(); // B's point lies inside A
                contact.penetrationDepth = std::max(0.0, -d.distance);
                result.contacts.push_back(contact);
            }
            if (++found >= wanted)
                return result;
        }
        return result;
    }

    DistanceResult doDistance(const CollisionModel& a, const Eigen::Isometry3d& poseA,
                              const CollisionModel& b, const Eigen::Isometry3d& poseB,
                              const DistanceRequest&) const override
    {
        const BulletModel& ma = asBullet(a);
        const BulletModel& mb = asBullet(b);
        if (!ma.boxes() || !mb.boxes())
            return {};
        return search(ma, poseA, mb, poseB, 0.0);
    }

  private:
    double margin_ = 0.0;

    /// Branch and bound over both box trees, B's boxes mapped into A's frame; stops once a pair
    /// at or below `stopAt` is found.
    static DistanceResult search(const BulletModel& ma, const Eigen::Isometry3d& poseA,
                                 const BulletModel& mb, const Eigen::Isometry3d& poseB,
                                 double stopAt)
    {
        const btGImpactQuantizedBvh& ba = *ma.boxes();
        const btGImpactQuantizedBvh& bb = *mb.boxes();
        const btTransform ta = toBullet(poseA);
        const btTransform tb = toBullet(poseB);
        const btTransform bInA = ta.inverse() * tb;
        auto bound = [&](int na, int nb)
        {
            btAABB boxA, boxB;
            ba.getNodeBound(na, boxA);
            bb.getNodeBound(nb, boxB);
            boxB.appy_transform(bInA);
            const btVector3 gap(
                std::max({0.0, boxA.m_min.x() - boxB.m_max.x(), boxB.m_min.x() - boxA.m_max.x()}),
                std::max({0.0, boxA.m_min.y() - boxB.m_max.y(), boxB.m_min.y() - boxA.m_max.y()}),
                std::max({0.0, boxA.m_min.z() - boxB.m_max.z(), boxB.m_min.z() - boxA.m_max.z()}));
            // Quantized boxes are rounded; shrink the bound a little so it stays a lower bound.
            return std::max(0.0, static_cast<double>(gap.length()) - 1e-6);
        };
        auto extent = [](const btGImpactQuantizedBvh& tree, int node)
        {
            btAABB box;
            tree.getNodeBound(node, box);
            return static_cast<double>((box.m_max - box.m_min).length());
        };
        struct Item
        {
            int a;
            int b;
            double lowerBound;
        };
        DistanceResult result;
        std::vector<Item> stack{{0, 0, bound(0, 0)}};
        while (!stack.empty())
        {
            const Item item = stack.back();
            stack.pop_back();
            if (item.lowerBound >= result.distance)
                continue;
            const bool leafA = ba.isLeafNode(item.a);
            const bool leafB = bb.isLeafNode(item.b);
            if (leafA && leafB)
            {
                const PairDistance d = triangleDistance(ma.triangles[ba.getNodeData(item.a)], ta,
                                                        mb.triangles[bb.getNodeData(item.b)], tb);
                const double distance = std::max(0.0, d.distance);
                if (distance < result.distance)
                {
                    result.distance = distance;
                    result.pointOnA = d.onA;
                    result.pointOnB = distance > 0.0 ? d.onB : d.onA;
                    if (distance <= stopAt)
                        break;
                }
                continue;
            }
            Item first, second;
            if (!leafA && (leafB || extent(ba, item.a) >= extent(bb, item.b)))
            {
                first = {ba.getLeftNode(item.a), item.b, 0.0};
                second = {ba.getRightNode(item.a), item.b, 0.0};
            }
            else
            {
                first = {item.a, bb.getLeftNode(item.b), 0.0};
                second = {item.a, bb.getRightNode(item.b), 0.0};
            }
            first.lowerBound = bound(first.a, first.b);
            second.lowerBound = bound(second.a, second.b);
            if (first.lowerBound > second.lowerBound)
                std::swap(first, second);
            if (second.lowerBound < result.distance)
                stack.push_back(second);
            if (first.lowerBound < result.distance)
                stack.push_back(first);
        }
        return result;
    }
};

} // namespace

} // namespace simox::collision

SIMOX_PLUGIN(simox::collision::CollisionBackend, simox::collision::BulletBackend, "bullet",
             "Bullet 3: GImpact box trees, GJK/EPA on triangle pairs");
