#pragma once
// Object descriptions -> Simox object XML (spec 6, 7). Internal to the library.

#include "object_reader.hpp"

#include <string>

namespace VirtualRobot::xmlio
{

/// The <ManipulationObject>/<Obstacle> element of `object`, each line prefixed by `indent`.
std::string writeObject(const ObjectSpec& object, const std::string& indent);
/// One <GraspSet> (grasps as Matrix4x4 with c1..c4, configurations in radian).
std::string writeGraspSet(const GraspSetSpec& set, const std::string& indent);

} // namespace VirtualRobot::xmlio
