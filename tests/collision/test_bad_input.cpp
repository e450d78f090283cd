#include <gtest/gtest.h>

#include <simox/core/exception.hpp>
#include <limits>
#include <simox/collision/brute_force.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/geometry/primitives.hpp>

using namespace simox;
using namespace simox::collision;
using simox::Exception;

namespace
{

geometry::TriMesh unitBox()
{
    return geometry::tessellate(geometry::Box{10.0f, 10.0f, 10.0f});
}

/// A backend that is not pqp, to hand pqp a model it did not make.
class OtherBackend : public CollisionBackend
{
  public:
    std::string name() const override { return "other"; }

  protected:
    std::shared_ptr<const CollisionModel> doCreateModel(const geometry::TriMesh&) const override
    {
        return std::make_shared<const CollisionModel>();
    }
    CollisionResult doCollide(const CollisionModel&, const Eigen::Isometry3d&,
                              const CollisionModel&, const Eigen::Isometry3d&,
                              const CollisionRequest&) const override
    {
        return {};
    }
    DistanceResult doDistance(const CollisionModel&, const Eigen::Isometry3d&,
                              const CollisionModel&, const Eigen::Isometry3d&,
                              const DistanceRequest&) const override
    {
        return {};
    }
};

} // namespace

TEST(CollisionBadInput, NonFinitePosesAreRefusedWithAMessage)
{
    const auto backend = std::make_shared<PqpBackend>();
    const auto model = backend->createModel(unitBox());
    for (double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation().x() = bad;
        try
        {
            backend->collide(*model, Eigen::Isometry3d::Identity(), *model, pose, {});
            FAIL() << "expected an exception";
        }
        catch (const simox::Exception& e)
        {
            EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
        }
        pose = Eigen::Isometry3d::Identity();
        pose.linear()(1, 1) = bad;
        EXPECT_THROW(backend->distance(*model, pose, *model, Eigen::Isometry3d::Identity(), {}),
                     simox::Exception);
    }
    CollisionRequest negative;
    negative.securityMargin = -1.0;
    EXPECT_THROW(backend->collide(*model, Eigen::Isometry3d::Identity(), *model,
                                  Eigen::Isometry3d::Identity(), negative),
                 simox::Exception);
}

TEST(CollisionBadInput, EmptyMeshesNeverCollideAndAreInfinitelyFar)
{
    const auto backend = std::make_shared<PqpBackend>();
    const auto empty = backend->createModel(geometry::TriMesh{});
    const auto box = backend->createModel(unitBox());
    EXPECT_FALSE(backend
                     ->collide(*empty, Eigen::Isometry3d::Identity(), *box,
                               Eigen::Isometry3d::Identity(), {})
                     .collision);
    EXPECT_TRUE(std::isinf(backend
                               ->distance(*box, Eigen::Isometry3d::Identity(), *empty,
                                          Eigen::Isometry3d::Identity(), {})
                               .distance));
}

TEST(CollisionBadInput, BadMeshesAreRefused)
{
    const auto backend = std::make_shared<PqpBackend>();
    geometry::TriMesh nan = unitBox();
    nan.vertices[3].y() = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(backend->createModel(nan), simox::Exception);
    geometry::TriMesh outOfRange = unitBox();
    outOfRange.triangles[2][1] = 99;
    EXPECT_THROW(backend->createModel(outOfRange), simox::Exception);
}

TEST(CollisionBadInput, DegenerateTrianglesGiveTheBruteForceAnswer)
{
    // Zero-area triangles: repeated vertices, collinear vertices, and a whole mesh of them.
    geometry::TriMesh degenerate;
    degenerate.vertices = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}, {5, 5, 5}};
    degenerate.triangles = {{0, 1, 2}, {3, 3, 3}, {0, 0, 1}, {1, 2, 3}};
    const geometry::TriMesh box = unitBox();
    const auto backend = std::make_shared<PqpBackend>();
    const auto md = backend->createModel(degenerate);
    const auto mb = backend->createModel(box);
    for (double x : {-30.0, -5.0, 0.0, 4.0, 12.0, 25.0})
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(x, 3.0, 0.5 * x);
        EXPECT_EQ(backend->collide(*md, Eigen::Isometry3d::Identity(), *mb, pose, {}).collision,
                  bruteForceCollide(degenerate, Eigen::Isometry3d::Identity(), box, pose))
            << x;
        EXPECT_NEAR(
            backend->distance(*md, Eigen::Isometry3d::Identity(), *mb, pose, {}).distance,
            bruteForceDistance(degenerate, Eigen::Isometry3d::Identity(), box, pose).distance, 1e-9)
            << x;
    }
    // A mesh whose every triangle is the same point.
    geometry::TriMesh points;
    points.vertices = {{1, 1, 1}};
    points.triangles = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    const auto mp = backend->createModel(points);
    EXPECT_TRUE(
        backend->collide(*mp, Eigen::Isometry3d::Identity(), *mb, Eigen::Isometry3d::Identity(), {})
            .collision == bruteForceCollide(points, Eigen::Isometry3d::Identity(), box,
                                            Eigen::Isometry3d::Identity()));
}

TEST(CollisionBadInput, ModelsOfAnotherBackendAreRefused)
{
    const auto pqp = std::make_shared<PqpBackend>();
    const auto other = std::make_shared<OtherBackend>();
    const auto foreign = other->createModel(unitBox());
    const auto own = pqp->createModel(unitBox());
    EXPECT_THROW(pqp->collide(*own, Eigen::Isometry3d::Identity(), *foreign,
                              Eigen::Isometry3d::Identity(), {}),
                 simox::Exception);
}
