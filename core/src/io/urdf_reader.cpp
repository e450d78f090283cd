// URDF (http://wiki.ros.org/urdf/XML) -> RobotModel. Read with the project's XML parser, so every
// message has the file and line (docs/file-formats.md says why not urdfdom). Lengths are metres
// in the file and millimetres in the model.

#include "mesh_loading.hpp"
#include "model_readers.hpp"
#include "xml_reading.hpp"

#include <simox/core/exception.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_model.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace simox::io::detail
{
namespace fs = std::filesystem;
using simox::model::JointType;
using simox::model::Node;
using simox::model::RobotModelBuilder;

namespace
{
constexpr double kMm = 1000.0;

simox::Pose parseOrigin(const Element* origin)
{
    simox::Pose pose = simox::Pose::Identity();
    if (!origin)
        return pose;
    if (const Attribute* xyz = origin->attribute("xyz"))
        pose.translation() = parseVector3(*origin, *xyz) * kMm;
    if (const Attribute* rpy = origin->attribute("rpy"))
    {
        const Eigen::Vector3d r = parseVector3(*origin, *rpy);
        pose.linear() = simox::math::rpyToRotation(r.x(), r.y(), r.z());
    }
    return pose;
}

double positiveNumber(const Element& e, std::string_view name, double factor)
{
    const Attribute& a = requireAttribute(e, name);
    const double v = parseNumbers(e, a, 1)[0];
    if (!(v > 0.0))
        fail(e, a, "<" + e.name() + "> attribute '" + a.name + "' must be positive, got " + a.value);
    return v * factor;
}

struct UrdfJoint
{
    const Element* element = nullptr;
    std::string name, parent, child;
};

class UrdfReader
{
public:
    UrdfReader(const simox::xml::Document& document, const fs::path& file, const LoadOptions& options)
        : document_(document), file_(file), options_(options)
    {
        baseDir_ = file.empty() ? fs::path() : file.parent_path();
    }

    std::shared_ptr<const simox::model::RobotModel> read()
    {
        const Element* robot = nullptr;
        for (const auto& e : document_.documentNode().children())
            if (e->name() == "robot")
                robot = e.get();
        if (!robot)
            throw simox::Exception(document_.file(), 1, "not a URDF file: expected a <robot> element");
        const std::string robotName = attributeOr(*robot, "name", "");
        if (robotName.empty())
            fail(*robot, "<robot> needs a 'name' attribute");

        // Named colours: top-level <material>s, and those a <visual> defines, which URDF lets
        // other links use by name (urdfdom's rule).
        for (const auto& cp : robot->children())
            if (cp->name() == "material")
                readGlobalMaterial(*cp);
        for (const auto& cp : robot->children())
            if (cp->name() == "link")
                for (const Element* visual : cp->childrenNamed("visual"))
                    for (const Element* m : visual->childrenNamed("material"))
                        if (const Attribute* n = m->attributeExact("name"); n && m->firstChild("color") &&
                                                                             !materials_.count(n->value))
                            materials_[n->value] = Material{readColor(*m)};

        std::map<std::string, RobotModelBuilder::NodeEntry> links;
        std::vector<std::string> linkOrder;
        for (const auto& cp : robot->children())
        {
            if (cp->name() != "link")
                continue;
            RobotModelBuilder::NodeEntry entry = readLink(*cp);
            if (links.count(entry.node.name))
                fail(*cp, "two links are called '" + entry.node.name + "' (the first at line " +
                              std::to_string(links[entry.node.name].node.sourceLine) + ")");
            linkOrder.push_back(entry.node.name);
            links.emplace(entry.node.name, std::move(entry));
        }
        if (links.empty())
            fail(*robot, "<robot name='" + robotName + "'> has no <link>");

        std::vector<UrdfJoint> joints;
        std::map<std::string, const Element*> jointByName;
        std::map<std::string, const UrdfJoint*> parentJointOf;
        for (const auto& cp : robot->children())
            if (cp->name() == "joint")
            {
                UrdfJoint j = readJointHeader(*cp, links);
                if (jointByName.count(j.name))
                    fail(*cp, "two joints are called '" + j.name + "' (the first at line " +
                                  std::to_string(jointByName[j.name]->line()) + ")");
                jointByName[j.name] = cp.get();
                joints.push_back(std::move(j));
            }
        for (const UrdfJoint& j : joints)
        {
            if (auto it = parentJointOf.find(j.child); it != parentJointOf.end())
                fail(*j.element, "link '" + j.child + "' is the child of two joints: '" + it->second->name +
                                     "' (line " + std::to_string(it->second->element->line()) + ") and '" + j.name + "'");
            parentJointOf[j.child] = &j;
        }

        // The root: the one link that is no joint's child.
        std::vector<std::string> roots;
        for (const std::string& l : linkOrder)
            if (!parentJointOf.count(l))
                roots.push_back(l);
        if (roots.size() > 1)
            throw simox::Exception(links[roots[1]].node.sourceFile, links[roots[1]].node.sourceLine,
                                   "the URDF has two root links (links that are no joint's child): '" + roots[0] +
                                       "' (line " + std::to_string(links[roots[0]].node.sourceLine) + ") and '" +
                                       roots[1] + "'; connect them with a joint");
        // A link whose chain of parents does not end at the root is on a cycle.
        for (const std::string& l : linkOrder)
        {
            std::vector<std::string> chain{l};
            std::set<std::string> seen{l};
            std::string at = l;
            while (parentJointOf.count(at))
            {
                at = parentJointOf[at]->parent;
                chain.push_back(at);
                if (!seen.insert(at).second)
                {
                    std::string text;
                    const auto start = std::find(chain.begin(), chain.end(), at);
                    for (auto it = start; it != chain.end(); ++it)
                        text += (it == start ? "'" : " <- '") + *it + "'";
                    const UrdfJoint* j = parentJointOf[at];
                    fail(*j->element, "the joints form a cycle: " + text + " (a URDF is a tree)");
                }
            }
        }
        if (roots.empty())
            fail(*robot, "the URDF has no root link (every link is a joint's child)");

        for (const UrdfJoint& j : joints)
        {
            RobotModelBuilder::NodeEntry& child = links[j.child];
            readJointBody(*j.element, j, child.node);
            RobotModelBuilder::NodeEntry& parent = links[j.parent];
            parent.childNames.push_back(j.child);
            parent.childLines.push_back(j.element->line());
            jointNodes_.emplace_back(j.name, j.child);
            jointParents_.emplace_back(j.name, j.parent);
        }
        // Mimic joints: the followed joint propagates its value (mimic offsets become the
        // follower's joint offset, see docs/file-formats.md).
        for (const UrdfJoint& j : joints)
        {
            const Element* mimic = j.element->firstChild("mimic");
            if (!mimic)
                continue;
            const Attribute& followed = requireAttribute(*mimic, "joint");
            auto it = std::find_if(joints.begin(), joints.end(), [&](const UrdfJoint& o) { return o.name == followed.value; });
            if (it == joints.end())
                fail(*mimic, followed, "<mimic> of joint '" + j.name + "' follows joint '" + followed.value +
                                           "', which the URDF does not have");
            Node& follower = links[j.child].node;
            Node& leader = links[it->child].node;
            if (!leader.joint.isMovable() || !follower.joint.isMovable())
                fail(*mimic, "<mimic>: joint '" + j.name + "' and the joint it follows must both move");
            double multiplier = 1.0, offset = 0.0;
            if (const Attribute* m = mimic->attribute("multiplier"))
                multiplier = parseNumbers(*mimic, *m, 1)[0];
            if (const Attribute* o = mimic->attribute("offset"))
                offset = parseNumbers(*mimic, *o, 1)[0] * (follower.joint.type == JointType::Prismatic ? kMm : 1.0);
            follower.joint.offset += offset;
            simox::model::JointPropagation p;
            p.targetName = follower.name;
            p.factor = multiplier;
            leader.joint.propagations.push_back(p);
        }

        RobotModelBuilder builder(robotName, robotName, roots.front());
        builder.setFilename(file_.has_filename() ? file_.string() : "");
        builder.setSource(robot->file(), robot->line());
        for (const std::string& l : linkOrder)
            builder.addNode(std::move(links[l]));

        if (!options_.noSrdf)
        {
            fs::path srdf = options_.srdf;
            if (srdf.empty() && file_.has_filename())
                for (const fs::path& c : {baseDir_ / (file_.stem().string() + ".srdf"),
                                          baseDir_.parent_path() / "srdf" / (file_.stem().string() + ".srdf")})
                {
                    std::error_code ec;
                    if (fs::is_regular_file(c, ec))
                    {
                        srdf = c;
                        break;
                    }
                }
            if (!srdf.empty())
                applySrdf(srdf, builder, jointNodes_, jointParents_, options_);
        }

        if (options_.robotDescription != RobotDescription::Structure)
        {
            MeshCache cache;
            loadNodeGeometry(builder, options_, cache);
        }
        return builder.build([this](const std::string& f, int line, const std::string& message) {
            if (options_.warnings)
                options_.warnings(simox::Warning{f, line, message});
        });
    }

private:
    struct Material
    {
        std::optional<simox::geometry::Color> color;
    };

    std::optional<simox::geometry::Color> readColor(const Element& material)
    {
        if (const Element* c = material.firstChild("color"))
        {
            const std::vector<double> v = parseNumbers(*c, requireAttribute(*c, "rgba"), 4);
            for (double x : v)
                if (x < 0.0 || x > 1.0)
                    fail(*c, "<color rgba='" + requireAttribute(*c, "rgba").value + "'>: components must lie in [0, 1]");
            return simox::geometry::Color{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                                          static_cast<float>(v[3])};
        }
        return std::nullopt;
    }

    void readGlobalMaterial(const Element& e)
    {
        const std::string name = requireAttribute(e, "name").value;
        materials_[name] = Material{readColor(e)};
    }

    /// Adds the <geometry> of a <visual> or <collision> to `spec`.
    void readGeometry(const Element& owner, const std::string& linkName, simox::model::GeometrySpec& spec)
    {
        // Only geometry that this load's description level loads is worth a missing-mesh warning.
        const bool loaded = owner.name() == "visual" ? options_.robotDescription == RobotDescription::Full
                                                     : options_.robotDescription != RobotDescription::Structure;
        const simox::Pose origin = parseOrigin(owner.firstChild("origin"));
        const Element* geometry = owner.firstChild("geometry");
        if (!geometry)
            fail(owner, "<" + owner.name() + "> of link '" + linkName + "' has no <geometry>");
        const Element* shape = nullptr;
        for (const auto& c : geometry->children())
            if (!shape)
                shape = c.get();
        if (!shape)
            fail(*geometry, "<geometry> of link '" + linkName + "' is empty (expected box, cylinder, sphere or mesh)");
        spec.present = true;
        const std::string kind = shape->name();
        if (kind == "box")
        {
            const Attribute& size = requireAttribute(*shape, "size");
            const Eigen::Vector3d s = parseVector3(*shape, size) * kMm;
            if (!(s.minCoeff() > 0.0))
                fail(*shape, size, "<box size='" + size.value + "'> of link '" + linkName + "': sizes must be positive");
            spec.primitives.push_back(
                {simox::geometry::Box{static_cast<float>(s.x()), static_cast<float>(s.y()), static_cast<float>(s.z())},
                 origin});
        }
        else if (kind == "cylinder")
        {
            // URDF cylinders stand along z, the model's along y: turned +90 degrees about x.
            simox::Pose pose = origin;
            pose.rotate(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()));
            spec.primitives.push_back({simox::geometry::Cylinder{static_cast<float>(positiveNumber(*shape, "radius", kMm)),
                                                                 static_cast<float>(positiveNumber(*shape, "length", kMm))},
                                       pose});
        }
        else if (kind == "sphere")
            spec.primitives.push_back(
                {simox::geometry::Sphere{static_cast<float>(positiveNumber(*shape, "radius", kMm))}, origin});
        else if (kind == "mesh")
        {
            const Attribute& filename = requireAttribute(*shape, "filename");
            simox::model::MeshFileRef ref;
            ref.line = shape->line();
            ref.type = "urdf";
            ref.pose = origin;
            if (const Attribute* scale = shape->attribute("scale"))
            {
                ref.scale = parseVector3(*shape, *scale);
                if (ref.scale.cwiseAbs().minCoeff() == 0.0)
                    fail(*shape, *scale, "<mesh scale='" + scale->value + "'> of link '" + linkName +
                                             "': a scale of 0 flattens the mesh");
            }
            std::string searched;
            const std::optional<fs::path> path = resolveModelFile(filename.value, baseDir_, options_, &searched);
            if (!path && !loaded)
            {
                ref.path = filename.value; // kept as written: nothing reads it in this load
                spec.files.push_back(std::move(ref));
                return;
            }
            if (!path)
            {
                const std::string text = "link '" + linkName + "': mesh '" + filename.value +
                                         "' not found (searched " + searched + ")";
                if (options_.strict)
                    fail(*shape, filename, text);
                warn(options_.warnings, *shape, text);
                return;
            }
            ref.path = path->string();
            spec.files.push_back(std::move(ref));
        }
        else
            fail(*shape, "<" + kind + "> in <geometry> of link '" + linkName +
                             "' (expected box, cylinder, sphere or mesh)");

        if (const Element* material = owner.firstChild("material"))
        {
            const std::string name = attributeOr(*material, "name", "");
            std::optional<simox::geometry::Color> color = readColor(*material);
            if (!color && !name.empty())
            {
                auto it = materials_.find(name);
                if (it != materials_.end())
                    color = it->second.color;
                else if (!material->firstChild("texture"))
                    warn(options_.warnings, *material, "link '" + linkName + "': unknown material '" + name + "'");
            }
            if (color)
            {
                spec.color = color;
                spec.materialName = name;
            }
        }
    }

    RobotModelBuilder::NodeEntry readLink(const Element& e)
    {
        RobotModelBuilder::NodeEntry entry;
        Node& node = entry.node;
        node.name = requireAttribute(e, "name").value;
        if (node.name.empty())
            fail(e, "<link> has an empty name");
        node.sourceFile = e.file();
        node.sourceLine = e.line();
        node.joint.type = JointType::Fixed;
        node.joint.limits = {0.0, 0.0, false};
        for (const auto& cp : e.children())
        {
            const Element& c = *cp;
            if (c.name() == "visual")
                readGeometry(c, node.name, node.visualization);
            else if (c.name() == "collision")
                readGeometry(c, node.name, node.collision);
            else if (c.name() == "inertial")
            {
                simox::model::Physics& p = node.physics;
                p.specified = true;
                const simox::Pose origin = parseOrigin(c.firstChild("origin"));
                if (const Element* mass = c.firstChild("mass"))
                {
                    p.massKg = parseNumbers(*mass, requireAttribute(*mass, "value"), 1)[0];
                    if (p.massKg < 0.0)
                        fail(*mass, "<mass> of link '" + node.name + "' is negative");
                }
                p.comLocation = simox::model::Physics::CoMLocation::Custom;
                p.localCoM = origin.translation();
                if (const Element* inertia = c.firstChild("inertia"))
                {
                    auto get = [&](const char* n) { return parseNumbers(*inertia, requireAttribute(*inertia, n), 1)[0]; };
                    // Each value read before the comma initializer: a throw inside one would end it
                    // unfinished, which Eigen asserts on (found by fuzz_urdf).
                    const double ixx = get("ixx"), ixy = get("ixy"), ixz = get("ixz");
                    const double iyy = get("iyy"), iyz = get("iyz"), izz = get("izz");
                    Eigen::Matrix3d I;
                    I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
                    // Given in the inertial frame; the model keeps it in the link frame's axes.
                    p.inertia = origin.linear() * I * origin.linear().transpose();
                    p.inertiaGiven = true;
                }
            }
        }
        if (node.collision.present && node.collision.files.empty() && node.collision.primitives.empty())
            node.collision.present = false;
        if (node.visualization.present && node.visualization.files.empty() && node.visualization.primitives.empty())
            node.visualization.present = false;
        return entry;
    }

    UrdfJoint readJointHeader(const Element& e, const std::map<std::string, RobotModelBuilder::NodeEntry>& links)
    {
        UrdfJoint j;
        j.element = &e;
        j.name = requireAttribute(e, "name").value;
        const Element* parent = e.firstChild("parent");
        const Element* child = e.firstChild("child");
        if (!parent)
            fail(e, "joint '" + j.name + "' has no <parent link=...>");
        if (!child)
            fail(e, "joint '" + j.name + "' has no <child link=...>");
        j.parent = requireAttribute(*parent, "link").value;
        j.child = requireAttribute(*child, "link").value;
        if (!links.count(j.parent))
            fail(*parent, "joint '" + j.name + "': parent link '" + j.parent + "' is not a <link> of the URDF");
        if (!links.count(j.child))
            fail(*child, "joint '" + j.name + "': child link '" + j.child + "' is not a <link> of the URDF");
        if (j.parent == j.child)
            fail(e, "joint '" + j.name + "' connects link '" + j.parent + "' to itself");
        return j;
    }

    void readJointBody(const Element& e, const UrdfJoint& j, Node& node)
    {
        const Attribute* typeAttribute = e.attribute("type");
        if (!typeAttribute || typeAttribute->value.empty())
            fail(e, "joint '" + j.name + "' has no type (expected revolute, continuous, prismatic, fixed, floating or planar)");
        const std::string& type = typeAttribute->value;
        simox::model::Joint& joint = node.joint;
        joint.name = j.name;
        node.localTransform = parseOrigin(e.firstChild("origin"));
        Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
        if (const Element* a = e.firstChild("axis"))
        {
            axis = parseVector3(*a, requireAttribute(*a, "xyz"));
            if (axis.norm() < 1e-12)
                fail(*a, "joint '" + j.name + "': <axis> is the zero vector");
            axis.normalize();
        }
        const Element* limit = e.firstChild("limit");
        auto number = [&](const Element& el, const char* name, double fallback) {
            const Attribute* a = el.attribute(name);
            return a ? parseNumbers(el, *a, 1)[0] : fallback;
        };
        if (type == "fixed")
        {
            joint.type = JointType::Fixed;
            joint.limits = {0.0, 0.0, false};
            return;
        }
        if (type == "revolute" || type == "continuous" || type == "prismatic")
        {
            joint.type = type == "prismatic" ? JointType::Prismatic : JointType::Revolute;
            joint.axis = axis;
            const double f = type == "prismatic" ? kMm : 1.0;
            if (type == "continuous")
                joint.limits = {-M_PI, M_PI, true};
            else
            {
                if (!limit)
                    fail(e, "joint '" + j.name + "' of type " + type + " needs a <limit lower upper effort velocity>");
                joint.limits.lo = number(*limit, "lower", 0.0) * f;
                joint.limits.hi = number(*limit, "upper", 0.0) * f;
                joint.limits.limitless = false;
                if (joint.limits.lo > joint.limits.hi)
                    fail(*limit, "joint '" + j.name + "': lower limit above the upper one");
            }
            if (limit)
            {
                if (const Attribute* v = limit->attribute("velocity"))
                    joint.maxVelocity = parseNumbers(*limit, *v, 1)[0];
                if (const Attribute* t = limit->attribute("effort"))
                    joint.maxTorque = parseNumbers(*limit, *t, 1)[0];
            }
            return;
        }
        if (type == "floating" || type == "planar")
        {
            // Multi-DoF joints have no scalar limits (URDF ignores <limit> on them too).
            joint.type = type == "floating" ? JointType::Free : JointType::Planar;
            joint.axis = axis; // planar: the plane's normal
            joint.limits = {0.0, 0.0, false};
            return;
        }
        fail(e, *typeAttribute, "joint '" + j.name + "' has unknown type '" + type +
                                    "' (expected revolute, continuous, prismatic, fixed, floating or planar)");
    }

    const simox::xml::Document& document_;
    fs::path file_;
    fs::path baseDir_;
    const LoadOptions& options_;
    std::map<std::string, Material> materials_;
    std::vector<std::pair<std::string, std::string>> jointNodes_;
    std::vector<std::pair<std::string, std::string>> jointParents_;
};

class UrdfModelReader final : public ModelReader
{
public:
    ModelFormat format() const override { return ModelFormat::Urdf; }
    std::shared_ptr<const simox::model::RobotModel> read(const simox::xml::Document& document, const fs::path& file,
                                                         const LoadOptions& options) const override
    {
        return UrdfReader(document, file, withWarningSink(options)).read();
    }
};
} // namespace

const ModelReader& urdfReader()
{
    static const UrdfModelReader reader;
    return reader;
}

} // namespace simox::io::detail
