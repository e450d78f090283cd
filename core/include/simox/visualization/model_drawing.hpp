#pragma once
// Drawing a robot model at a configuration, or one mesh, into a backend-neutral DrawList. The
// manual's objects (robots, scenes, grasps) are drawn by the facade on top of these
// (<VirtualRobot/Visualization/SceneDrawing.h>).

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>
#include <simox/visualization/draw_list.hpp>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

namespace simox::visualization
{

/// Which geometry a picture shows (the manual's SceneObject::VisualizationType).
enum class GeometryKind : std::uint8_t
{
    Full,         ///< the visual meshes, shaded
    Collision,    ///< the collision meshes, shaded
    CollisionData ///< the collision meshes as wireframe (the triangles the checker sees)
};

/// "full", "collision", "colldata" (the words of `--mode`).
SIMOX_CORE_EXPORT const char* geometryKindName(GeometryKind kind);
SIMOX_CORE_EXPORT std::ostream& operator<<(std::ostream& out, GeometryKind kind);

/// What the drawing functions add.
struct DrawOptions
{
    GeometryKind mode = GeometryKind::Full;
    /// The frames the files ask for (<CoordinateAxis enable="true">).
    bool declaredFrames = true;
    /// A frame at every robot node (the viewer's "show all frames").
    bool allFrames = false;
    /// Frame length in mm for allFrames and for declared frames (times their scaling).
    double frameLength = 50.0;
};

/// The robot at `data`: one mesh item per node with geometry for the mode, named
/// "<name>/<node>" (name: the model's when empty), plus frames as `options` asks.
SIMOX_CORE_EXPORT void addRobot(DrawList& list, const model::RobotModel& model,
                                const model::RobotData& data, const DrawOptions& options = {},
                                const std::string& name = "");

/// One mesh at `pose`: shaded, or as wireframe for GeometryKind::CollisionData. Nothing for a
/// null or empty mesh.
SIMOX_CORE_EXPORT void addMesh(DrawList& list, std::shared_ptr<const geometry::TriMesh> mesh,
                               const Pose& pose, GeometryKind mode, std::string name);

} // namespace simox::visualization
