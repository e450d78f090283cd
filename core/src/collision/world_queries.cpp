// The collision world's queries: bodies placed from the RobotData, a broadphase on their world
// boxes, the backend's narrowphase for the pairs that remain.

#include <simox/collision/broadphase.hpp>
#include <simox/collision/collision_world.hpp>
#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>

namespace simox::collision
{

namespace
{

/// Boxes are grown by this much (mm) beyond the rounding of a float box mapped by a double
/// pose, so that a box gap never exceeds the true distance of what the boxes hold.
constexpr double kBoxSlack = 1e-4;

/// out = a * b for rigid poses, the 3x4 product written out.
inline void composeRigid(const Pose& a, const Pose& b, Pose& out)
{
    const Eigen::Matrix4d& x = a.matrix();
    const Eigen::Matrix4d& y = b.matrix();
    Eigen::Matrix4d& o = out.matrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
            o(r, c) = x(r, 0) * y(0, c) + x(r, 1) * y(1, c) + x(r, 2) * y(2, c) +
                      (c == 3 ? x(r, 3) : 0.0);
    o.row(3) << 0.0, 0.0, 0.0, 1.0;
}

/// A pair set with few pairs per body is cheaper to test pair by pair than to sweep.
bool sweepPays(const PairSet& pairs)
{
    return pairs.size() > 4 * pairs.bodies().size();
}

bool boxesOverlap(const WorldScratch& s, BodyIndex a, BodyIndex b)
{
    // Axis by axis, stopping at the first separating one (most pairs of a query are apart on
    // the first or second axis; the array form compared all six bounds every time).
    const double* minA = s.boxMin[a].data();
    const double* maxA = s.boxMax[a].data();
    const double* minB = s.boxMin[b].data();
    const double* maxB = s.boxMax[b].data();
    return minA[0] <= maxB[0] && minB[0] <= maxA[0] && minA[1] <= maxB[1] &&
           minB[1] <= maxA[1] && minA[2] <= maxB[2] && minB[2] <= maxA[2];
}

double boxGap(const WorldScratch& s, BodyIndex a, BodyIndex b)
{
    const Eigen::Vector3d gap = (s.boxMin[a] - s.boxMax[b])
                                    .cwiseMax(s.boxMin[b] - s.boxMax[a])
                                    .cwiseMax(Eigen::Vector3d::Zero());
    return gap.norm();
}

/// Calls `visit(a, b)` for each pair of `pairs` whose grown boxes overlap, in no particular
/// order, until it returns false.
template <class Visit>
void forEachOverlappingPair(const PairSet& pairs, WorldScratch& s, Visit&& visit)
{
    if (!sweepPays(pairs))
    {
        for (const BodyPair& pair : pairs.pairs())
            if (boxesOverlap(s, pair.first, pair.second) && !visit(pair.first, pair.second))
                return;
        return;
    }
    sweepAndPrune(pairs.bodies(), s.boxMin, s.boxMax, s.order,
                  [&](BodyIndex a, BodyIndex b)
                  { return !pairs.contains(a, b) || visit(std::min(a, b), std::max(a, b)); });
}

} // namespace

Pose CollisionWorld::bodyPose(BodyIndex index, const model::RobotData& data,
                              const std::vector<Pose>* objectPoses) const
{
    const Body& body = bodies_[index];
    if (body.node != model::kNoIndex)
        return body.poseIsIdentity ? data.globalPose(body.node)
                                   : data.globalPose(body.node) * body.pose;
    if (body.kind == BodyKind::Object && objectPoses)
        return (*objectPoses)[body.objectSlot];
    return body.pose;
}

void CollisionWorld::checkQuery(const model::RobotData& data, const WorldQueryScope& scope) const
{
    if (robot_ && data.globalPoses.size() != robot_->numberOfNodes())
        throw Exception("collision world query: expected a RobotData of robot '" + robot_->name() +
                        "' with " + std::to_string(robot_->numberOfNodes()) + " node poses, got " +
                        std::to_string(data.globalPoses.size()));
    if (scope.objectPoses && scope.objectPoses->size() != objectBodies_.size())
        throw Exception("collision world query: expected " + std::to_string(objectBodies_.size()) +
                        " object poses, got " + std::to_string(scope.objectPoses->size()));
    if (scope.pairs && scope.pairs->worldBodies() != bodies_.size())
        throw Exception("collision world query: expected a pair set of this world (" +
                        std::to_string(bodies_.size()) + " bodies), got one made for " +
                        std::to_string(scope.pairs->worldBodies()) + " bodies");
}

void CollisionWorld::placeBodies(const PairSet& pairs, const model::RobotData& data,
                                 const std::vector<Pose>* objectPoses, double grow,
                                 WorldScratch& s) const
{
    const std::size_t n = bodies_.size();
    if (s.poses.size() < n)
    {
        s.poses.resize(n);
        s.boxMin.resize(n);
        s.boxMax.resize(n);
    }
    for (BodyIndex index : pairs.bodies())
    {
        const Body& body = bodies_[index];
        Pose& pose = s.poses[index];
        if (body.node != model::kNoIndex && !body.poseIsIdentity)
            composeRigid(data.globalPose(body.node), body.pose, pose);
        else
            pose = bodyPose(index, data, objectPoses);
        // The box of the local box's corners: centre mapped, half extents through |R| (written
        // out: Eigen's products of 4x4 blocks are not unrolled, and this runs for every body of
        // every query).
        const Eigen::Matrix4d& m = pose.matrix();
        double centreLocal[3], halfLocal[3];
        for (int k = 0; k < 3; ++k)
        {
            const double lo = static_cast<double>(body.localBounds.min[k]);
            const double hi = static_cast<double>(body.localBounds.max[k]);
            centreLocal[k] = 0.5 * (lo + hi);
            halfLocal[k] = 0.5 * (hi - lo);
        }
        const double slack = grow + kBoxSlack;
        for (int r = 0; r < 3; ++r)
        {
            const double centre = m(r, 0) * centreLocal[0] + m(r, 1) * centreLocal[1] +
                                  m(r, 2) * centreLocal[2] + m(r, 3);
            const double half = std::abs(m(r, 0)) * halfLocal[0] +
                                std::abs(m(r, 1)) * halfLocal[1] +
                                std::abs(m(r, 2)) * halfLocal[2] + slack;
            s.boxMin[index][r] = centre - half;
            s.boxMax[index][r] = centre + half;
        }
    }
}

WorldCollisionResult CollisionWorld::collide(const model::RobotData& data,
                                             const WorldCollisionRequest& request,
                                             WorldScratch& scratch) const
{
    checkQuery(data, request.scope);
    if (!(request.securityMargin >= 0.0) || !std::isfinite(request.securityMargin))
        throw Exception("collision world query: expected a finite security margin >= 0, got " +
                        std::to_string(request.securityMargin));
    const PairSet& pairs = request.scope.pairs ? *request.scope.pairs : allPairs_;
    placeBodies(pairs, data, request.scope.objectPoses, request.securityMargin, scratch);

    CollisionRequest narrow;
    narrow.securityMargin = request.securityMargin;
    narrow.computeContacts = request.computeContacts;
    narrow.maxContacts = std::max<std::size_t>(1, request.maxContactsPerPair);

    WorldCollisionResult result;
    auto narrowphase = [&](BodyIndex a, BodyIndex b)
    {
        ++result.narrowphaseTests;
        return backend_->collide(*bodies_[a].model, scratch.poses[a], *bodies_[b].model,
                                 scratch.poses[b], narrow);
    };
    auto record = [&](BodyIndex a, BodyIndex b, CollisionResult& hit)
    {
        scratch.rememberHit({a, b});
        result.collision = true;
        result.pairs.emplace_back(a, b);
        if (request.computeContacts)
            result.contacts.push_back({{a, b}, std::move(hit.contacts)});
    };
    // The recent hits first; those tried and missed are skipped by the broadphase below.
    std::array<BodyPair, WorldScratch::kRecentHits> tried;
    std::size_t triedCount = 0;
    if (request.stopAtFirst)
        for (std::size_t i = 0; i < scratch.recentCount; ++i)
        {
            const BodyPair pair = scratch.recentHits[i];
            if (pair.second >= bodies_.size() || !pairs.contains(pair.first, pair.second) ||
                !boxesOverlap(scratch, pair.first, pair.second))
                continue;
            CollisionResult hit = narrowphase(pair.first, pair.second);
            if (hit.collision)
            {
                record(pair.first, pair.second, hit);
                return result;
            }
            tried[triedCount++] = pair;
        }
    auto triedAlready = [&](const BodyPair& pair)
    {
        for (std::size_t i = 0; i < triedCount; ++i)
            if (tried[i] == pair)
                return true;
        return false;
    };
    forEachOverlappingPair(pairs, scratch,
                           [&](BodyIndex a, BodyIndex b)
                           {
                               if (triedCount != 0 && triedAlready({a, b}))
                                   return true;
                               CollisionResult hit = narrowphase(a, b);
                               if (!hit.collision)
                                   return true;
                               record(a, b, hit);
                               return !request.stopAtFirst;
                           });
    // Sorted by pair; contacts[i] belongs to pairs[i] before and after.
    std::sort(result.pairs.begin(), result.pairs.end());
    std::sort(result.contacts.begin(), result.contacts.end(),
              [](const PairContacts& x, const PairContacts& y) { return x.pair < y.pair; });
    return result;
}

WorldDistanceResult CollisionWorld::distance(const model::RobotData& data,
                                             const WorldDistanceRequest& request,
                                             WorldScratch& scratch) const
{
    checkQuery(data, request.scope);
    if (std::isnan(request.upperBound) || request.upperBound < 0.0)
        throw Exception("collision world query: expected an upper bound >= 0, got " +
                        std::to_string(request.upperBound));
    const PairSet& pairs = request.scope.pairs ? *request.scope.pairs : allPairs_;
    placeBodies(pairs, data, request.scope.objectPoses, 0.0, scratch);

    // Nearest boxes first: the best distance drops early, and every pair whose boxes are
    // farther apart than it is skipped (a box gap never exceeds the distance it bounds).
    scratch.candidates.clear();
    for (const BodyPair& pair : pairs.pairs())
    {
        const double gap = boxGap(scratch, pair.first, pair.second);
        if (gap < request.upperBound)
            scratch.candidates.push_back({gap, pair});
    }
    std::sort(scratch.candidates.begin(), scratch.candidates.end(),
              [](const WorldScratch::Candidate& x, const WorldScratch::Candidate& y)
              { return x.gap < y.gap || (x.gap == y.gap && x.pair < y.pair); });

    WorldDistanceResult result;
    double best = request.upperBound;
    for (const WorldScratch::Candidate& candidate : scratch.candidates)
    {
        if (candidate.gap >= best)
            break;
        const BodyIndex a = candidate.pair.first;
        const BodyIndex b = candidate.pair.second;
        DistanceRequest narrow;
        narrow.upperBound = best;
        ++result.narrowphaseTests;
        const DistanceResult d = backend_->distance(*bodies_[a].model, scratch.poses[a],
                                                    *bodies_[b].model, scratch.poses[b], narrow);
        if (d.distance < best)
        {
            best = d.distance;
            result.distance = d.distance;
            result.pair = candidate.pair;
            result.pointOnFirst = d.pointOnA;
            result.pointOnSecond = d.pointOnB;
            if (best <= 0.0)
                break;
        }
    }
    return result;
}

bool CollisionWorld::inCollision(const model::RobotData& data, const PairSet* pairs,
                                 WorldScratch& scratch) const
{
    WorldCollisionRequest request;
    request.scope.pairs = pairs;
    return collide(data, request, scratch).collision;
}

// The convenience overloads reuse one scratch per thread: no allocation after the first query,
// and no sharing between threads.
namespace
{
WorldScratch& threadScratch()
{
    thread_local WorldScratch scratch;
    return scratch;
}
} // namespace

WorldCollisionResult CollisionWorld::collide(const model::RobotData& data,
                                             const WorldCollisionRequest& request) const
{
    return collide(data, request, threadScratch());
}

bool CollisionWorld::inCollision(const model::RobotData& data, const PairSet* pairs) const
{
    return inCollision(data, pairs, threadScratch());
}

WorldDistanceResult CollisionWorld::distance(const model::RobotData& data,
                                             const WorldDistanceRequest& request) const
{
    return distance(data, request, threadScratch());
}

} // namespace simox::collision
