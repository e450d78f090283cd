#pragma once
// One contact between a hand and an object found while closing the hand (Simox's
// EndEffector::ContactInfo, with indices instead of the facade's objects).

#include <simox/model/types.hpp>

#include <Eigen/Core>

#include <cstddef>
#include <limits>

namespace simox::grasping
{

/// ContactInfo::actor of a contact of a static part (palm) of the hand.
inline constexpr std::size_t kStaticPart = std::numeric_limits<std::size_t>::max();

struct ContactInfo
{
    /// Index of the actor in EndEffectorSpec::actors, or kStaticPart.
    std::size_t actor = kStaticPart;
    /// The node whose geometry touches the object (the finger part, or the static part).
    model::NodeIndex link = model::kNoIndex;
    /// The joint that was blocked; kNoIndex for a static part.
    model::NodeIndex joint = model::kNoIndex;
    /// Index of the object among the hand world's targets.
    std::size_t target = 0;
    /// Distance between the closest points (mm), measured with the blocked step undone, so
    /// small and positive.
    double distance = 0.0;
    /// The closest points on the finger and on the object, in the world frame (mm)...
    Eigen::Vector3d contactPointFingerGlobal = Eigen::Vector3d::Zero();
    Eigen::Vector3d contactPointObstacleGlobal = Eigen::Vector3d::Zero();
    /// ...and both in the *object's* frame, as Simox (the finger point too).
    Eigen::Vector3d contactPointFingerLocal = Eigen::Vector3d::Zero();
    Eigen::Vector3d contactPointObstacleLocal = Eigen::Vector3d::Zero();
    /// Unit direction in which the finger point moves with one more closing step (for a static
    /// part: the approach direction given to addStaticPartContacts); zero when it does not move.
    Eigen::Vector3d approachDirectionGlobal = Eigen::Vector3d::Zero();
};

} // namespace simox::grasping
