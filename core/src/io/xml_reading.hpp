#pragma once
// Shared pieces of the Simox XML readers (robots, objects, scenes): attribute and number
// parsing with FILE:LINE messages, units, transforms, configurations, physics, geometry tags
// and <File> path resolution. Internal to simox::io.

#include <simox/core/diagnostics.hpp>
#include <simox/geometry/primitives.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/end_effector_spec.hpp>
#include <simox/model/geometry_spec.hpp>
#include <simox/model/physics.hpp>
#include <simox/xml/xml_document.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace simox::io::detail
{

using simox::xml::Attribute;
using simox::xml::Element;

/// Throws simox::Exception at the element's file and line.
[[noreturn]] void fail(const Element& e, const std::string& message);
[[noreturn]] void fail(const Element& e, const Attribute& a, const std::string& message);
void warn(const simox::WarningSink& sink, const Element& e, const std::string& message);

std::string toLower(std::string_view s);
/// Simox's isTrue: "true", "1" or "yes" (any case).
bool isTrue(std::string_view value);

/// The value of a required attribute; throws "<Tag> is missing attribute 'name'".
const Attribute& requireAttribute(const Element& e, std::string_view name);
std::string attributeOr(const Element& e, std::string_view name, const std::string& fallback);
/// Throws when an attribute other than `allowed` is present (case-insensitive names).
void checkAllowedAttributes(const Element& e, std::initializer_list<std::string_view> allowed);

/// A number as C++ stream extraction reads it ("10abc" is 10), but never NaN or infinity.
double parseNumber(const Element& e, const Attribute& a);
double requireNumber(const Element& e, std::string_view name);
/// value * factor (a unit conversion); FILE:LINE error naming `attribute` when the product is
/// no longer finite (1e306 m in mm).
double convertUnit(const Element& e, std::string_view attribute, double value, double factor);
/// requireNumber(e, name) converted by `factor` (convertUnit).
double requireConverted(const Element& e, std::string_view name, double factor);
double numberOr(const Element& e, std::string_view name, double fallback);

enum class UnitKind
{
    Length,
    Angle,
    Weight,
    Time
};

/// A recognised unit and its factor to the internal unit (mm, rad, kg, s).
struct Unit
{
    UnitKind kind;
    double factor;
    std::string name; ///< lower-cased as written
};

/// Parses one unit value ("mm", "Degree", ...); nullopt when unknown.
std::optional<Unit> parseUnit(std::string_view value);

/// Single-unit lookup: the first of unit, units, then the kind-specific attribute
/// (unitsLength/unitsAngle/unitsWeight/unitsTime; all four when `expected` is empty).
/// Throws when `required` and none is present, or when the unit is of another kind.
std::optional<Unit> singleUnit(const Element& e, std::optional<UnitKind> expected, bool required);

/// Multi-unit lookup (DH, MaxVelocity, ...): every unit attribute, classified by kind.
struct UnitSet
{
    std::optional<Unit> length, angle, weight, time;
};
UnitSet multiUnits(const Element& e);

/// The product of a <Transform>'s children, in document order (spec 3.4).
simox::Pose parseTransform(const Element& transform, const simox::WarningSink& warnings);
/// The first <Transform> inside a wrapper (GlobalPose, Sensor, Primitive, Grasp); throws if none.
simox::Pose parseWrappedTransform(const Element& wrapper, const simox::WarningSink& warnings);

/// A <Configuration> or <Preshape>: <Node name value unit> children (spec 5).
simox::model::ConfigurationSpec parseConfiguration(const Element& e, bool readTcp);

/// <Physics> (spec 3.10).
simox::model::Physics parsePhysics(const Element& e, const simox::WarningSink& warnings);

/// Where relative names in a file are resolved from.
struct PathContext
{
    std::string basePath; ///< directory of the file being read
    /// The load's data paths (LoadOptions::dataPaths, which outlive the read); null: none.
    const std::vector<std::filesystem::path>* dataPaths = nullptr;

    /// The context of a file in `directory` read within this load.
    PathContext in(std::string directory) const { return PathContext{std::move(directory), dataPaths}; }
};

/// The path a <File> element names, resolved as spec 2.2 describes.
std::string resolveFileElement(const Element& file, const PathContext& context,
                               const simox::WarningSink& warnings);

/// <Visualization> or <CollisionModel>: files, primitives, coordinate axis (no mesh loading).
struct GeometryTag
{
    simox::model::GeometrySpec spec;
    simox::model::CoordinateAxisSpec axis;
};
GeometryTag parseGeometryTag(const Element& e, const PathContext& context, bool isVisualization,
                             const simox::WarningSink& warnings);

/// The attributes and <Node> children of a <RobotNodeSet> as written (names not resolved).
/// Throws for a duplicate attribute or a child other than <Node name>.
struct NodeSetTag
{
    std::string name, kinematicRoot, tcp;
    std::vector<const Element*> nodes; ///< the <Node> elements, in file order
    std::vector<std::string> nodeNames;
};
NodeSetTag parseNodeSetTag(const Element& e);

/// Writes `value` with enough digits to survive a round trip.
std::string formatNumber(double value);

} // namespace simox::io::detail
