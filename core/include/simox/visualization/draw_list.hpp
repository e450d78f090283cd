#pragma once

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>

#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace simox::visualization
{

/// How a mesh is drawn.
enum class MeshStyle
{
    Shaded,   ///< filled triangles with the mesh's materials (or the item's colour), lit
    Wireframe ///< triangle edges only (the CollisionData look)
};

/// One mesh placed in the world (mm).
struct MeshItem
{
    std::shared_ptr<const geometry::TriMesh> mesh;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    /// Overrides the mesh's own materials when set.
    std::optional<geometry::Color> color;
    MeshStyle style = MeshStyle::Shaded;
    /// What this mesh belongs to ("DemoArm/Shoulder1", "Cup"), for pick lists and debugging.
    std::string name;
};

/// A coordinate frame drawn as three axes (x red, y green, z blue), `length` mm long.
struct FrameItem
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double length = 100.0;
    std::string label;
};

/// A sphere marker: contact points, TCP targets, tree vertices.
struct PointItem
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double radius = 5.0; ///< mm
    geometry::Color color{1.0f, 0.0f, 0.0f, 1.0f};
};

/// A polyline: paths and TCP traces (`strip`), or independent segments (RRT tree edges).
struct LineItem
{
    std::vector<Eigen::Vector3d> points;
    /// true: points[0]-points[1]-points[2]...; false: segments (points[0],points[1]), (points[2],points[3]), ...
    bool strip = true;
    double width = 2.0; ///< pixels
    geometry::Color color{0.0f, 0.0f, 1.0f, 1.0f};
};

/// Everything a backend draws for one picture, in world coordinates (mm).
///
/// Backend-neutral and plain data: scene builders (addRobot, addScene, ...) fill it, backends
/// (osg, coin) turn it into their scene graphs. Meshes are shared, never copied. New kinds of
/// content (reachability maps, planner trees) are expressed with these items, so adding them
/// needs no backend change.
struct SIMOX_CORE_EXPORT DrawList
{
    std::vector<MeshItem> meshes;
    std::vector<FrameItem> frames;
    std::vector<PointItem> points;
    std::vector<LineItem> lines;

    bool empty() const { return meshes.empty() && frames.empty() && points.empty() && lines.empty(); }
    void append(const DrawList& other);
};

/// The world-space bounding box of everything in `list` (meshes by their transformed vertices,
/// frames by their axis tips, points by their spheres). Empty (min > max) when `list` is.
SIMOX_CORE_EXPORT Eigen::AlignedBox3d bounds(const DrawList& list);

} // namespace simox::visualization
