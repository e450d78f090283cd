#include <gtest/gtest.h>

#include <VirtualRobot/VirtualRobotException.h>
#include <random>
#include <simox/collision/broadphase.hpp>
#include <simox/collision/brute_force.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/geometry/primitives.hpp>

using namespace simox;
using namespace simox::collision;

TEST(Broadphase, SweepAndPruneFindsExactlyTheOverlappingBoxes)
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> position(0.0f, 100.0f), size(1.0f, 15.0f);
    std::vector<geometry::AxisAlignedBox> boxes(200);
    for (auto& box : boxes)
    {
        box.min = Eigen::Vector3f(position(rng), position(rng), position(rng));
        box.max = box.min + Eigen::Vector3f(size(rng), size(rng), size(rng));
    }
    for (double margin : {0.0, 2.0})
    {
        std::vector<ObjectPair> expected;
        const float m = static_cast<float>(margin);
        for (std::size_t i = 0; i < boxes.size(); ++i)
            for (std::size_t j = i + 1; j < boxes.size(); ++j)
                if ((boxes[i].min.array() <= boxes[j].max.array() + m).all() &&
                    (boxes[j].min.array() <= boxes[i].max.array() + m).all())
                    expected.emplace_back(i, j);
        EXPECT_EQ(sweepAndPrune(boxes, margin), expected);
        EXPECT_FALSE(expected.empty());
    }
}

TEST(Broadphase, PairFilterIgnoresAndRestricts)
{
    PairFilter filter;
    EXPECT_TRUE(filter.accepts(0, 1));
    EXPECT_FALSE(filter.accepts(2, 2));
    filter.ignore(1, 0);
    EXPECT_FALSE(filter.accepts(0, 1));
    EXPECT_TRUE(filter.accepts(0, 2));
    filter.allow(2, 3);
    EXPECT_FALSE(filter.accepts(0, 2)); // once pairs are explicit, only those
    EXPECT_TRUE(filter.accepts(3, 2));
}

TEST(Broadphase, MultiObjectQueriesEqualThePairwiseAnswers)
{
    const auto backend = std::make_shared<PqpBackend>();
    const geometry::TriMesh box = geometry::tessellate(geometry::Box{10.0f, 10.0f, 10.0f});
    const auto model = backend->createModel(box);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> position(0.0, 60.0);
    std::vector<CollisionObject> objects(25);
    for (CollisionObject& object : objects)
    {
        object.model = model;
        object.pose.translation() = Eigen::Vector3d(position(rng), position(rng), position(rng));
        object.pose.linear() =
            Eigen::AngleAxisd(position(rng), Eigen::Vector3d(1, 2, 3).normalized())
                .toRotationMatrix();
        object.localBounds = geometry::computeAABB(box);
    }
    PairFilter filter;
    filter.ignore(0, 1);
    std::vector<ObjectPair> expected;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < objects.size(); ++i)
        for (std::size_t j = i + 1; j < objects.size(); ++j)
        {
            if (!filter.accepts(i, j))
                continue;
            if (bruteForceCollide(box, objects[i].pose, box, objects[j].pose))
                expected.emplace_back(i, j);
            nearest = std::min(
                nearest, bruteForceDistance(box, objects[i].pose, box, objects[j].pose).distance);
        }
    const MultiCollisionResult all = collideAll(*backend, objects, filter, {}, false);
    EXPECT_EQ(all.pairs, expected);
    EXPECT_EQ(all.collision, !expected.empty());
    EXPECT_EQ(collideAll(*backend, objects, filter, {}, true).collision, !expected.empty());
    EXPECT_NEAR(distanceAll(*backend, objects, filter).nearest.distance, nearest, 1e-9);
}
