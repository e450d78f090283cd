#pragma once
// Reads object elements (an object file's root or a scene's <Obstacle>/<ManipulationObject>)
// into ObjectSpecs. Internal to simox::io: the object and scene readers share it.

#include "mesh_loading.hpp"
#include "xml_reading.hpp"

#include <simox/io/load_options.hpp>
#include <simox/io/object_spec.hpp>

#include <string>
#include <vector>

namespace simox::io::detail
{

/// Reads object elements, following <File> includes (with a cycle check).
class ObjectReader
{
  public:
    /// `options.warnings` must be set (the entry points default it to stderr).
    ObjectReader(const LoadOptions& options, MeshCache* cache);

    /// Reads `root` of an object document: it must be exactly <Obstacle> / <ManipulationObject>.
    ObjectSpec readDocument(const simox::xml::Document& document, ObjectKind kind,
                            const PathContext& context, const std::string& filename);
    /// Reads an object element (a file root, or a scene's child, whose tag case does not matter).
    ObjectSpec readElement(const Element& e, ObjectKind kind, const PathContext& context);
    /// Loads the meshes of the description and fills the physics defaults that need them.
    void loadMeshes(ObjectSpec& object);

  private:
    ObjectSpec readIncluded(const Element& fileElement, ObjectKind kind,
                            const PathContext& context);

    LoadOptions options_;
    MeshCache* cache_;
    std::vector<std::string> includeStack_;
};

/// <GraspSet> (spec 7); `objectName` is only used in messages.
GraspSetSpec parseGraspSet(const Element& e, const std::string& objectName,
                           const simox::WarningSink& warnings);
/// <Grasp> (spec 7).
GraspSpec parseGrasp(const Element& e, const std::string& graspSetName,
                     const simox::WarningSink& warnings);

/// The top-level element whose name is exactly `tag`; throws naming what was found instead.
const Element& exactRoot(const simox::xml::Document& document, const std::string& tag);

} // namespace simox::io::detail
