#include <simox/io/robot_reader.hpp>

#include "mesh_loading.hpp"
#include "model_readers.hpp"
#include "xml_reading.hpp"

#include <simox/core/input_file.hpp>
#include <simox/core/exception.hpp>
#include <simox/geometry/bounding_box.hpp>
#include <simox/geometry/mass_properties.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace simox::io
{
namespace detail
{
namespace fs = std::filesystem;
using simox::model::Joint;
using simox::model::JointType;
using simox::model::Node;
using simox::model::NodeKind;
using simox::model::RobotModelBuilder;

namespace
{
/// Reads one robot definition (and, recursively, the files it imports).
class RobotReader
{
public:
    /// `options.warnings` must be set (the entry points default it to stderr).
    explicit RobotReader(const LoadOptions& options);
    RobotReader(const RobotReader&) = delete;
    RobotReader& operator=(const RobotReader&) = delete;

    /// Reads the <Robot> (or <Model>) element of `document`, resolving relative names from basePath.
    std::shared_ptr<const simox::model::RobotModel> read(const simox::xml::Document& document,
                                                         const std::string& basePath, const std::string& filename);

private:
    simox::model::RobotModelBuilder readBuilder(const simox::xml::Document& document, const std::string& basePath,
                                                const std::string& filename);
    void readNode(const Element& e, simox::model::RobotModelBuilder& builder, const PathContext& context);
    void readJoint(const Element& e, simox::model::Node& node);
    void readSensor(const Element& e, const std::string& nodeName, simox::model::RobotModelBuilder& builder,
                    const PathContext& context);
    void readChildFromRobot(const Element& e, simox::model::RobotModelBuilder::NodeEntry& parent,
                            simox::model::RobotModelBuilder& builder, const PathContext& context);
    void readNodeSet(const Element& e, simox::model::RobotModelBuilder& builder);
    void readEndEffector(const Element& e, simox::model::RobotModelBuilder& builder);
    void loadMeshes(simox::model::RobotModelBuilder& builder);

    LoadOptions options_;
    const simox::WarningSink& warnings_ = options_.warnings;
    MeshCache meshes_;
    std::vector<std::string> includeStack_;
    int unnamedSetCounter_ = 0;
    int unnamedNodeCounter_ = 0;
};
} // namespace

RobotReader::RobotReader(const LoadOptions& options) : options_(options) {}

namespace
{
bool isNodeTag(const Element& e)
{
    return e.is("robotnode") || e.is("modelnode") || e.is("jointnode") || e.is("transformationnode") ||
           e.is("bodynode");
}

NodeKind nodeKindOf(const Element& e)
{
    if (e.is("jointnode"))
        return NodeKind::JointOnly;
    if (e.is("transformationnode"))
        return NodeKind::Transformation;
    if (e.is("bodynode"))
        return NodeKind::Body;
    return NodeKind::Generic;
}

const Element* findRobotElement(const simox::xml::Document& document)
{
    for (const auto& e : document.documentNode().children())
        if (e->is("robot") || e->is("model"))
            return e.get();
    return nullptr;
}

// Velocity and acceleration limits are stored in m and s (Simox's convention for them).
double readRate(const Element& e, int timePower)
{
    const double value = requireNumber(e, "value");
    const UnitSet u = multiUnits(e);
    double f = 1.0;
    if (u.length)
        f *= u.length->factor / 1000.0;
    if (u.angle)
        f *= u.angle->factor;
    if (u.time)
        f /= std::pow(u.time->factor, timePower);
    return value * f;
}
} // namespace

std::shared_ptr<const simox::model::RobotModel> RobotReader::read(const simox::xml::Document& document,
                                                                  const std::string& basePath,
                                                                  const std::string& filename)
{
    RobotModelBuilder builder = readBuilder(document, basePath, filename);
    if (options_.robotDescription != RobotDescription::Structure)
        loadMeshes(builder);
    return builder.build([this](const std::string& file, int line, const std::string& message) {
        if (warnings_)
            warnings_(simox::Warning{file, line, message});
    });
}

RobotModelBuilder RobotReader::readBuilder(const simox::xml::Document& document, const std::string& basePath,
                                           const std::string& filename)
{
    const Element* robot = findRobotElement(document);
    if (!robot)
        throw simox::Exception(document.file(), document.documentNode().children().empty()
                                                         ? 1
                                                         : document.root().line(),
                                    "No <Robot> tag in XML definition");
    std::string type = attributeOr(*robot, "type", "");
    if (type.empty())
    {
        warn(warnings_, *robot, "<Robot> has no attribute 'Type': the type is 'not set'");
        type = "not set";
    }
    const std::string name = attributeOr(*robot, "standardname", type);
    const Attribute* root = robot->attribute("rootnode");
    if (!root || root->value.empty())
        fail(*robot, "Robot definition needs attribute 'RootNode' (element <" + robot->name() + ">)");

    RobotModelBuilder builder(type, name, root->value);
    builder.setFilename(filename);
    builder.setSource(robot->file(), robot->line());
    const PathContext context{basePath, &options_.dataPaths};
    std::vector<const Element*> nodeSets, endEffectors;
    for (const auto& cp : robot->children())
    {
        const Element& c = *cp;
        if (isNodeTag(c))
            readNode(c, builder, context);
        else if (c.is("robotnodeset") || c.is("modelnodeset"))
            nodeSets.push_back(&c);
        else if (c.is("endeffector"))
            endEffectors.push_back(&c);
        else if (c.is("robotinfo"))
            continue;
        else
            fail(c, "XML node of type <" + c.name() + "> is not supported in <" + robot->name() +
                        "> (expected RobotNode, JointNode, TransformationNode, BodyNode, RobotNodeSet, "
                        "Endeffector or RobotInfo)");
    }
    // Processing order as in Simox: nodes, imports (done in readNode), end effectors, node sets.
    for (const Element* e : endEffectors)
        readEndEffector(*e, builder);
    for (const Element* s : nodeSets)
        readNodeSet(*s, builder);
    return builder;
}

void RobotReader::readNode(const Element& e, RobotModelBuilder& builder, const PathContext& context)
{
    checkAllowedAttributes(e, {"name"});
    RobotModelBuilder::NodeEntry entry;
    Node& node = entry.node;
    node.kind = nodeKindOf(e);
    node.sourceFile = e.file();
    node.sourceLine = e.line();
    node.name = attributeOr(e, "name", "");
    if (node.name.empty())
    {
        node.name = builder.type() + "_Node_" + std::to_string(unnamedNodeCounter_++);
        warn(warnings_, e, "<" + e.name() + "> without a name: calling it '" + node.name + "'");
    }
    const bool loadVisuals = options_.robotDescription == RobotDescription::Full;
    const bool loadCollision = options_.robotDescription != RobotDescription::Structure;
    bool haveTransform = false, haveJoint = false, haveVisualization = false, haveCollision = false,
         havePhysics = false;
    std::vector<const Element*> imports;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("transform"))
        {
            if (haveTransform)
            {
                // Simox silently uses only the first one; say so.
                warn(warnings_, c, "RobotNode <" + node.name + ">: only the first <Transform> is used, this one is ignored");
                continue;
            }
            haveTransform = true;
            node.localTransform = parseTransform(c, warnings_);
        }
        else if (c.is("joint"))
        {
            if (haveJoint)
                fail(c, "RobotNode <" + node.name + "> has two <Joint> tags");
            haveJoint = true;
            readJoint(c, node);
        }
        else if (c.is("visualization"))
        {
            if (haveVisualization)
                fail(c, "RobotNode <" + node.name + "> has two <Visualization> tags");
            haveVisualization = true;
            GeometryTag tag = parseGeometryTag(c, context, true, warnings_);
            node.coordinateAxis = tag.axis;
            if (node.coordinateAxis.enabled && node.coordinateAxis.text.empty())
                node.coordinateAxis.text = node.name;
            if (tag.spec.useAsCollisionModel && haveCollision)
                fail(c, "RobotNode <" + node.name + ">: Two collision tags defined (<CollisionModel> and UseAsCollisionModel)");
            if (loadVisuals)
                node.visualization = std::move(tag.spec);
            else if (loadCollision && tag.spec.useAsCollisionModel)
            {
                node.collision = tag.spec;
                node.collision.useAsCollisionModel = false;
                haveCollision = true;
            }
            if (loadVisuals && node.visualization.useAsCollisionModel)
                haveCollision = true;
        }
        else if (c.is("collisionmodel"))
        {
            if (haveCollision)
                fail(c, "RobotNode <" + node.name + ">: Two collision tags defined");
            haveCollision = true;
            GeometryTag tag = parseGeometryTag(c, context, false, warnings_);
            if (loadCollision)
                node.collision = std::move(tag.spec);
        }
        else if (c.is("physics"))
        {
            if (havePhysics)
                fail(c, "RobotNode <" + node.name + "> has two <Physics> tags");
            havePhysics = true;
            node.physics = parsePhysics(c, warnings_);
        }
        else if (c.is("sensor"))
            readSensor(c, node.name, builder, context);
        else if (c.is("child"))
        {
            const Attribute* childName = c.attribute("name");
            if (!childName)
                fail(c, "Expecting 'name' attribute in <Child> tag (RobotNode <" + node.name + ">)");
            entry.childNames.push_back(childName->value);
            entry.childLines.push_back(c.line());
        }
        else if (c.is("childfromrobot"))
            imports.push_back(&c);
        else
            fail(c, "XML definition <" + c.name() + "> not supported in RobotNode <" + node.name + ">");
    }
    if ((node.kind == NodeKind::JointOnly || node.kind == NodeKind::Transformation) &&
        (haveVisualization || haveCollision))
        fail(e, "<" + e.name() + " name='" + node.name + "'> may not have a visualization or collision model");
    if (node.kind == NodeKind::Body && !node.localTransform.isApprox(simox::Pose::Identity()))
        fail(e, "<BodyNode name='" + node.name + "'> must not have a transformation");
    for (const Element* import : imports)
        readChildFromRobot(*import, entry, builder, context);
    builder.addNode(std::move(entry));
}

