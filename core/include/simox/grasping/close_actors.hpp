#pragma once
// Closing and opening an end effector's actors until they touch something, as Simox's
// EndEffector::closeActors / openActors, as functions over (hand world, data): the joint values
// land in data, the contacts in the result. Const on the world, so threads close hands at once.

#include <simox/collision/collision_world.hpp>
#include <simox/core/export.hpp>
#include <simox/grasping/contact_info.hpp>
#include <simox/grasping/hand_world.hpp>
#include <simox/model/robot_data.hpp>

#include <Eigen/Core>

#include <vector>

namespace simox::grasping
{

enum class ActorMotion
{
    Close, ///< along each joint's direction
    Open   ///< against it
};

struct CloseActorsRequest
{
    /// One step of a joint: stepSize * direction (rad, or mm for prismatic joints); finite, > 0.
    double stepSize = 0.02;
    ActorMotion motion = ActorMotion::Close;
    /// Poses of the targets by index; null: where they were added. Size: numberOfTargets().
    const std::vector<Pose>* targetPoses = nullptr;
    /// Skip the collision queries that a measured clearance answers (meant to give the same
    /// joint values and contacts with fewer queries; docs/grasping.md). Off by default until
    /// tests/grasping/test_close_actors_clearance.cpp has been run against it.
    bool useClearance = false;
};

struct CloseActorsResult
{
    /// One per (finger part, target), in the order found.
    std::vector<ContactInfo> contacts;
    /// Runs of the loop (a run that took more than two rounds is repeated from where it ended).
    int runs = 0;
    /// Collision queries made (for benchmarks).
    std::size_t collisionQueries = 0;
    /// Distance queries made: a measured clearance answers the collision queries of the steps
    /// that cannot close it (HandWorld::Reach), so those are not made; the contacts and joint
    /// values are the same as with every query made.
    std::size_t distanceQueries = 0;
};

/// Steps every moving joint of every actor, one joint at a time, and after each step tests the
/// joint's actor against the targets (bodies whose considerCollisions is not None; these hits
/// are the contacts), the other actors (Actors bit) and the statics (Static bit). A collision
/// undoes the step and blocks the joint; the last step ends exactly on the joint limit; a
/// limitless joint stops after a full turn. A run that needed more than two rounds is repeated
/// from the reached pose, since blocked fingers may be free by then. `data` describes
/// hand.model(). Throws simox::Exception for a bad step size, a data of another size or target
/// poses of the wrong count.
SIMOX_CORE_EXPORT CloseActorsResult moveActors(const HandWorld& hand, model::RobotData& data,
                                               const CloseActorsRequest& request,
                                               collision::WorldScratch& scratch);

/// moveActors with ActorMotion::Close.
SIMOX_CORE_EXPORT CloseActorsResult closeActors(const HandWorld& hand, model::RobotData& data,
                                                double stepSize, collision::WorldScratch& scratch);
/// moveActors with ActorMotion::Open: opens until a limit or a collision (Simox's openActors).
SIMOX_CORE_EXPORT CloseActorsResult openActors(const HandWorld& hand, model::RobotData& data,
                                               double stepSize, collision::WorldScratch& scratch);

/// Moves every actor joint of the end effector to its opening limit, without collision checks
/// (the lower limit for a joint that closes upwards, the upper one otherwise).
SIMOX_CORE_EXPORT void openActorsToLimits(const model::RobotModel& model,
                                          const model::EndEffectorSpec& eef,
                                          model::RobotData& data);

/// Adds a contact for each static part of the hand within `maxDistance` (mm) of target
/// `target`, with `approachDirection` (the direction the hand moves towards the object; made a
/// unit vector) as its approach direction; a static part that already has a contact with the
/// target is skipped.
SIMOX_CORE_EXPORT void addStaticPartContacts(const HandWorld& hand, const model::RobotData& data,
                                             std::size_t target,
                                             const Eigen::Vector3d& approachDirection,
                                             std::vector<ContactInfo>& contacts,
                                             double maxDistance = 3.0,
                                             const std::vector<Pose>* targetPoses = nullptr);

} // namespace simox::grasping
