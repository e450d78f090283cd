#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/plugin/guarded_call.hpp>
#include <string>
#include <vector>

namespace simox::visualization
{

/// One mesh to draw, placed in the world (mm) and drawn in one colour.
struct RenderItem
{
    std::shared_ptr<const geometry::TriMesh> mesh;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    geometry::Color color;
};

/// A pinhole camera: `pose` maps camera to world coordinates; the camera looks along its +z
/// axis with +y pointing down in the image (the OpenCV convention).
struct Camera
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double verticalFieldOfViewDegrees = 45.0;
    double nearPlane = 10.0;    // mm
    double farPlane = 100000.0; // mm
};

/// Row-major 8-bit RGBA pixels, row 0 at the top.
struct Image
{
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

/// Plugin kind "visualization": draws meshes. Minimal on purpose (off-screen rendering for
/// tests and tools); interactive viewers extend it in their own issue.
class VisualizationBackend
{
  public:
    static constexpr const char* kPluginKind = "visualization";

    virtual ~VisualizationBackend() = default;

    virtual std::string name() const = 0;

    /// Renders `items` seen from `camera` into a width x height image.
    Image render(const std::vector<RenderItem>& items, const Camera& camera, int width, int height)
    {
        return plugin::guardedCall(kPluginKind, name(),
                                   [&] { return doRender(items, camera, width, height); });
    }

  protected:
    virtual Image doRender(const std::vector<RenderItem>& items, const Camera& camera, int width,
                           int height) = 0;
};

} // namespace simox::visualization