void RobotReader::readJoint(const Element& e, Node& node)
{
    Joint& joint = node.joint;
    const Attribute* typeAttribute = e.attribute("type");
    const std::string type = typeAttribute ? toLower(typeAttribute->value) : "";
    if (type.empty())
    {
        warn(warnings_, e, "<Joint> of RobotNode <" + node.name + "> has no type: the node is fixed");
        joint.type = JointType::Fixed;
    }
    else if (type == "revolute")
        joint.type = JointType::Revolute;
    else if (type == "prismatic")
        joint.type = JointType::Prismatic;
    else if (type == "fixed")
        joint.type = JointType::Fixed;
    // This project's addition (docs/file-formats.md): the multi-DoF joints URDF and MJCF have.
    else if (type == "planar")
        joint.type = JointType::Planar;
    else if (type == "spherical")
        joint.type = JointType::Spherical;
    else if (type == "free")
        joint.type = JointType::Free;
    else
        fail(e, *typeAttribute, "RobotNode of type '" + typeAttribute->value +
                                    "' nyi (attribute type of <Joint>; expected revolute, prismatic, fixed, "
                                    "planar, spherical or free)");
    if (simox::model::isMultiDof(joint.type))
    {
        for (const char* scalarOnly : {"offset", "initialValue"})
            if (const Attribute* a = e.attribute(scalarOnly))
                fail(e, *a, std::string("<Joint type='") + type + "'> of RobotNode <" + node.name + ">: '" +
                                scalarOnly + "' is for revolute and prismatic joints (a " + type +
                                " joint has several values and starts at its rest configuration)");
        for (const auto& cp : e.children())
            if (!cp->is("axis") && !cp->is("maxvelocity") && !cp->is("maxacceleration") && !cp->is("maxtorque"))
                fail(*cp, "<" + cp->name() + "> in <Joint type='" + type + "'> of RobotNode <" + node.name +
                              ">: expected <Axis> (planar: the plane's normal), <MaxVelocity>, <MaxAcceleration> or "
                              "<MaxTorque>");
        if (joint.type == JointType::Planar && !e.firstChild("Axis") && !e.firstChild("axis"))
            fail(e, "<Joint type='planar'> of RobotNode <" + node.name + ">: expecting 'Axis' tag (the plane's normal)");
    }
    joint.offset = numberOr(e, "offset", 0.0);
    joint.initialValue = numberOr(e, "initialvalue", 0.0);
    joint.name = attributeOr(e, "name", ""); // a URDF/MJCF joint's own name, kept by writeRobot

    bool haveLimits = false, haveDirection = false;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("axis"))
        {
            Eigen::Vector3d axis(requireNumber(c, "x"), requireNumber(c, "y"), requireNumber(c, "z"));
            if (axis.norm() < 1e-9)
                fail(c, "<Axis> of RobotNode <" + node.name + "> is the zero vector");
            if (joint.type == JointType::Revolute || joint.type == JointType::Planar)
                joint.axis = axis.normalized();
            else
                warn(warnings_, c, "<Axis> is only used by revolute and planar joints (RobotNode <" + node.name + ">)");
        }
        else if (c.is("translationdirection"))
        {
            Eigen::Vector3d dir(requireNumber(c, "x"), requireNumber(c, "y"), requireNumber(c, "z"));
            // Only prismatic joints use it (real files give revolute joints a zero direction).
            if (joint.type == JointType::Prismatic)
            {
                if (dir.norm() < 1e-9)
                    fail(c, "<TranslationDirection> of prismatic RobotNode <" + node.name + "> is the zero vector");
                joint.axis = dir; // not normalised, as in Simox: the displacement is (q + offset) * dir
                haveDirection = true;
            }
        }
        else if (c.is("limits"))
        {
            if (haveLimits)
                fail(c, "RobotNode <" + node.name + "> has two <Limits> tags");
            haveLimits = true;
            const Unit unit = *singleUnit(c, std::nullopt, true);
            if (unit.kind != UnitKind::Angle && unit.kind != UnitKind::Length)
                fail(c, "<Limits> of RobotNode <" + node.name + ">: expected an angle or length unit, got '" +
                            unit.name + "'");
            const bool length = unit.kind == UnitKind::Length;
            const double fallback = length ? 1000.0 : M_PI;
            if (c.attribute("lo"))
                joint.limits.lo = requireConverted(c, "lo", unit.factor);
            else
            {
                warn(warnings_, c, "<Limits> of RobotNode <" + node.name + "> has no 'lo'");
                joint.limits.lo = -fallback;
            }
            if (c.attribute("hi"))
                joint.limits.hi = requireConverted(c, "hi", unit.factor);
            else
            {
                warn(warnings_, c, "<Limits> of RobotNode <" + node.name + "> has no 'hi'");
                joint.limits.hi = fallback;
            }
            // A joint whose lo is above hi would stick at one end whatever value it is given.
            if (joint.limits.lo > joint.limits.hi)
                fail(c, "<Limits> of RobotNode <" + node.name + ">: lo (" + formatNumber(joint.limits.lo) +
                            ") is greater than hi (" + formatNumber(joint.limits.hi) + ")");
            if (const Attribute* limitless = c.attribute("limitless"); limitless && isTrue(limitless->value))
            {
                joint.limits.limitless = true;
                if (std::abs(joint.limits.hi - joint.limits.lo - 2.0 * M_PI) > 1e-6)
                {
                    warn(warnings_, c, "limitless joint <" + node.name +
                                           "> does not span 360 degrees: limits reset to [-pi, pi]");
                    joint.limits.lo = -M_PI;
                    joint.limits.hi = M_PI;
                }
            }
        }
        else if (c.is("maxvelocity"))
            joint.maxVelocity = readRate(c, 1);
        else if (c.is("maxacceleration"))
            joint.maxAcceleration = readRate(c, 2);
        else if (c.is("maxtorque"))
        {
            const UnitSet u = multiUnits(c);
            joint.maxTorque = requireNumber(c, "value") * (u.length ? u.length->factor / 1000.0 : 1.0);
        }
        else if (c.is("propagatejointvalue"))
        {
            simox::model::JointPropagation p;
            p.targetName = requireAttribute(c, "name").value;
            p.factor = numberOr(c, "factor", 1.0);
            joint.propagations.push_back(p);
        }
        else if (c.is("scalevisualization"))
        {
            const Eigen::Vector3d f(requireNumber(c, "x"), requireNumber(c, "y"), requireNumber(c, "z"));
            if (joint.type != JointType::Prismatic)
                warn(warnings_, c, "<ScaleVisualization> is only used by prismatic joints (RobotNode <" + node.name + ">)");
            else
            {
                joint.scalesVisualization = true;
                joint.visualizationScaleFactor = f;
            }
        }
        else if (c.is("dh") || c.is("prejointtransform") || c.is("postjointtransform"))
            fail(c, "<" + c.name() + "> in <Joint> of RobotNode <" + node.name +
                        "> is DEPRECATED: put it into the node's <Transform>");
        else
            fail(c, "XML definition <" + c.name() + "> not supported in <Joint> of RobotNode <" + node.name + ">");
    }
    if (joint.type == JointType::Prismatic && !haveDirection)
        fail(e, "Prismatic joint of RobotNode <" + node.name + ">: expecting 'TranslationDirection' tag");
    if (!haveLimits)
    {
        if (joint.type == JointType::Prismatic)
            warn(warnings_, e, "Prismatic joint of RobotNode <" + node.name +
                                   "> has no <Limits>: limits are [-pi, pi] mm as in Simox");
        if (joint.type == JointType::Fixed || simox::model::isMultiDof(joint.type))
            joint.limits = {0.0, 0.0, false};
    }
}

