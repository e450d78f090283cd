#include <simox/io/urdf_writer.hpp>

#include "xml_reading.hpp"
#include "xml_writing.hpp"

#include <simox/core/exception.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>

#include <sstream>
#include <variant>

namespace simox::io
{
namespace
{
namespace fs = std::filesystem;
using detail::formatNumber;
using detail::xmlAttribute;
using simox::model::JointType;
using simox::model::NodeIndex;

std::string metres(double mm) { return formatNumber(mm / 1000.0); }

std::string triple(const Eigen::Vector3d& v, bool toMetres)
{
    return toMetres ? metres(v.x()) + " " + metres(v.y()) + " " + metres(v.z())
                    : formatNumber(v.x()) + " " + formatNumber(v.y()) + " " + formatNumber(v.z());
}

std::string origin(const simox::Pose& p, const std::string& indent)
{
    if (p.matrix() == Eigen::Matrix4d::Identity())
        return "";
    return indent + "<origin" + xmlAttribute("xyz", triple(p.translation(), true)) +
           xmlAttribute("rpy", triple(simox::math::rotationToRpy(p.linear()), false)) + "/>\n";
}

std::string meshName(const std::string& path, const UrdfWriteOptions& options)
{
    const fs::path p = fs::path(options.meshFile ? options.meshFile(path) : path).lexically_normal();
    for (const auto& [name, dir] : options.packages)
    {
        const fs::path rel = p.lexically_relative(fs::absolute(dir).lexically_normal());
        if (!rel.empty() && *rel.begin() != "..")
            return "package://" + name + "/" + rel.generic_string();
    }
    if (!options.relativeTo.empty())
    {
        const fs::path rel = p.lexically_relative(fs::absolute(options.relativeTo).lexically_normal());
        if (!rel.empty())
            return rel.generic_string();
    }
    return p.generic_string();
}

void writeGeometry(std::ostringstream& out, const simox::model::GeometrySpec& spec, const std::string& tag,
                   const UrdfWriteOptions& options)
{
    if (!spec.present)
        return;
    auto material = [&]() -> std::string {
        if (tag != "visual" || !spec.color)
            return "";
        const simox::geometry::Color& c = *spec.color;
        const std::string name = spec.materialName.empty() ? "" : xmlAttribute("name", spec.materialName);
        return "      <material" + (name.empty() ? xmlAttribute("name", "") : name) + "><color" +
               xmlAttribute("rgba", formatNumber(c.r) + " " + formatNumber(c.g) + " " + formatNumber(c.b) + " " +
                                        formatNumber(c.a)) +
               "/></material>\n";
    };
    for (const simox::geometry::PlacedPrimitive& p : spec.primitives)
    {
        simox::Pose pose = p.pose;
        std::string shape;
        if (const auto* box = std::get_if<simox::geometry::Box>(&p.shape))
            shape = "<box" + xmlAttribute("size", metres(box->width) + " " + metres(box->height) + " " + metres(box->depth)) + "/>";
        else if (const auto* sphere = std::get_if<simox::geometry::Sphere>(&p.shape))
            shape = "<sphere" + xmlAttribute("radius", metres(sphere->radius)) + "/>";
        else if (const auto* cylinder = std::get_if<simox::geometry::Cylinder>(&p.shape))
        {
            pose.rotate(Eigen::AngleAxisd(-M_PI / 2.0, Eigen::Vector3d::UnitX())); // the model's y-up -> URDF's z-up
            shape = "<cylinder" + xmlAttribute("radius", metres(cylinder->radius)) +
                    xmlAttribute("length", metres(cylinder->height)) + "/>";
        }
        out << "    <" << tag << ">\n"
            << origin(pose, "      ") << "      <geometry>" << shape << "</geometry>\n"
            << material() << "    </" << tag << ">\n";
    }
    for (const simox::model::MeshFileRef& f : spec.files)
    {
        if (f.scale.x() * f.scale.y() * f.scale.z() == 0.0)
            throw simox::Exception("writeUrdf: mesh '" + f.path + "' has a scale of 0");
        out << "    <" << tag << ">\n"
            << origin(f.pose, "      ") << "      <geometry><mesh" << xmlAttribute("filename", meshName(f.path, options));
        if (f.scale != Eigen::Vector3d::Ones())
            out << xmlAttribute("scale", triple(f.scale, false));
        out << "/></geometry>\n" << material() << "    </" << tag << ">\n";
    }
}

void writeInertial(std::ostringstream& out, const simox::model::Physics& p)
{
    if (!p.specified && p.massKg == 0.0)
        return;
    out << "    <inertial>\n";
    if (!p.localCoM.isZero(0.0))
        out << "      <origin" << xmlAttribute("xyz", triple(p.localCoM, true)) << "/>\n";
    out << "      <mass" << xmlAttribute("value", formatNumber(p.massKg)) << "/>\n";
    const Eigen::Matrix3d& I = p.inertia;
    out << "      <inertia" << xmlAttribute("ixx", formatNumber(I(0, 0))) << xmlAttribute("ixy", formatNumber(I(0, 1)))
        << xmlAttribute("ixz", formatNumber(I(0, 2))) << xmlAttribute("iyy", formatNumber(I(1, 1)))
        << xmlAttribute("iyz", formatNumber(I(1, 2))) << xmlAttribute("izz", formatNumber(I(2, 2))) << "/>\n";
    out << "    </inertial>\n";
}

std::string jointName(const simox::model::Node& n) { return n.joint.name.empty() ? n.name : n.joint.name; }
} // namespace

std::string writeUrdf(const simox::model::RobotModel& model, const UrdfWriteOptions& options)
{
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!-- written by simox::io::writeUrdf -->\n<robot"
        << xmlAttribute("name", model.name().empty() ? model.type() : model.name()) << ">\n";
    // Who propagates into each node: its <mimic>.
    std::vector<std::pair<NodeIndex, double>> leader(model.numberOfNodes(), {simox::model::kNoIndex, 0.0});
    for (NodeIndex i = 0; i < static_cast<NodeIndex>(model.numberOfNodes()); ++i)
        for (const simox::model::JointPropagation& p : model.node(i).joint.propagations)
        {
            if (leader[static_cast<std::size_t>(p.target)].first != simox::model::kNoIndex)
                throw simox::Exception("writeUrdf: node '" + model.node(p.target).name +
                                       "' follows two joints; a URDF <mimic> follows one");
            leader[static_cast<std::size_t>(p.target)] = {i, p.factor};
        }
    const simox::model::Node& root = model.node(model.root());
    const bool rootMoves = root.localTransform.matrix() != Eigen::Matrix4d::Identity() || root.joint.isMovable();
    if (rootMoves)
        out << "  <link" << xmlAttribute("name", root.name + "_base") << "/>\n";
    for (NodeIndex i = 0; i < static_cast<NodeIndex>(model.numberOfNodes()); ++i)
    {
        const simox::model::Node& n = model.node(i);
        out << "  <link" << xmlAttribute("name", n.name) << ">\n";
        writeInertial(out, n.physics);
        writeGeometry(out, n.visualization, "visual", options);
        writeGeometry(out, n.visualization.useAsCollisionModel ? n.visualization : n.collision, "collision", options);
        out << "  </link>\n";
    }
    for (NodeIndex i = 0; i < static_cast<NodeIndex>(model.numberOfNodes()); ++i)
    {
        const simox::model::Node& n = model.node(i);
        if (i == model.root() && !rootMoves)
            continue;
        const simox::model::Joint& j = n.joint;
        // q_eff = q + offset: the offset's motion goes into the origin (same axis, so it commutes).
        simox::Pose at = n.localTransform;
        if (j.isMovable() && !simox::model::isMultiDof(j.type) && j.offset != 0.0)
            at = at * simox::model::jointMotion(j, 0.0);
        if (j.type == JointType::Spherical)
            throw simox::Exception(n.sourceFile, n.sourceLine,
                                   "writeUrdf: node <" + n.name + "> has a spherical (ball) joint, which URDF does not have "
                                   "(write Simox XML instead)");
        const char* type = j.type == JointType::Fixed           ? "fixed"
                           : j.type == JointType::Prismatic     ? "prismatic"
                           : j.type == JointType::Planar        ? "planar"
                           : j.type == JointType::Free          ? "floating"
                           : j.limits.limitless                 ? "continuous"
                                                                : "revolute";
        out << "  <joint" << xmlAttribute("name", jointName(n)) << xmlAttribute("type", type) << ">\n"
            << "    <parent" << xmlAttribute("link", i == model.root() ? n.name + "_base" : model.node(n.parent).name)
            << "/>\n"
            << "    <child" << xmlAttribute("link", n.name) << "/>\n"
            << origin(at, "    ");
        if (j.type == JointType::Planar)
            out << "    <axis" << xmlAttribute("xyz", triple(j.axis.normalized(), false)) << "/>\n";
        if (j.isMovable() && !simox::model::isMultiDof(j.type))
        {
            // Prismatic: the model moves q * axis (axis as written); URDF q * unit axis, in metres.
            const double length = j.type == JointType::Prismatic ? j.axis.norm() : 1.0;
            const double f = j.type == JointType::Prismatic ? length / 1000.0 : 1.0;
            out << "    <axis" << xmlAttribute("xyz", triple(j.axis / length, false)) << "/>\n";
            out << "    <limit";
            if (!j.limits.limitless)
                out << xmlAttribute("lower", formatNumber(j.limits.lo * f)) << xmlAttribute("upper", formatNumber(j.limits.hi * f));
            out << xmlAttribute("effort", formatNumber(j.maxTorque >= 0 ? j.maxTorque : 0.0))
                << xmlAttribute("velocity", formatNumber(j.maxVelocity >= 0 ? j.maxVelocity : 0.0)) << "/>\n";
            const auto [lead, factor] = leader[static_cast<std::size_t>(i)];
            if (lead != simox::model::kNoIndex)
                out << "    <mimic" << xmlAttribute("joint", jointName(model.node(lead)))
                    << xmlAttribute("multiplier", formatNumber(factor)) << "/>\n";
        }
        out << "  </joint>\n";
    }
    out << "</robot>\n";
    return out.str();
}

} // namespace simox::io
