#pragma once
// Requests and results of the collision world's queries (one request in, one result out, as
// FCL's collision_request.h / distance_request.h).

#include <simox/collision/allowed_collision_matrix.hpp>
#include <simox/collision/collision_backend.hpp>
#include <simox/math/pose.hpp>

#include <Eigen/Core>

#include <limits>
#include <utility>
#include <vector>

namespace simox::collision
{

class PairSet;

using BodyPair = std::pair<BodyIndex, BodyIndex>; ///< first < second

/// What a query checks and where the world's movable objects are.
struct WorldQueryScope
{
    /// The pairs to check; null: every checked pair of the world (CollisionWorld::allPairs()).
    const PairSet* pairs = nullptr;
    /// Poses of the world's movable objects, by object slot (CollisionWorld::objectSlot);
    /// null: each object at the pose it was added with. Size: CollisionWorld::numberOfObjects().
    const std::vector<Pose>* objectPoses = nullptr;
};

struct WorldCollisionRequest
{
    WorldQueryScope scope;
    /// Stop at the first colliding pair (the planners' question); false lists every pair.
    bool stopAtFirst = true;
    /// Fill WorldCollisionResult::contacts (up to maxContactsPerPair per colliding pair).
    bool computeContacts = false;
    std::size_t maxContactsPerPair = 1;
    /// Bodies closer than this (mm) count as colliding.
    double securityMargin = 0.0;
};

struct PairContacts
{
    BodyPair pair;
    std::vector<Contact> contacts; ///< world frame, normals from pair.first towards pair.second
};

struct WorldCollisionResult
{
    bool collision = false;
    /// The colliding pairs found, sorted (one when the query stopped at the first).
    std::vector<BodyPair> pairs;
    /// One entry per colliding pair when contacts were requested.
    std::vector<PairContacts> contacts;
    /// How many pairs reached the narrowphase (for tests and benchmarks).
    std::size_t narrowphaseTests = 0;
};

struct WorldDistanceRequest
{
    WorldQueryScope scope;
    /// Pairs known to be farther apart than this (mm) are not refined: the result is then
    /// "at least upperBound" (distance = infinity, no pair) when every pair is.
    double upperBound = std::numeric_limits<double>::infinity();
};

struct WorldDistanceResult
{
    /// Minimum distance over the pairs (mm), 0 when some pair touches or overlaps, infinity
    /// when there is no pair (or none within the upper bound).
    double distance = std::numeric_limits<double>::infinity();
    BodyPair pair{0, 0};
    /// Witness points on pair.first and pair.second (world frame, mm).
    Eigen::Vector3d pointOnFirst = Eigen::Vector3d::Zero();
    Eigen::Vector3d pointOnSecond = Eigen::Vector3d::Zero();
    std::size_t narrowphaseTests = 0;

    bool found() const { return distance < std::numeric_limits<double>::infinity(); }
};

} // namespace simox::collision