void RobotReader::readSensor(const Element& e, const std::string& nodeName, RobotModelBuilder& builder,
                             const PathContext& context)
{
    using simox::model::SensorSpec;
    const Attribute* type = e.attribute("type");
    if (!type)
    {
        warn(warnings_, e, "<Sensor> of RobotNode <" + nodeName + "> has no type: skipped");
        return;
    }
    const std::string t = toLower(type->value);
    RobotModelBuilder::SensorEntry entry;
    entry.nodeName = nodeName;
    SensorSpec& s = entry.sensor;
    std::string suffix;
    if (t == "position")
        s.type = SensorSpec::Type::Position, suffix = "_PositionSensor";
    else if (t == "camera")
        s.type = SensorSpec::Type::Camera, suffix = "_CameraSensor";
    else if (t == "forcetorque")
        s.type = SensorSpec::Type::ForceTorque, suffix = "_ForceTorqueSensor";
    else if (t == "contact")
        s.type = SensorSpec::Type::Contact, suffix = "_ContactSensor";
    else
    {
        warn(warnings_, e, "<Sensor> of unknown type '" + type->value + "' on RobotNode <" + nodeName + ">: skipped");
        return;
    }
    s.name = attributeOr(e, "name", nodeName + suffix);
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        const bool framed = s.type != SensorSpec::Type::Contact;
        if (framed && c.is("transform"))
            s.localTransform = parseTransform(c, warnings_);
        else if ((s.type == SensorSpec::Type::Position || s.type == SensorSpec::Type::Camera) && c.is("visualization"))
        {
            GeometryTag tag = parseGeometryTag(c, context, true, warnings_);
            if (options_.robotDescription == RobotDescription::Full)
                s.visualization = std::move(tag.spec);
        }
        else
            fail(c, "XML definition <" + c.name() + "> not supported in <Sensor type='" + type->value + "'>");
    }
    builder.addSensor(std::move(entry));
}

