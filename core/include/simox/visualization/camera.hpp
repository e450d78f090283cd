#pragma once

#include <simox/core/export.hpp>

#include <Eigen/Geometry>

namespace simox::visualization
{

/// A pinhole camera: `pose` maps camera to world coordinates; the camera looks along its +z
/// axis with +y pointing down in the image (the OpenCV convention).
struct Camera
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double verticalFieldOfViewDegrees = 45.0;
    double nearPlane = 10.0;    // mm
    double farPlane = 100000.0; // mm

    Eigen::Vector3d eye() const { return pose.translation(); }
    Eigen::Vector3d viewDirection() const { return pose.linear().col(2); }
    /// The image's up direction in the world (-y of the camera).
    Eigen::Vector3d up() const { return -pose.linear().col(1); }
};

/// A camera at `eye` looking at `center`; `up` is projected to be perpendicular to the view.
/// Throws simox::Exception when eye == center, or up is parallel to the view direction
/// and no fallback is possible.
SIMOX_CORE_EXPORT Camera lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& center,
                                const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());

/// A camera that sees all of `box` from `direction` (world, pointing from the scene to the
/// camera) with `aspect` = width / height, z up; near and far planes enclose the box.
SIMOX_CORE_EXPORT Camera frameBox(const Eigen::AlignedBox3d& box, double aspect,
                                  const Eigen::Vector3d& direction = Eigen::Vector3d(1.0, -0.8, 0.6),
                                  double verticalFieldOfViewDegrees = 45.0);

/// Projects `world` to pixel coordinates (x right, y down, origin at the top-left corner) of a
/// width x height image; returns false when the point is behind the camera.
SIMOX_CORE_EXPORT bool project(const Camera& camera, int width, int height,
                               const Eigen::Vector3d& world, Eigen::Vector2d& pixel);

} // namespace simox::visualization
