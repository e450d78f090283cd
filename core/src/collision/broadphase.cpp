#include <simox/collision/broadphase.hpp>

namespace simox::collision
{

std::vector<ObjectPair> sweepAndPrune(const std::vector<geometry::AxisAlignedBox>& boxes,
                                      double margin)
{
    std::vector<std::size_t> indices;
    std::vector<Eigen::Vector3d> boxMin(boxes.size()), boxMax(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i)
    {
        if (boxes[i].empty())
            continue;
        indices.push_back(i);
        boxMin[i] = boxes[i].min.cast<double>() - Eigen::Vector3d::Constant(margin);
        boxMax[i] = boxes[i].max.cast<double>();
    }
    std::vector<ObjectPair> pairs;
    std::vector<std::size_t> order;
    sweepAndPrune(indices, boxMin, boxMax, order,
                  [&](std::size_t a, std::size_t b)
                  {
                      pairs.emplace_back(std::min(a, b), std::max(a, b));
                      return true;
                  });
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

} // namespace simox::collision
