#pragma once
// Drawing planning results into a backend-neutral DrawList: the TCP trace of a path, ghost poses
// of the robot along it, the trees of PlannerData in TCP space, and configuration markers. All
// over (model, reference data, joints, tcp): a state gives the values of `joints` (in that order),
// every other joint and the base keep those of `reference`. Nothing here changes the reference;
// the manual's Saba::RrtWorkspaceVisualization draws through these functions.

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>
#include <simox/planning/path.hpp>
#include <simox/planning/planner_data.hpp>
#include <simox/planning/state_space.hpp>
#include <simox/visualization/draw_list.hpp>
#include <simox/visualization/model_drawing.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace simox::visualization
{

/// Sets `joints` of `data` to `state` (limits as data.enforceJointLimits says), updates the poses
/// and returns the global pose of `tcp`. `data` is the caller's workspace: start it from the
/// reference and reuse it for many states. Throws simox::Exception ("expected N values, got M")
/// for a state of another size than `joints`, or for a tcp that is not a node of `model`.
SIMOX_CORE_EXPORT Pose tcpPoseAt(const model::RobotModel& model, model::RobotData& data,
                                 const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
                                 const planning::State& state);

/// The TCP's global position at each state of `path` densified so that no joint-space segment is
/// longer than `maxStep` (densifyPath over jointStateSpace(model, joints), limitless joints the
/// short way round); `maxStep` <= 0: at the path's own states only. Empty for an empty path.
SIMOX_CORE_EXPORT std::vector<Eigen::Vector3d>
tcpTrace(const model::RobotModel& model, const model::RobotData& reference,
         const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
         const planning::Path& path, double maxStep = 0.05);

/// How addTcpTrace draws a path.
struct PathStyle
{
    geometry::Color lineColor{0.1f, 0.3f, 1.0f, 1.0f};
    double lineWidth = 4.0; ///< pixels
    /// Joint-space step of the densified trace (rad or mm); <= 0: straight TCP segments between
    /// the path's states.
    double maxStep = 0.05;
    /// A sphere at the TCP of each of the path's own states; <= 0: none.
    double nodeRadius = 0.0; ///< mm
    geometry::Color nodeColor{0.1f, 0.3f, 1.0f, 1.0f};
};

/// The path's TCP trace as one line strip (tcpTrace with style.maxStep), then a point item per
/// state of the path when style.nodeRadius > 0. Nothing for an empty path.
SIMOX_CORE_EXPORT void addTcpTrace(DrawList& list, const model::RobotModel& model,
                                   const model::RobotData& reference,
                                   const std::vector<model::NodeIndex>& joints, model::NodeIndex tcp,
                                   const planning::Path& path, const PathStyle& style = {});

/// How addGhosts draws the robot.
struct GhostStyle
{
    /// Every ghost mesh is drawn in this colour (overriding its materials); alpha < 1 makes it
    /// translucent in the backends.
    geometry::Color color{0.4f, 0.6f, 1.0f, 0.35f};
    /// The last ghost's colour (the goal), so that start and goal can be told apart.
    geometry::Color lastColor{0.3f, 0.8f, 0.3f, 0.5f};
    GeometryKind mode = GeometryKind::Full;
    /// Mesh names are "<name>#<k>/<node>"; empty: the model's name.
    std::string name;
};

/// The states of `path` at `count` fractions of its length (weighted metric of
/// jointStateSpace(model, joints)): t = k / (count - 1), so the first and the last state are among
/// them; count 1: the last state only. Empty for count 0 or an empty path.
SIMOX_CORE_EXPORT std::vector<planning::State>
ghostStates(const model::RobotModel& model, const std::vector<model::NodeIndex>& joints,
            const planning::Path& path, std::size_t count);

/// The robot at each of ghostStates(model, joints, path, count) (addRobot without frames, every
/// mesh in style.color, the last in style.lastColor).
SIMOX_CORE_EXPORT void addGhosts(DrawList& list, const model::RobotModel& model,
                                 const model::RobotData& reference,
                                 const std::vector<model::NodeIndex>& joints,
                                 const planning::Path& path, std::size_t count,
                                 const GhostStyle& style = {});

/// How addPlannerTree draws trees.
struct TreeStyle
{
    /// The edges' colour of tree k is lineColors[k % size] (white-grey when empty).
    std::vector<geometry::Color> lineColors{{0.5f, 0.5f, 0.5f, 1.0f}};
    double lineWidth = 1.0; ///< pixels
    /// A sphere at each vertex's TCP; <= 0: none.
    double nodeRadius = 0.0; ///< mm
    /// The vertices' colour of tree k is nodeColors[k % size] (red when empty).
    std::vector<geometry::Color> nodeColors{{1.0f, 0.0f, 0.0f, 1.0f}};
};

/// What addPlannerTree added: per drawn tree, its number of vertices and edges.
struct TreeDrawing
{
    std::size_t vertices = 0;
    std::size_t edges = 0;
};

/// The trees of `data` in TCP space: the TCP position of every vertex by tcpPoseAt, one segment
/// per edge parent -> child (a root has none: edges = vertices - roots), one LineItem of
/// segments per tree in the order of the trees' ids, then the vertex spheres when
/// style.nodeRadius > 0. `tree` >= 0 draws only that tree. Throws simox::Exception for a parent
/// index out of range (naming the vertex).
SIMOX_CORE_EXPORT TreeDrawing addPlannerTree(DrawList& list, const model::RobotModel& model,
                                             const model::RobotData& reference,
                                             const std::vector<model::NodeIndex>& joints,
                                             model::NodeIndex tcp,
                                             const planning::PlannerData& data,
                                             const TreeStyle& style = {}, int tree = -1);

/// A sphere of `radius` mm in `color` at the TCP of `state`.
SIMOX_CORE_EXPORT void addConfigurationMarker(DrawList& list, const model::RobotModel& model,
                                              const model::RobotData& reference,
                                              const std::vector<model::NodeIndex>& joints,
                                              model::NodeIndex tcp, const planning::State& state,
                                              const geometry::Color& color, double radius = 15.0);

} // namespace simox::visualization
