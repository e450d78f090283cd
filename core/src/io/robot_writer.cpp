#include <simox/io/robot_writer.hpp>

#include "xml_reading.hpp"
#include "xml_writing.hpp"

#include <simox/model/kinematics.hpp>

#include <sstream>
#include <variant>

namespace simox::io
{
namespace detail
{
using simox::model::JointType;
using simox::model::NodeIndex;

std::string xmlEscape(const std::string& s)
{
    std::string out;
    out.reserve(s.size());
    for (char c : s)
    {
        switch (c)
        {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string xmlAttribute(const std::string& name, const std::string& value)
{
    return " " + name + "=\"" + xmlEscape(value) + "\"";
}

namespace
{
std::string num(double v) { return formatNumber(v); }

std::string quoted(const std::string& name, const std::string& value) { return xmlAttribute(name, value); }

std::string quotedNum(const std::string& name, double value) { return quoted(name, num(value)); }

std::string vectorAttributes(const Eigen::Vector3d& v)
{
    return quotedNum("x", v.x()) + quotedNum("y", v.y()) + quotedNum("z", v.z());
}

bool isIdentity(const simox::Pose& p) { return p.matrix() == Eigen::Matrix4d::Identity(); }
} // namespace

std::string matrix4x4Xml(const simox::Pose& pose, const std::string& indent)
{
    std::ostringstream out;
    out << indent << "<Transform>\n" << indent << "    <Matrix4x4>\n";
    const Eigen::Matrix4d m = pose.matrix();
    for (int r = 0; r < 4; ++r)
    {
        out << indent << "        <row" << r + 1;
        for (int c = 0; c < 4; ++c)
            out << quotedNum("c" + std::to_string(c + 1), m(r, c));
        out << "/>\n";
    }
    out << indent << "    </Matrix4x4>\n" << indent << "</Transform>\n";
    return out.str();
}

std::string geometryXml(const simox::model::GeometrySpec& spec, const std::string& tag, const std::string& indent,
                        bool useAsCollisionModel, const std::function<std::string(const std::string&)>& meshFile)
{
    if (!spec.present)
        return "";
    std::ostringstream out;
    out << indent << "<" << tag << ">\n";
    for (const simox::model::MeshFileRef& f : spec.files)
    {
        out << indent << "    <File";
        if (!f.type.empty())
            out << quoted("type", f.type);
        if (f.boundingBox)
            out << quoted("boundingbox", "true");
        if (f.pose.matrix() != Eigen::Matrix4d::Identity())
        {
            std::string pose;
            for (int r = 0; r < 3; ++r)
                for (int c = 0; c < 4; ++c)
                    pose += (pose.empty() ? "" : " ") + num(f.pose.matrix()(r, c));
            out << quoted("pose", pose);
        }
        if (f.scale != Eigen::Vector3d::Ones())
            out << quoted("scale", num(f.scale.x()) + " " + num(f.scale.y()) + " " + num(f.scale.z()));
        out << ">" << xmlEscape(meshFile ? meshFile(f.path) : f.path) << "</File>\n";
    }
    if (!spec.primitives.empty())
    {
        // The model keeps each primitive's pose in the owner frame; Simox chains them.
        out << indent << "    <Primitives>\n";
        simox::Pose previous = simox::Pose::Identity();
        for (const simox::geometry::PlacedPrimitive& p : spec.primitives)
        {
            const simox::Pose relative = previous.inverse() * p.pose;
            previous = p.pose;
            std::string open;
            if (const auto* box = std::get_if<simox::geometry::Box>(&p.shape))
                open = "<Box" + quotedNum("width", box->width) + quotedNum("height", box->height) +
                       quotedNum("depth", box->depth);
            else if (const auto* sphere = std::get_if<simox::geometry::Sphere>(&p.shape))
                open = "<Sphere" + quotedNum("radius", sphere->radius);
            else if (const auto* cylinder = std::get_if<simox::geometry::Cylinder>(&p.shape))
                open = "<Cylinder" + quotedNum("radius", cylinder->radius) + quotedNum("height", cylinder->height);
            const std::string name = open.substr(1, open.find(' ') - 1);
            out << indent << "        " << open << quoted("units", "mm") << ">\n"
                << matrix4x4Xml(relative, indent + "            ") << indent << "        </" << name << ">\n";
        }
        out << indent << "    </Primitives>\n";
    }
    if (useAsCollisionModel)
        out << indent << "    <UseAsCollisionModel/>\n";
    out << indent << "</" << tag << ">\n";
    return out.str();
}

std::string physicsXml(const simox::model::Physics& p, const std::string& indent)
{
    using simox::model::Physics;
    if (!p.specified && p.massKg == 0.0)
        return "";
    std::ostringstream out;
    out << indent << "<Physics>\n";
    out << indent << "    <Mass" << quotedNum("value", p.massKg) << quoted("units", "kg") << "/>\n";
    if (p.comLocation == Physics::CoMLocation::VisualizationBBoxCenter)
        out << indent << "    <CoM" << quoted("location", "VisualizationBBoxCenter") << "/>\n";
    else
        out << indent << "    <CoM" << quoted("location", p.comLocation == Physics::CoMLocation::Joint ? "Joint" : "Custom")
            << vectorAttributes(p.localCoM) << quoted("units", "mm") << "/>\n";
    if (p.inertiaGiven)
    {
        out << indent << "    <InertiaMatrix" << quoted("unitsWeight", "kg") << quoted("unitsLength", "m") << ">\n";
        for (int r = 0; r < 3; ++r)
            out << indent << "        <row" << r + 1 << quotedNum("c1", p.inertia(r, 0)) << quotedNum("c2", p.inertia(r, 1))
                << quotedNum("c3", p.inertia(r, 2)) << "/>\n";
        out << indent << "    </InertiaMatrix>\n";
    }
    for (const std::string& n : p.ignoreCollision)
        out << indent << "    <IgnoreCollision" << quoted("name", n) << "/>\n";
    switch (p.simulationType)
    {
    case Physics::SimulationType::Dynamic:
        out << indent << "    <SimulationType value=\"dynamic\"/>\n";
        break;
    case Physics::SimulationType::Static:
        out << indent << "    <SimulationType value=\"static\"/>\n";
        break;
    case Physics::SimulationType::Kinematic:
        out << indent << "    <SimulationType value=\"kinematic\"/>\n";
        break;
    case Physics::SimulationType::Unknown:
        break;
    }
    if (p.friction != -1.0)
        out << indent << "    <Friction" << quotedNum("value", p.friction) << "/>\n";
    out << indent << "</Physics>\n";
    return out.str();
}

std::string configurationXml(const simox::model::ConfigurationSpec& config, const std::string& tag,
                             const std::string& indent)
{
    std::ostringstream out;
    out << indent << "<" << tag << quoted("name", config.name);
    if (!config.tcp.empty())
        out << quoted("tcp", config.tcp);
    out << ">\n";
    // Values are stored in rad or mm; "radian" leaves both unchanged on reading.
    for (const auto& [node, value] : config.values)
        out << indent << "    <Node" << quoted("name", node) << quotedNum("value", value) << quoted("unit", "radian")
            << "/>\n";
    out << indent << "</" << tag << ">\n";
    return out.str();
}

namespace
{
void writeJoint(std::ostringstream& out, const simox::model::Node& node, double q, const std::string& indent)
{
    const simox::model::Joint& j = node.joint;
    if (j.type == JointType::Fixed)
        return;
    const bool multiDof = simox::model::isMultiDof(j.type);
    out << indent << "<Joint" << quoted("type", simox::model::toString(j.type));
    if (!j.name.empty())
        out << quoted("name", j.name);
    // Multi-DoF joints are this project's addition to Simox XML (docs/file-formats.md): no
    // limits, no offset, and the rest configuration (identity) as the initial one.
    if (!multiDof && j.offset != 0.0)
        out << quotedNum("offset", j.offset);
    if (!multiDof)
        out << quotedNum("initialValue", q);
    out << ">\n";
    if (j.type == JointType::Revolute || j.type == JointType::Planar) // planar: the plane's normal
        out << indent << "    <Axis" << vectorAttributes(j.axis) << "/>\n";
    else if (j.type == JointType::Prismatic)
        out << indent << "    <TranslationDirection" << vectorAttributes(j.axis) << "/>\n";
    if (!multiDof)
    {
        out << indent << "    <Limits" << quotedNum("lo", j.limits.lo) << quotedNum("hi", j.limits.hi)
            << quoted("units", j.type == JointType::Revolute ? "radian" : "mm");
        if (j.limits.limitless)
            out << quoted("limitless", "true");
        out << "/>\n";
    }
    // Stored in m/s (rad/s), m/s^2 and N m: the tags' default units.
    if (j.maxVelocity >= 0)
        out << indent << "    <MaxVelocity" << quotedNum("value", j.maxVelocity) << "/>\n";
    if (j.maxAcceleration >= 0)
        out << indent << "    <MaxAcceleration" << quotedNum("value", j.maxAcceleration) << "/>\n";
    if (j.maxTorque >= 0)
        out << indent << "    <MaxTorque" << quotedNum("value", j.maxTorque) << "/>\n";
    for (const simox::model::JointPropagation& p : j.propagations)
        out << indent << "    <PropagateJointValue" << quoted("name", p.targetName) << quotedNum("factor", p.factor)
            << "/>\n";
    if (j.scalesVisualization)
        out << indent << "    <ScaleVisualization" << vectorAttributes(j.visualizationScaleFactor) << "/>\n";
    out << indent << "</Joint>\n";
}
} // namespace

} // namespace detail

std::string writeRobot(const simox::model::RobotModel& model, const simox::model::RobotData& data,
                       const RobotWriteOptions& options)
{
    using namespace detail;
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<Robot" << quoted("Type", model.type()) << quoted("StandardName", model.name())
        << quoted("RootNode", model.node(model.root()).name) << ">\n";
    const std::string in1 = "    ", in2 = "        ", in3 = "            ";
    for (NodeIndex i = 0; i < static_cast<NodeIndex>(model.numberOfNodes()); ++i)
    {
        const simox::model::Node& n = model.node(i);
        out << "\n" << in1 << "<RobotNode" << quoted("name", n.name) << ">\n";
        if (!isIdentity(n.localTransform))
            out << matrix4x4Xml(n.localTransform, in2);
        writeJoint(out, n, simox::model::jointValue(model, data, i), in2);
        const bool sameAsVisual = n.visualization.present && n.collision.present &&
                                  n.collision.files.size() == n.visualization.files.size() &&
                                  n.collision.mesh == n.visualization.mesh &&
                                  n.collision.primitives.size() == n.visualization.primitives.size();
        if (n.visualization.present || n.coordinateAxis.enabled)
        {
            std::string visual = geometryXml(n.visualization, "Visualization", in2, sameAsVisual, options.meshFile);
            if (visual.empty())
                visual = in2 + "<Visualization>\n" + in2 + "</Visualization>\n";
            if (n.coordinateAxis.enabled)
            {
                const std::string axis = in3 + "<CoordinateAxis enable=\"true\"" + quotedNum("scaling", n.coordinateAxis.scaling) +
                                         quoted("text", n.coordinateAxis.text) + "/>\n";
                visual.insert(visual.rfind(in2 + "</Visualization>"), axis);
            }
            out << visual;
        }
        if (!sameAsVisual)
            out << geometryXml(n.collision, "CollisionModel", in2, false, options.meshFile);
        out << physicsXml(n.physics, in2);
        if (options.sensors)
            for (const simox::model::SensorSpec& s : model.sensors())
            {
                if (s.node != i)
                    continue;
                out << in2 << "<Sensor" << quoted("type", simox::model::toString(s.type)) << quoted("name", s.name) << ">\n";
                if (s.type != simox::model::SensorSpec::Type::Contact)
                    out << matrix4x4Xml(s.localTransform, in3);
                out << in2 << "</Sensor>\n";
            }
        for (NodeIndex c : n.children)
            out << in2 << "<Child" << quoted("name", model.node(c).name) << "/>\n";
        out << in1 << "</RobotNode>\n";
    }
    if (options.nodeSets)
        for (const simox::model::NodeSetSpec& s : model.nodeSets())
        {
            out << "\n" << in1 << "<RobotNodeSet" << quoted("name", s.name)
                << quoted("kinematicRoot", model.node(s.kinematicRoot).name);
            if (s.tcp != simox::model::kNoIndex)
                out << quoted("tcp", model.node(s.tcp).name);
            out << ">\n";
            for (NodeIndex n : s.nodes)
                out << in2 << "<Node" << quoted("name", model.node(n).name) << "/>\n";
            out << in1 << "</RobotNodeSet>\n";
        }
    if (options.endEffectors)
        for (const simox::model::EndEffectorSpec& e : model.endEffectors())
        {
            out << "\n" << in1 << "<Endeffector" << quoted("name", e.name) << quoted("base", model.node(e.base).name)
                << quoted("tcp", model.node(e.tcp).name) << quoted("gcp", model.node(e.gcp).name) << ">\n";
            for (const simox::model::ConfigurationSpec& p : e.preshapes)
                out << configurationXml(p, "Preshape", in2);
            if (!e.statics.empty())
            {
                out << in2 << "<Static>\n";
                for (NodeIndex s : e.statics)
                    out << in3 << "<Node" << quoted("name", model.node(s).name) << "/>\n";
                out << in2 << "</Static>\n";
            }
            for (const simox::model::ActorSpec& a : e.actors)
            {
                out << in2 << "<Actor" << quoted("name", a.name) << ">\n";
                for (const simox::model::ActorNodeSpec& n : a.nodes)
                {
                    const char* consider = n.considerCollisions == simox::model::ConsiderAll      ? "All"
                                           : n.considerCollisions == simox::model::ConsiderActors ? "Actors"
                                           : n.considerCollisions == simox::model::ConsiderStatic ? "Static"
                                                                                                  : "None";
                    out << in3 << "<Node" << quoted("name", model.node(n.node).name) << quotedNum("direction", n.direction)
                        << quoted("considerCollisions", consider) << "/>\n";
                }
                out << in2 << "</Actor>\n";
            }
            out << in1 << "</Endeffector>\n";
        }
    out << "</Robot>\n";
    return out.str();
}

} // namespace simox::io
