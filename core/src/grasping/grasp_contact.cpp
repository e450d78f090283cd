#include <simox/grasping/grasp_contact.hpp>

namespace simox::grasping
{

GraspContact toGraspContact(const ContactInfo& contact, const Pose& objectPose)
{
    GraspContact result;
    result.position = contact.contactPointObstacleLocal;
    const Eigen::Vector3d approachLocal = objectPose.linear().transpose() * contact.approachDirectionGlobal;
    const Eigen::Vector3d outwards = contact.contactPointFingerLocal - contact.contactPointObstacleLocal;
    if (outwards.norm() > 1e-9)
        result.normal = outwards.normalized();
    else if (approachLocal.norm() > 0.0)
        result.normal = -approachLocal.normalized();
    const Eigen::Vector3d inwards = contact.contactPointObstacleGlobal - contact.contactPointFingerGlobal;
    if (inwards.norm() > 1e-9 && contact.approachDirectionGlobal.norm() > 0.0)
        result.force = inwards.normalized().dot(contact.approachDirectionGlobal.normalized());
    return result;
}

std::vector<GraspContact> toGraspContacts(const std::vector<ContactInfo>& contacts,
                                          const Pose& objectPose)
{
    std::vector<GraspContact> result;
    result.reserve(contacts.size());
    for (const ContactInfo& c : contacts)
        result.push_back(toGraspContact(c, objectPose));
    return result;
}

} // namespace simox::grasping
