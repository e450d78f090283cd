#pragma once
// From the model (mm, Simox XML's <Physics>) to a physics WorldSpec (SI), and back: the one place
// where units are converted for the physics engines.

#include <simox/core/export.hpp>
#include <simox/io/object_spec.hpp>
#include <simox/io/scene_spec.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>
#include <simox/physics/physics_engine.hpp>
#include <simox/physics/world_spec.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::physics
{

/// mm <-> m for poses.
SIMOX_CORE_EXPORT Pose toMetres(const Pose& poseMm);
SIMOX_CORE_EXPORT Pose toMillimetres(const Pose& poseM);

struct SceneWorldOptions
{
    double timeStep = 0.001; ///< s
    bool floor = true;
    double floorHeightMm = 0.0;
    double floorFriction = 1.0;
    /// Friction of bodies whose <Physics> gives none.
    double defaultFriction = 0.5;
    /// Robot roots are static (fixed to the world at their global pose).
    bool fixedRobotBase = true;
    /// Links of one robot collide with each other (joint-connected links never do).
    bool selfCollision = false;
    /// Mass (kg) of a moving robot link whose <Physics> gives none (or 0) and is not marked
    /// Dynamic: the link must have some mass to be simulated. Reported in the warnings.
    double defaultLinkMassKg = 0.1;
};

/// Where a robot's nodes and joints went in the world.
struct RobotBodies
{
    std::string name;
    std::shared_ptr<const model::RobotModel> model;
    /// Per node: the body it is part of.
    std::vector<int> nodeBody;
    /// Per node: its frame in the frame of its body (m).
    std::vector<Pose> nodeInBody;
    /// Per joint value (q index): the world joint (-1 for none).
    std::vector<int> qJoint;
    /// The robot's base pose (mm), for the readback of a fixed base.
    Pose basePose = Pose::Identity();
};

struct SIMOX_CORE_EXPORT SceneWorld
{
    WorldSpec spec;
    std::vector<RobotBodies> robots;
    /// What was assumed (default masses), one line each, naming the node.
    std::vector<std::string> warnings;

    /// The robot's joint values (rad, mm) and node poses (mm) in `state`.
    model::RobotData robotData(std::size_t robot, const WorldState& state) const;
    /// The joint value of world joint `joint` in the model's units (rad or mm).
    double jointValueInModelUnits(int joint, double siValue) const;
    double jointValueToSi(int joint, double modelValue) const;
};

/// Appends one object as a body (static for obstacles and for objects without mass, unless its
/// <SimulationType> says otherwise). Returns the body index.
SIMOX_CORE_EXPORT int addObject(SceneWorld& world, const io::ObjectSpec& object,
                                const SceneWorldOptions& options);
/// Appends a robot in the configuration `data` (poses current; basePose in the world, mm): a body
/// for its root and for every moving node (with the fixed nodes below it merged in), a joint for
/// every moving node. Returns the index into world.robots.
SIMOX_CORE_EXPORT std::size_t addRobot(SceneWorld& world, const std::string& name,
                                       std::shared_ptr<const model::RobotModel> model,
                                       const model::RobotData& data,
                                       const SceneWorldOptions& options);
/// A world of the scene: its robots in their initConfig at their global poses, its obstacles and
/// manipulation objects, and the floor.
SIMOX_CORE_EXPORT SceneWorld buildSceneWorld(const io::SceneSpec& scene,
                                             const SceneWorldOptions& options);

} // namespace simox::physics
