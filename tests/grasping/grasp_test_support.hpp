#pragma once
// Hands and objects for the grasping tests: a hand world of one object, the object placed in
// front of the open hand, and contacts compared across runs.

#include <simox/collision/collision_world.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/grasping/close_actors.hpp>
#include <simox/grasping/hand_world.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_data.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::test
{

/// The object's pose that puts it at the hand's grasp centre point, moved along the GCP's z axis
/// (its approach direction) in 1 mm steps until the open hand in `data` no longer touches it.
inline Pose placeInFrontOfHand(const grasping::HandWorld& hand, const model::RobotData& data)
{
    const model::NodeIndex gcp =
        hand.endEffector().gcp != model::kNoIndex ? hand.endEffector().gcp : hand.endEffector().tcp;
    const Pose atGcp = data.globalPose(gcp);
    collision::WorldCollisionRequest request;
    request.scope.pairs = &hand.handAgainstTargets();
    std::vector<Pose> poses(1);
    request.scope.objectPoses = &poses;
    for (int mm = 0; mm < 1000; ++mm)
    {
        poses[0] = atGcp * math::translation(Eigen::Vector3d(0, 0, mm));
        if (!hand.world().collide(data, request).collision)
            return poses[0];
    }
    return poses[0];
}

} // namespace simox::test
