#pragma once
// Grasp sets in an object's own XML file (Simox's <GraspSet>, spec/simox-xml-format.md section
// 7): written in place of the set of the same name, or added before the object's end tag, with
// every other byte of the file kept; atomically, so a failed write leaves the file as it was.

#include <simox/core/export.hpp>
#include <simox/grasping/grasp.hpp>
#include <simox/io/object_spec.hpp>

#include <string>
#include <vector>

namespace simox::grasping
{

/// The <Grasp> description of an engine grasp (its configuration, if any, as <Configuration>).
SIMOX_CORE_EXPORT io::GraspSpec toGraspSpec(const Grasp& grasp);
/// A <GraspSet> of grasps for one robot type and end effector.
SIMOX_CORE_EXPORT io::GraspSetSpec toGraspSetSpec(const std::string& name, const std::string& robotType,
                                                  const std::string& endEffector,
                                                  const std::vector<Grasp>& grasps);

/// The text of `objectXml` with `set` in it: a top-level <GraspSet> of the same name directly
/// under the root is replaced, otherwise the set goes before the root's end tag. Comments,
/// layout and every other element stay as they are. Throws simox::Exception ("FILE: ...") for a
/// text that does not parse, a root that is not <ManipulationObject>, a root that only names
/// another file (<File>: the grasps belong in that file), or a set without name, robot type or
/// end effector.
SIMOX_CORE_EXPORT std::string withGraspSet(const std::string& objectXml, const io::GraspSetSpec& set,
                                           const std::string& fileName = "<string>");

/// withGraspSet on the file at `path`, written back through writeFileAtomically: on any error
/// (a bad file, a failed write) the file is untouched.
SIMOX_CORE_EXPORT void writeGraspSetIntoObjectFile(const std::string& path, const io::GraspSetSpec& set);

/// The <GraspSet>s of the object file at `path` (grasps only; no meshes are loaded).
SIMOX_CORE_EXPORT std::vector<io::GraspSetSpec> readGraspSets(const std::string& path);

} // namespace simox::grasping
