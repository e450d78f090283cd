#pragma once
// What a Simox object element declares (<ManipulationObject>, <Obstacle>, <GraspSet>; spec
// sections 6, 7), as plain data: what the object reader returns and the object writer takes.
// The facade builds its Obstacle / ManipulationObject from a finished description.

#include <simox/core/export.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/end_effector_spec.hpp>
#include <simox/model/geometry_spec.hpp>
#include <simox/model/physics.hpp>

#include <optional>
#include <string>
#include <vector>

namespace simox::io
{

enum class ObjectKind
{
    Obstacle,
    ManipulationObject
};

/// The exact root tag of an object file ("Obstacle" / "ManipulationObject").
SIMOX_CORE_EXPORT const char* rootTagOf(ObjectKind kind);

/// One <Grasp> (spec 7).
struct GraspSpec
{
    std::string name;
    std::string creation;
    std::string preshape;
    double quality = 0.0;
    /// The object's pose in the TCP frame: G_tcp^-1 * G_object.
    Pose objectInTcp = Pose::Identity();
    /// The hand joint values of the grasp (<Configuration>), if given.
    std::optional<model::ConfigurationSpec> configuration;
};

/// One <GraspSet name RobotType EndEffector> (spec 7).
struct GraspSetSpec
{
    std::string name;
    std::string robotType;
    std::string endEffector;
    std::vector<GraspSpec> grasps;
};

/// Everything an object element declares (spec 6); the readers return it with meshes loaded.
struct ObjectSpec
{
    ObjectKind kind = ObjectKind::Obstacle;
    std::string name;
    model::GeometrySpec visualization;
    /// When visualization.useAsCollisionModel is set this mirrors the visual (same mesh).
    model::GeometrySpec collision;
    model::Physics physics;
    /// <GlobalPose>; identity when absent.
    Pose globalPose = Pose::Identity();
    std::vector<GraspSetSpec> graspSets;
    /// The object file this object was read from ("" for inline objects and strings).
    std::string filename;
    /// Where the object was defined (for messages about it after parsing).
    std::string sourceFile;
    int sourceLine = 0;
};

} // namespace simox::io
