#pragma once
// Object descriptions -> Simox object XML (spec sections 6, 7). Each piece is its own function
// so that other writers (scenes, grasp planners saving their results) compose them.

#include <simox/core/export.hpp>
#include <simox/io/object_spec.hpp>

#include <string>

namespace simox::io
{

/// A whole object file: the XML declaration and the object's element.
SIMOX_CORE_EXPORT std::string writeObjectDocument(const ObjectSpec& object);
/// The <ManipulationObject>/<Obstacle> element of `object` (by its kind; an obstacle has no
/// grasp sets), each line prefixed by `indent`.
SIMOX_CORE_EXPORT std::string writeObject(const ObjectSpec& object, const std::string& indent = "");
/// One <GraspSet> (grasps as Matrix4x4 with c1..c4, configurations in radian).
SIMOX_CORE_EXPORT std::string writeGraspSet(const GraspSetSpec& set, const std::string& indent = "");

} // namespace simox::io
