// The sweep and prune against every pair of boxes. The queries over many objects that use it
// are the collision world's (test_collision_world*.cpp).
#include <gtest/gtest.h>

#include <random>
#include <simox/collision/broadphase.hpp>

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
