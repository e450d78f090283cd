#pragma once
// A contact as the quality measures see it: a point on the object's surface and its normal, in
// the object's frame. Made from a closed hand's ContactInfo by graspContacts().

#include <simox/core/export.hpp>
#include <simox/grasping/contact_info.hpp>
#include <simox/math/pose.hpp>

#include <Eigen/Core>

#include <vector>

namespace simox::grasping
{

struct GraspContact
{
    /// On the object's surface, in the object's frame (mm).
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Unit normal pointing out of the object (the finger pushes along -normal).
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    /// How squarely the finger pushes: the cosine between its approach direction and -normal
    /// (1: straight into the object, <= 0: not into it).
    double force = 1.0;
};

/// Simox's conversion (GraspQualityMeasureWrenchSpace::setContactPoints): the object point,
/// the normal from the object point towards the finger point, and as force the cosine between
/// (object point - finger point) and the approach direction. Where the two points coincide the
/// normal is minus the approach direction. `objectPose`: the object's world pose.
SIMOX_CORE_EXPORT GraspContact toGraspContact(const ContactInfo& contact, const Pose& objectPose);
SIMOX_CORE_EXPORT std::vector<GraspContact> toGraspContacts(const std::vector<ContactInfo>& contacts,
                                                            const Pose& objectPose);

} // namespace simox::grasping