void RobotReader::readChildFromRobot(const Element& e, RobotModelBuilder::NodeEntry& parent,
                                     RobotModelBuilder& builder, const PathContext& context)
{
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (!c.is("file"))
            fail(c, "<" + c.name() + "> not supported in <ChildFromRobot> (expected <File>)");
        if (c.text().empty())
            fail(c, "Invalid file defined in FILE tag (empty <File> in <ChildFromRobot>)");
        const bool importEEF = isTrue(attributeOr(c, "importEEF", "true"));
        const std::string path = context.basePath.empty()
                                     ? c.text()
                                     : (fs::path(context.basePath) / c.text()).lexically_normal().string();
        std::error_code ec;
        if (const std::string why = simox::whyNotARegularFile(path); !why.empty())
            fail(c, "File <" + path + "> " + (why == "no such file" ? std::string("does not exist") : why) +
                        " (<ChildFromRobot> of RobotNode <" + parent.node.name + ">)");
        const std::string canonical = fs::weakly_canonical(path, ec).string();
        if (std::find(includeStack_.begin(), includeStack_.end(), canonical) != includeStack_.end())
            fail(c, "<ChildFromRobot>: recursive import of '" + path + "'");
        includeStack_.push_back(canonical);
        const simox::xml::Document doc = simox::xml::Document::parseFile(path);
        RobotModelBuilder imported = readBuilder(doc, fs::path(path).parent_path().string(), path);
        includeStack_.pop_back();

        parent.childNames.push_back(imported.rootName());
        parent.childLines.push_back(c.line());
        for (RobotModelBuilder::NodeEntry& n : imported.nodes())
            builder.addNode(std::move(n));
        for (const RobotModelBuilder::NodeSetEntry& s : imported.nodeSets())
            builder.addNodeSet(s);
        if (importEEF)
            for (const RobotModelBuilder::EndEffectorEntry& eef : imported.endEffectors())
                builder.addEndEffector(eef);
        for (const RobotModelBuilder::SensorEntry& s : imported.sensors())
            builder.addSensor(s);
    }
}

