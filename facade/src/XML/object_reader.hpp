#pragma once
// Simox object XML (<ManipulationObject>, <Obstacle>, <GraspSet>) -> plain descriptions, then
// meshes. The facade objects are built from a finished description, so a failed load never
// leaves a half-built object behind. Internal to the library.

#include "xml_reading.hpp"

#include <simox/model/end_effector_spec.hpp>
#include <simox/model/geometry_spec.hpp>
#include <simox/model/physics.hpp>

#include <optional>
#include <string>
#include <vector>

namespace simox::geometry
{
class MeshLoaderSet;
}

namespace VirtualRobot::xmlio
{

class MeshCache;

enum class ObjectKind
{
    Obstacle,
    ManipulationObject
};

/// The exact root tag of an object file ("Obstacle" / "ManipulationObject").
const char* rootTagOf(ObjectKind kind);

/// One <Grasp> (spec 7).
struct GraspSpec
{
    std::string name;
    std::string creation;
    std::string preshape;
    double quality = 0.0;
    /// The object's pose in the TCP frame: G_tcp^-1 * G_object.
    simox::Pose objectInTcp = simox::Pose::Identity();
    /// The hand joint values of the grasp (<Configuration>), if given.
    std::optional<simox::model::ConfigurationSpec> configuration;
};

/// One <GraspSet name RobotType EndEffector> (spec 7).
struct GraspSetSpec
{
    std::string name;
    std::string robotType;
    std::string endEffector;
    std::vector<GraspSpec> grasps;
};

/// Everything an object element declares (spec 6), with meshes once loadObjectMeshes() ran.
struct ObjectSpec
{
    ObjectKind kind = ObjectKind::Obstacle;
    std::string name;
    simox::model::GeometrySpec visualization;
    /// When visualization.useAsCollisionModel is set this mirrors the visual (same mesh).
    simox::model::GeometrySpec collision;
    simox::model::Physics physics;
    /// <GlobalPose>; identity when absent.
    simox::Pose globalPose = simox::Pose::Identity();
    std::vector<GraspSetSpec> graspSets;
    /// The object file this object was read from ("" for inline objects and strings).
    std::string filename;
    /// Where the object was defined (for messages about it after parsing).
    std::string sourceFile;
    int sourceLine = 0;
};

struct ObjectReadOptions
{
    bool strict = false; ///< a mesh that cannot be loaded throws instead of warning
    simox::WarningSink warnings;
    const simox::geometry::MeshLoaderSet* meshLoaders = nullptr; ///< null: defaultMeshLoaders()
};

/// Reads object elements, following <File> includes (with a cycle check).
class ObjectReader
{
  public:
    ObjectReader(const ObjectReadOptions& options, MeshCache* cache);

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

    ObjectReadOptions options_;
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

} // namespace VirtualRobot::xmlio
