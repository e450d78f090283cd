#include <simox/collision/plane_contacts.hpp>
#include <simox/core/exception.hpp>

#include <cmath>

namespace simox::collision
{

std::vector<Contact> planeContacts(const geometry::TriMesh& mesh, const Pose& pose,
                                   const Eigen::Vector3d& planePoint,
                                   const Eigen::Vector3d& planeNormal, double maxDistance)
{
    if (std::abs(planeNormal.norm() - 1.0) > 1e-6 || !planePoint.allFinite())
        throw Exception("planeContacts: expected a finite plane with a unit normal, got normal (" +
                        std::to_string(planeNormal.x()) + ", " + std::to_string(planeNormal.y()) +
                        ", " + std::to_string(planeNormal.z()) + ")");
    if (std::isnan(maxDistance))
        throw Exception("planeContacts: expected a maximum distance, got NaN");
    std::vector<Contact> contacts;
    for (const Eigen::Vector3f& vertex : mesh.vertices)
    {
        const Eigen::Vector3d world = pose * vertex.cast<double>();
        const double above = planeNormal.dot(world - planePoint);
        if (above > maxDistance)
            continue;
        Contact contact;
        contact.position = world;
        contact.normal = planeNormal;
        contact.penetrationDepth = above < 0.0 ? -above : 0.0;
        contacts.push_back(contact);
    }
    return contacts;
}

} // namespace simox::collision