void RobotReader::readNodeSet(const Element& e, RobotModelBuilder& builder)
{
    NodeSetTag tag = parseNodeSetTag(e);
    RobotModelBuilder::NodeSetEntry set;
    set.sourceFile = e.file();
    set.sourceLine = e.line();
    set.name = std::move(tag.name);
    set.kinematicRoot = std::move(tag.kinematicRoot);
    set.tcp = std::move(tag.tcp);
    set.nodeNames = std::move(tag.nodeNames);
    if (set.name.empty())
    {
        set.name = builder.type() + "_RobotNodeSet_" + std::to_string(unnamedSetCounter_++);
        warn(warnings_, e, "<" + e.name() + "> without a name: calling it '" + set.name + "'");
    }
    builder.addNodeSet(std::move(set));
}

void RobotReader::readEndEffector(const Element& e, RobotModelBuilder& builder)
{
    RobotModelBuilder::EndEffectorEntry eef;
    eef.sourceFile = e.file();
    eef.sourceLine = e.line();
    std::vector<std::string> seen;
    for (const Attribute& a : e.attributes())
    {
        const std::string n = toLower(a.name);
        if (std::find(seen.begin(), seen.end(), n) != seen.end())
            fail(e, a, "<Endeffector> has attribute '" + a.name + "' twice");
        seen.push_back(n);
        if (n == "name")
        {
            if (a.value.empty())
                fail(e, a, "<Endeffector> has an empty name");
            eef.name = a.value;
        }
        else if (n == "base")
            eef.base = a.value;
        else if (n == "tcp")
            eef.tcp = a.value;
        else if (n == "gcp")
            eef.gcp = a.value;
        else
            warn(warnings_, e, "Ignoring unknown attribute '" + a.name + "' of <Endeffector>");
    }
    if (eef.base.empty())
        fail(e, "<Endeffector name='" + eef.name + "'> needs attribute 'base'");
    bool haveStatic = false;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("static"))
        {
            if (haveStatic)
            {
                warn(warnings_, c, "<Endeffector name='" + eef.name + "'>: only the first <Static> is used");
                continue;
            }
            haveStatic = true;
            for (const auto& n : c.children())
            {
                if (!n->is("node"))
                    fail(*n, "<" + n->name() + "> not supported in <Static> (expected <Node>)");
                eef.statics.push_back(requireAttribute(*n, "name").value);
            }
        }
        else if (c.is("actor"))
        {
            RobotModelBuilder::EndEffectorEntry::Actor actor;
            actor.name = requireAttribute(c, "name").value;
            for (const auto& n : c.children())
            {
                if (!n->is("node"))
                    fail(*n, "<" + n->name() + "> not supported in <Actor name='" + actor.name + "'> (expected <Node>)");
                RobotModelBuilder::EndEffectorEntry::ActorNode node;
                node.name = requireAttribute(*n, "name").value;
                const double direction = numberOr(*n, "direction", 1.0);
                node.direction = direction == 0.0 ? 1.0 : direction;
                bool anyConsider = false;
                std::uint8_t flags = simox::model::ConsiderNone;
                for (const Attribute& a : n->attributes())
                {
                    if (toLower(a.name) != "considercollisions")
                        continue;
                    anyConsider = true;
                    const std::string v = toLower(a.value);
                    if (v == "all")
                        flags = simox::model::ConsiderAll;
                    else if (v == "none")
                        flags = simox::model::ConsiderNone;
                    else if (v == "actors")
                        flags |= simox::model::ConsiderActors;
                    else if (v == "static")
                        flags |= simox::model::ConsiderStatic;
                    else
                        fail(*n, a, "<Node name='" + node.name + "'>: unknown considerCollisions value '" + a.value +
                                        "' (expected None, Actors, Static or All)");
                }
                node.considerCollisions = anyConsider ? flags : static_cast<std::uint8_t>(simox::model::ConsiderAll);
                actor.nodes.push_back(node);
            }
            eef.actors.push_back(std::move(actor));
        }
        else if (c.is("preshape"))
            eef.preshapes.push_back(parseConfiguration(c, true));
        else
            fail(c, "XML tag <" + c.name() + "> not supported in endeffector <" + eef.name + ">");
    }
    builder.addEndEffector(std::move(eef));
}

