#include <algorithm>
#include <numeric>
#include <simox/collision/broadphase.hpp>

namespace simox::collision
{

ObjectPair PairFilter::ordered(std::size_t a, std::size_t b)
{
    return a < b ? ObjectPair{a, b} : ObjectPair{b, a};
}

void PairFilter::ignore(std::size_t a, std::size_t b)
{
    ignored_.insert(ordered(a, b));
}

void PairFilter::allow(std::size_t a, std::size_t b)
{
    allowed_.insert(ordered(a, b));
}

bool PairFilter::accepts(std::size_t a, std::size_t b) const
{
    if (a == b)
        return false;
    const ObjectPair pair = ordered(a, b);
    if (ignored_.count(pair) != 0)
        return false;
    return allowed_.empty() || allowed_.count(pair) != 0;
}

std::vector<ObjectPair> sweepAndPrune(const std::vector<geometry::AxisAlignedBox>& worldBounds,
                                      double margin)
{
    const float grow = static_cast<float>(margin);
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < worldBounds.size(); ++i)
        if (!worldBounds[i].empty())
            order.push_back(i);
    std::sort(order.begin(), order.end(),
              [&](std::size_t x, std::size_t y)
              { return worldBounds[x].min.x() < worldBounds[y].min.x(); });
    std::vector<ObjectPair> pairs;
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        const geometry::AxisAlignedBox& a = worldBounds[order[i]];
        for (std::size_t j = i + 1; j < order.size(); ++j)
        {
            const geometry::AxisAlignedBox& b = worldBounds[order[j]];
            if (b.min.x() > a.max.x() + grow)
                break; // sorted by min x: no later box reaches back to a
            if ((a.min.array() <= b.max.array() + grow).all() &&
                (b.min.array() <= a.max.array() + grow).all())
                pairs.emplace_back(std::min(order[i], order[j]), std::max(order[i], order[j]));
        }
    }
    std::sort(pairs.begin(), pairs.end());
    return pairs;
}

std::vector<geometry::AxisAlignedBox> worldBounds(const std::vector<CollisionObject>& objects)
{
    std::vector<geometry::AxisAlignedBox> bounds;
    bounds.reserve(objects.size());
    for (const CollisionObject& object : objects)
        bounds.push_back(object.localBounds.empty()
                             ? object.localBounds
                             : object.localBounds.transformed(object.pose.cast<float>()));
    return bounds;
}

MultiCollisionResult collideAll(const CollisionBackend& backend,
                                const std::vector<CollisionObject>& objects,
                                const PairFilter& filter, const CollisionRequest& request,
                                bool stopAtFirst)
{
    MultiCollisionResult result;
    for (const ObjectPair& pair : sweepAndPrune(worldBounds(objects), request.securityMargin))
    {
        if (!filter.accepts(pair.first, pair.second))
            continue;
        const CollisionObject& a = objects[pair.first];
        const CollisionObject& b = objects[pair.second];
        if (!a.model || !b.model)
            continue;
        if (backend.collide(*a.model, a.pose, *b.model, b.pose, request).collision)
        {
            result.collision = true;
            result.pairs.push_back(pair);
            if (stopAtFirst)
                break;
        }
    }
    return result;
}

MultiDistanceResult distanceAll(const CollisionBackend& backend,
                                const std::vector<CollisionObject>& objects,
                                const PairFilter& filter)
{
    MultiDistanceResult result;
    const std::vector<geometry::AxisAlignedBox> bounds = worldBounds(objects);
    // Nearest boxes first, so that the best distance drops early and prunes the rest.
    struct Candidate
    {
        double boxGap;
        ObjectPair pair;
    };
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < objects.size(); ++i)
        for (std::size_t j = i + 1; j < objects.size(); ++j)
        {
            if (!filter.accepts(i, j) || !objects[i].model || !objects[j].model ||
                bounds[i].empty() || bounds[j].empty())
                continue;
            const Eigen::Vector3f gap = (bounds[i].min - bounds[j].max)
                                            .cwiseMax(bounds[j].min - bounds[i].max)
                                            .cwiseMax(Eigen::Vector3f::Zero());
            candidates.push_back({static_cast<double>(gap.norm()), {i, j}});
        }
    std::sort(candidates.begin(), candidates.end(),
              [](const Candidate& x, const Candidate& y) { return x.boxGap < y.boxGap; });
    for (const Candidate& candidate : candidates)
    {
        if (candidate.boxGap > result.nearest.distance)
            break;
        const CollisionObject& a = objects[candidate.pair.first];
        const CollisionObject& b = objects[candidate.pair.second];
        const DistanceResult d = backend.distance(*a.model, a.pose, *b.model, b.pose, {});
        if (d.distance < result.nearest.distance)
        {
            result.nearest = d;
            result.pair = candidate.pair;
            if (d.distance <= 0.0)
                break;
        }
    }
    return result;
}

} // namespace simox::collision
