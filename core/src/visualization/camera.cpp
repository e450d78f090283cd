#include <simox/visualization/camera.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>

namespace simox::visualization
{

Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& center, const Eigen::Vector3d& up)
{
    const Eigen::Vector3d forward = center - eye;
    if (!eye.allFinite() || !center.allFinite() || forward.norm() < 1e-9)
        throw simox::Exception("camera: eye and center must be finite and distinct");
    const Eigen::Vector3d z = forward.normalized();
    Eigen::Vector3d upDir = up;
    // Looking straight along `up`: any perpendicular up will do; prefer +y, then +x.
    if (upDir.cross(z).norm() < 1e-6)
        upDir = std::abs(z.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d x = z.cross(upDir).normalized(); // right in the image
    const Eigen::Vector3d y = z.cross(x);                  // down in the image
    Camera camera;
    camera.pose.linear().col(0) = x;
    camera.pose.linear().col(1) = y;
    camera.pose.linear().col(2) = z;
    camera.pose.translation() = eye;
    return camera;
}

Camera frameBox(const Eigen::AlignedBox3d& box, double aspect, const Eigen::Vector3d& direction,
                double verticalFieldOfViewDegrees)
{
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 500.0; // an empty scene: look at the origin from half a metre
    if (!box.isEmpty())
    {
        center = box.center();
        radius = std::max(0.5 * box.diagonal().norm(), 1.0);
    }
    const double tanVertical = std::tan(0.5 * verticalFieldOfViewDegrees * M_PI / 180.0);
    const double tanHorizontal = tanVertical * std::max(aspect, 1e-3);
    const Eigen::Vector3d dir =
        direction.norm() > 1e-9 ? direction.normalized() : Eigen::Vector3d(1, -0.8, 0.6).normalized();
    // Orientation first (camera at unit distance), then the nearest distance at which every box
    // corner projects inside the image: tighter than fitting the bounding sphere.
    Camera camera = lookAt(center + dir, center, Eigen::Vector3d::UnitZ());
    double distance = 0.0;
    for (int corner = 0; corner < 8 && !box.isEmpty(); ++corner)
    {
        const Eigen::Vector3d offset =
            camera.pose.linear().transpose() * (box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) - center);
        // The corner's depth is distance + offset.z(); it must see |x| / depth <= tan(half angle).
        distance = std::max({distance, std::abs(offset.x()) / tanHorizontal - offset.z(),
                             std::abs(offset.y()) / tanVertical - offset.z(), 0.1 * radius - offset.z()});
    }
    distance = std::max(distance * 1.05, box.isEmpty() ? 2.0 * radius : radius * 0.5);
    camera.pose.translation() = center + distance * dir;
    camera.verticalFieldOfViewDegrees = verticalFieldOfViewDegrees;
    camera.nearPlane = std::max(1.0, distance - 2.0 * radius);
    camera.farPlane = distance + 2.0 * radius;
    return camera;
}

bool project(const Camera& camera, int width, int height, const Eigen::Vector3d& world, Eigen::Vector2d& pixel)
{
    const Eigen::Vector3d local = camera.pose.inverse() * world;
    if (local.z() <= 1e-9)
        return false;
    const double focal = 0.5 * height / std::tan(0.5 * camera.verticalFieldOfViewDegrees * M_PI / 180.0);
    pixel.x() = 0.5 * width + focal * local.x() / local.z();
    pixel.y() = 0.5 * height + focal * local.y() / local.z();
    return true;
}

} // namespace simox::visualization