void RobotReader::loadMeshes(RobotModelBuilder& builder)
{
    loadNodeGeometry(builder, options_, meshes_, "RobotNode");
}

namespace
{
class SimoxXmlModelReader final : public ModelReader
{
public:
    ModelFormat format() const override { return ModelFormat::SimoxXml; }
    std::shared_ptr<const simox::model::RobotModel> read(const simox::xml::Document& document,
                                                         const std::filesystem::path& file,
                                                         const LoadOptions& options) const override
    {
        RobotReader reader(withWarningSink(options));
        return reader.read(document, file.parent_path().string(), file.string());
    }
};
} // namespace

const ModelReader& simoxXmlReader()
{
    static const SimoxXmlModelReader reader;
    return reader;
}

} // namespace detail

std::shared_ptr<const model::RobotModel> loadRobotModel(const std::filesystem::path& file,
                                                        const LoadOptions& options)
{
    const std::optional<std::filesystem::path> resolved = findDataFile(file.string(), options.dataPaths);
    if (!resolved)
        throw simox::Exception(file.string(), 0,
                               "cannot open robot file: " + dataFileNotFoundReason(file.string()));
    const simox::xml::Document document = simox::xml::Document::parseFile(resolved->string());
    // The format by content (model_reader.hpp): URDF and MJCF files load wherever Simox XML does.
    // Each reader defaults the warning sink to stderr itself.
    return modelReader(detectModelFormat(document)).read(document, *resolved, options);
}

std::shared_ptr<const model::RobotModel> loadRobotModelFromString(const std::string& xml,
                                                                  const std::filesystem::path& basePath,
                                                                  const LoadOptions& options)
{
    const simox::xml::Document document = simox::xml::Document::parse(xml, "<string>");
    const ModelFormat format = detectModelFormat(document);
    if (format != ModelFormat::SimoxXml)
        return modelReader(format).read(document, basePath / "", options);
    detail::RobotReader reader(detail::withWarningSink(options));
    return reader.read(document, basePath.string(), "");
}

} // namespace simox::io
