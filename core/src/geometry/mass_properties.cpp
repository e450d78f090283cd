#include <simox/geometry/mass_properties.hpp>

namespace simox::geometry
{

Eigen::Vector3f boundingBoxCenter(const TriMesh& mesh)
{
    const AxisAlignedBox box = computeAABB(mesh);
    return box.empty() ? Eigen::Vector3f::Zero() : box.center();
}

Eigen::Matrix3f boxInertia(float massKg, const AxisAlignedBox& boxMm)
{
    const Eigen::Vector3d l = boxMm.extents().cast<double>() / 1000.0; // edge lengths in m
    const double m = massKg;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    inertia(0, 0) = m * (l.y() * l.y() + l.z() * l.z()) / 12.0;
    inertia(1, 1) = m * (l.x() * l.x() + l.z() * l.z()) / 12.0;
    inertia(2, 2) = m * (l.x() * l.x() + l.y() * l.y()) / 12.0;
    return inertia.cast<float>();
}

Eigen::Matrix3f defaultInertia(float massKg, const TriMesh* mesh)
{
    if (!(massKg > 0.0f))
        return Eigen::Matrix3f::Identity();
    if (mesh == nullptr || mesh->empty())
        return 0.01f * massKg * Eigen::Matrix3f::Identity();
    return boxInertia(massKg, computeAABB(*mesh));
}

} // namespace simox::geometry
