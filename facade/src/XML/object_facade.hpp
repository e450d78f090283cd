#pragma once
// Object descriptions <-> the facade's Obstacle / ManipulationObject. Internal to the library.

#include <simox/io/object_spec.hpp>

#include <VirtualRobot/VirtualRobot.h>

#include <simox/core/diagnostics.hpp>

namespace VirtualRobot::xmlio
{

using simox::io::GraspSetSpec;
using simox::io::GraspSpec;
using simox::io::ObjectKind;
using simox::io::ObjectSpec;

/// Builds the facade object of a finished description (meshes loaded). Geometry declarations
/// are remembered (object_geometry_sources.hpp) so that saving refers to the same files.
ObstaclePtr makeObstacle(const ObjectSpec& object);
ManipulationObjectPtr makeManipulationObject(const ObjectSpec& object);

/// The description of a facade object, for writing. Geometry without a known declaration is
/// written from the object's primitives if it has some, otherwise left out with a warning.
ObjectSpec describeObject(const Obstacle& object, const simox::WarningSink& warnings);

} // namespace VirtualRobot::xmlio
