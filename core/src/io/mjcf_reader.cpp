// MJCF (MuJoCo's XML, https://mujoco.readthedocs.io/en/stable/XMLreference.html) -> RobotModel.
// The worldbody is the root node "world"; every body a node of its name whose frame is the body
// frame. A body's joints come in document order, each about its own `pos`: a joint at the body
// origin is carried by the body's node, any other by a node of the joint's name in between
// (docs/file-formats.md). Lengths are metres in the file, millimetres in the model.

#include "mesh_loading.hpp"
#include "model_readers.hpp"
#include "xml_reading.hpp"

#include <simox/core/input_file.hpp>
#include <simox/core/exception.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_model.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <sstream>
#include <cmath>
#include <map>
#include <memory>

namespace simox::io::detail
{
namespace fs = std::filesystem;
using simox::model::JointType;
using simox::model::Node;
using simox::model::RobotModelBuilder;

namespace
{
constexpr double kMm = 1000.0;

/// Attribute values of one element kind (joint, geom, ...) set by a default class.
using Defaults = std::map<std::string, std::map<std::string, std::string>>;

/// An element's attribute as MJCF resolves it: on the element, else in its class (the
/// element's `class`, else the enclosing childclass, else "main"), whose values include its
/// parent classes'.
class Resolved
{
public:
    Resolved(const Element& e, const std::map<std::string, std::string>* defaults) : e_(e), defaults_(defaults) {}
    const Element& element() const { return e_; }
    /// The value and the line it counts for (the element's when it comes from a class).
    std::optional<std::string> get(const std::string& name) const
    {
        if (const Attribute* a = e_.attributeExact(name))
            return a->value;
        if (defaults_)
            if (auto it = defaults_->find(name); it != defaults_->end())
                return it->second;
        return std::nullopt;
    }
    std::vector<double> numbers(const std::string& name, std::size_t count) const
    {
        const std::optional<std::string> v = get(name);
        simox::xml::Attribute a{name, v.value_or(""), e_.line()};
        if (const Attribute* own = e_.attributeExact(name))
            a.line = own->line;
        return parseNumbers(e_, a, count);
    }
    /// Between `min` and `max` numbers (MJCF `size` has as many as the type needs).
    std::vector<double> someNumbers(const std::string& name) const
    {
        const std::optional<std::string> v = get(name);
        std::vector<double> out;
        std::stringstream s(v.value_or(""));
        double x;
        while (s >> x)
        {
            if (!std::isfinite(x))
                fail(e_, "<" + e_.name() + "> attribute '" + name + "' has a non-finite number");
            out.push_back(x);
        }
        if (!s.eof())
            fail(e_, "<" + e_.name() + "> attribute '" + name + "': expected numbers, got \"" + v.value_or("") + "\"");
        return out;
    }

private:
    const Element& e_;
    const std::map<std::string, std::string>* defaults_;
};

class MjcfReader
{
public:
    MjcfReader(const simox::xml::Document& document, const fs::path& file, const LoadOptions& options)
        : document_(document), file_(file), options_(options)
    {
    }

    std::shared_ptr<const simox::model::RobotModel> read()
    {
        const Element* root = nullptr;
        for (const auto& e : document_.documentNode().children())
            if (e->name() == "mujoco")
                root = e.get();
        if (!root)
            throw simox::Exception(document_.file(), 1, "not an MJCF file: expected a <mujoco> element");
        const std::string modelName = attributeOr(*root, "model", "mujoco");
        const fs::path baseDir = file_.has_filename() ? file_.parent_path() : file_;
        std::vector<std::pair<const Element*, fs::path>> sections;
        includeStack_.push_back(file_.has_filename() ? fs::weakly_canonical(file_).string() : "<string>");
        expand(*root, baseDir, sections);

        for (const auto& [e, dir] : sections)
            if (e->name() == "compiler")
            {
                if (const Attribute* a = e->attributeExact("angle"))
                {
                    if (a->value != "degree" && a->value != "radian")
                        fail(*e, *a, "<compiler angle='" + a->value + "'>: expected degree or radian");
                    degrees_ = a->value == "degree";
                }
                if (const Attribute* a = e->attributeExact("meshdir"))
                    meshDir_ = dir / a->value;
                if (const Attribute* a = e->attributeExact("autolimits"))
                    autoLimits_ = a->value == "true";
                if (const Attribute* a = e->attributeExact("eulerseq"))
                {
                    if (a->value.size() != 3)
                        fail(*e, *a, "<compiler eulerseq='" + a->value + "'>: expected three of x, y, z, X, Y, Z");
                    eulerSeq_ = a->value;
                }
            }
        if (meshDir_.empty())
            meshDir_ = baseDir;
        for (const auto& [e, dir] : sections)
            if (e->name() == "default")
                readDefault(*e, "main", nullptr);
        for (const auto& [e, dir] : sections)
            if (e->name() == "asset")
                readAssets(*e, dir);

        RobotModelBuilder::NodeEntry world;
        world.node.name = "world";
        world.node.sourceFile = root->file();
        world.node.sourceLine = root->line();
        world.node.joint.limits = {0.0, 0.0, false};
        std::vector<const Element*> worldBodies;
        for (const auto& [e, dir] : sections)
            if (e->name() == "worldbody")
            {
                for (const auto& c : e->children())
                    if (c->name() == "body")
                        worldBodies.push_back(c.get());
                    else if (c->name() == "geom")
                        readGeom(*c, "main", world.node);
            }
        for (const Element* b : worldBodies)
        {
            world.childNames.push_back(readBody(*b, "main", "world"));
            world.childLines.push_back(b->line());
        }
        nodes_.insert(nodes_.begin(), std::move(world));

        RobotModelBuilder builder(modelName, modelName, "world");
        builder.setFilename(file_.has_filename() ? file_.string() : "");
        builder.setSource(root->file(), root->line());
        for (RobotModelBuilder::NodeEntry& n : nodes_)
            builder.addNode(std::move(n));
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
    /// The top-level sections of `root` with every <include> replaced by the included file's.
    void expand(const Element& root, const fs::path& dir, std::vector<std::pair<const Element*, fs::path>>& out)
    {
        for (const auto& cp : root.children())
        {
            if (cp->name() != "include")
            {
                out.emplace_back(cp.get(), dir);
                continue;
            }
            const Attribute& f = requireAttribute(*cp, "file");
            const fs::path path = (dir / f.value).lexically_normal();
            if (const std::string why = simox::whyNotARegularFile(path); !why.empty())
                fail(*cp, f, "<include file='" + f.value + "'>: " + why + " (" + path.string() + ")");
            const std::string canonical = fs::weakly_canonical(path).string();
            if (std::find(includeStack_.begin(), includeStack_.end(), canonical) != includeStack_.end())
                fail(*cp, f, "<include file='" + f.value + "'> includes itself");
            includeStack_.push_back(canonical);
            included_.push_back(std::make_unique<simox::xml::Document>(simox::xml::Document::parseFile(path.string())));
            const simox::xml::Document& d = *included_.back();
            const Element* mujoco = d.findTopLevel("mujoco");
            if (!mujoco)
                fail(d.root(), "an included MJCF file needs a <mujoco> element");
            expand(*mujoco, path.parent_path(), out);
            includeStack_.pop_back();
        }
    }

    void readDefault(const Element& e, const std::string& name, const Defaults* parent)
    {
        Defaults d = parent ? *parent : Defaults{};
        for (const auto& cp : e.children())
        {
            if (cp->name() == "default")
                continue;
            for (const Attribute& a : cp->attributes())
                d[cp->name()][a.name] = a.value;
        }
        classes_[name] = d;
        for (const auto& cp : e.children())
            if (cp->name() == "default")
                readDefault(*cp, requireAttribute(*cp, "class").value, &classes_[name]);
    }

    Resolved resolve(const Element& e, const std::string& childClass)
    {
        std::string cls = childClass;
        if (const Attribute* c = e.attributeExact("class"))
        {
            cls = c->value;
            if (!classes_.count(cls))
                fail(e, *c, "<" + e.name() + " class='" + cls + "'>: no such default class");
        }
        auto it = classes_.find(cls);
        if (it == classes_.end())
            return Resolved(e, nullptr);
        auto kind = it->second.find(e.name());
        return Resolved(e, kind == it->second.end() ? nullptr : &kind->second);
    }

    void readAssets(const Element& asset, const fs::path& dir)
    {
        for (const auto& cp : asset.children())
        {
            const Element& c = *cp;
            Resolved r = resolve(c, "main");
            if (c.name() == "mesh")
            {
                const Attribute& file = requireAttribute(c, "file");
                std::string name = attributeOr(c, "name", "");
                if (name.empty())
                    name = fs::path(file.value).stem().string();
                MeshAsset m;
                m.line = c.line();
                if (r.get("scale"))
                    m.scale = Eigen::Map<const Eigen::Vector3d>(r.numbers("scale", 3).data());
                const fs::path base = c.attributeExact("file") && fs::path(file.value).is_absolute() ? fs::path() : meshDir_;
                (void)dir;
                m.path = (base / file.value).lexically_normal();
                meshes_[name] = m;
            }
            else if (c.name() == "material")
            {
                const std::string name = requireAttribute(c, "name").value;
                if (r.get("rgba"))
                {
                    const std::vector<double> v = r.numbers("rgba", 4);
                    materials_[name] = simox::geometry::Color{static_cast<float>(v[0]), static_cast<float>(v[1]),
                                                              static_cast<float>(v[2]), static_cast<float>(v[3])};
                }
            }
        }
    }

    Eigen::Matrix3d orientation(const Resolved& r)
    {
        const Element& e = r.element();
        if (r.get("quat"))
        {
            const std::vector<double> q = r.numbers("quat", 4);
            Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
            if (quat.norm() < 1e-12)
                fail(e, "<" + e.name() + "> quat is zero");
            return quat.normalized().toRotationMatrix();
        }
        const double f = degrees_ ? M_PI / 180.0 : 1.0;
        if (r.get("axisangle"))
        {
            const std::vector<double> a = r.numbers("axisangle", 4);
            const Eigen::Vector3d axis(a[0], a[1], a[2]);
            if (axis.norm() < 1e-12)
                fail(e, "<" + e.name() + "> axisangle has a zero axis");
            return Eigen::AngleAxisd(a[3] * f, axis.normalized()).toRotationMatrix();
        }
        if (r.get("euler"))
        {
            const std::vector<double> a = r.numbers("euler", 3);
            Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
            for (int i = 0; i < 3; ++i)
            {
                const char c = eulerSeq_[static_cast<std::size_t>(i)];
                const int k = std::tolower(c) - 'x';
                if (k < 0 || k > 2)
                    fail(e, "<compiler eulerseq='" + eulerSeq_ + "'>: expected x, y or z");
                const Eigen::Matrix3d step = Eigen::AngleAxisd(a[static_cast<std::size_t>(i)] * f, Eigen::Vector3d::Unit(k)).toRotationMatrix();
                // lower case: axes that move with the frame (post-multiply); upper case: fixed axes.
                m = std::islower(c) ? Eigen::Matrix3d(m * step) : Eigen::Matrix3d(step * m);
            }
            return m;
        }
        if (r.get("xyaxes"))
        {
            // MuJoCo: the frame's x and y axes; y is made orthogonal to x, z = x cross y.
            const std::vector<double> a = r.numbers("xyaxes", 6);
            const Eigen::Vector3d x(a[0], a[1], a[2]);
            Eigen::Vector3d y(a[3], a[4], a[5]);
            if (x.norm() < 1e-12)
                fail(e, "<" + e.name() + "> xyaxes: the x axis is the zero vector");
            y -= y.dot(x.normalized()) * x.normalized();
            if (y.norm() < 1e-12)
                fail(e, "<" + e.name() + "> xyaxes: the y axis is parallel to the x axis");
            Eigen::Matrix3d m;
            m.col(0) = x.normalized();
            m.col(1) = y.normalized();
            m.col(2) = m.col(0).cross(m.col(1));
            return m;
        }
        if (r.get("zaxis"))
        {
            // MuJoCo: the smallest rotation that takes (0, 0, 1) to the given z axis.
            const std::vector<double> a = r.numbers("zaxis", 3);
            const Eigen::Vector3d z(a[0], a[1], a[2]);
            if (z.norm() < 1e-12)
                fail(e, "<" + e.name() + "> zaxis is the zero vector");
            return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
        }
        return Eigen::Matrix3d::Identity();
    }

    simox::Pose pose(const Resolved& r)
    {
        simox::Pose p = simox::Pose::Identity();
        if (r.get("pos"))
            p.translation() = Eigen::Map<const Eigen::Vector3d>(r.numbers("pos", 3).data()) * kMm;
        p.linear() = orientation(r);
        return p;
    }

    void readGeom(const Element& e, const std::string& childClass, Node& node)
    {
        Resolved r = resolve(e, childClass);
        const std::string type = r.get("type").value_or("sphere");
        const bool visualOnly = r.get("contype").value_or("1") == "0" && r.get("conaffinity").value_or("1") == "0";
        simox::model::GeometrySpec& spec = visualOnly ? node.visualization : node.collision;
        simox::Pose at = pose(r);
        std::vector<double> size = r.someNumbers("size");
        auto need = [&](std::size_t n) {
            if (size.size() < n)
                fail(e, "<geom type='" + type + "'> needs " + std::to_string(n) + " size numbers, got " +
                            std::to_string(size.size()));
            for (std::size_t i = 0; i < n; ++i)
                if (!(size[i] > 0.0))
                    fail(e, "<geom type='" + type + "'>: sizes must be positive");
        };
        auto cylinderPose = [&](const simox::Pose& p) {
            simox::Pose q = p;
            q.rotate(Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX())); // z-up -> the model's y-up
            return q;
        };
        if (r.get("fromto") && type != "cylinder" && type != "capsule")
            fail(e, "<geom type='" + type + "' fromto=...>: fromto is read for cylinders and capsules only; give pos, "
                    "size and an orientation");
        if (type == "box")
        {
            need(3);
            spec.primitives.push_back({simox::geometry::Box{static_cast<float>(2 * size[0] * kMm), static_cast<float>(2 * size[1] * kMm),
                                                            static_cast<float>(2 * size[2] * kMm)},
                                       at});
        }
        else if (type == "sphere")
        {
            need(1);
            spec.primitives.push_back({simox::geometry::Sphere{static_cast<float>(size[0] * kMm)}, at});
        }
        else if (type == "cylinder" || type == "capsule")
        {
            if (r.get("fromto"))
            {
                // MuJoCo: the axis runs from the first point to the second; size holds the radius
                // only, and fromto replaces pos and the orientation.
                const std::vector<double> f = r.numbers("fromto", 6);
                const Eigen::Vector3d from(f[0], f[1], f[2]), to(f[3], f[4], f[5]);
                if ((to - from).norm() < 1e-12)
                    fail(e, "<geom type='" + type + "' fromto=...>: the two points coincide");
                need(1);
                size.resize(2);
                size[1] = 0.5 * (to - from).norm();
                at = simox::Pose::Identity();
                at.translation() = 0.5 * (from + to) * kMm;
                at.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to - from).toRotationMatrix();
            }
            need(2);
            const float radius = static_cast<float>(size[0] * kMm), half = static_cast<float>(size[1] * kMm);
            spec.primitives.push_back({simox::geometry::Cylinder{radius, 2 * half}, cylinderPose(at)});
            if (type == "capsule") // a capsule is that cylinder and a sphere on each end
                for (double sign : {-1.0, 1.0})
                {
                    simox::Pose end = at;
                    end.translate(Eigen::Vector3d(0, 0, sign * half));
                    spec.primitives.push_back({simox::geometry::Sphere{radius}, end});
                }
        }
        else if (type == "mesh")
        {
            const std::optional<std::string> meshName = r.get("mesh");
            if (!meshName)
                fail(e, "<geom type='mesh'> names no mesh");
            auto it = meshes_.find(*meshName);
            if (it == meshes_.end())
                fail(e, "<geom mesh='" + *meshName + "'>: no such <mesh> in <asset>");
            simox::model::MeshFileRef ref;
            ref.type = "mjcf";
            ref.line = e.line();
            ref.pose = at;
            ref.scale = it->second.scale;
            std::error_code ec;
            if (!fs::is_regular_file(it->second.path, ec))
            {
                const std::string text = "body '" + node.name + "': mesh file '" + it->second.path.string() + "' not found";
                if (options_.strict)
                    fail(e, text);
                warn(options_.warnings, e, text);
                return;
            }
            ref.path = it->second.path.string();
            spec.files.push_back(std::move(ref));
        }
        else
        {
            warn(options_.warnings, e, "<geom type='" + type + "'> of body '" + node.name + "' is not kept (no such shape in the model)");
            return;
        }
        spec.present = true;
        std::optional<simox::geometry::Color> color;
        if (const std::optional<std::string> m = r.get("material"))
            if (auto it = materials_.find(*m); it != materials_.end())
                color = it->second;
        if (e.attributeExact("rgba") || (!color && r.get("rgba")))
        {
            const std::vector<double> v = r.numbers("rgba", 4);
            color = simox::geometry::Color{static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                                           static_cast<float>(v[3])};
        }
        if (color && !spec.color)
            spec.color = color;
    }

    /// Reads a body and its subtree; returns the name of the first node of its chain.
    std::string readBody(const Element& e, const std::string& parentClass, const std::string& parentName)
    {
        const std::string childClass = attributeOr(e, "childclass", parentClass);
        if (e.attributeExact("childclass") && !classes_.count(childClass))
            fail(e, "<body childclass='" + childClass + "'>: no such default class");
        std::string name = attributeOr(e, "name", "");
        if (name.empty())
            name = "body_" + std::to_string(unnamed_++);
        Resolved self = resolve(e, parentClass);
        const simox::Pose bodyPose = pose(self);

        // The joints in document order, each about its own pos.
        std::vector<RobotModelBuilder::NodeEntry> chain;
        simox::Pose pending = bodyPose; // from the last chain node's frame to where the next joint sits
        std::vector<const Element*> joints;
        for (const auto& cp : e.children())
            if (cp->name() == "joint" || cp->name() == "freejoint")
                joints.push_back(cp.get());
        RobotModelBuilder::NodeEntry body;
        body.node.name = name;
        body.node.sourceFile = e.file();
        body.node.sourceLine = e.line();
        body.node.joint.limits = {0.0, 0.0, false};
        for (std::size_t i = 0; i < joints.size(); ++i)
        {
            const Element& je = *joints[i];
            Resolved r = resolve(je, childClass);
            const std::string type = je.name() == "freejoint" ? "free" : r.get("type").value_or("hinge");
            if (type != "hinge" && type != "slide" && type != "ball" && type != "free")
                fail(je, "<joint type='" + type + "'>: expected hinge, slide, ball or free");
            simox::model::Joint joint;
            joint.name = attributeOr(je, "name", name + "_joint_" + std::to_string(i));
            if (type == "ball" || type == "free")
            {
                // MuJoCo: a free joint moves the body from its pos/quat (its values here are
                // relative to that frame), a ball joint rotates it about the joint's pos.
                if (type == "free" && parentName != "world")
                    fail(je, "<" + je.name() + "> of body '" + name +
                                 "': a free joint is allowed only in a top-level body (a child of <worldbody>)");
                joint.type = type == "free" ? JointType::Free : JointType::Spherical;
                joint.limits = {0.0, 0.0, false};
            }
            else
                joint.type = type == "hinge" ? JointType::Revolute : JointType::Prismatic;
            Eigen::Vector3d axis = r.get("axis") ? Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(r.numbers("axis", 3).data()))
                                                 : Eigen::Vector3d::UnitZ();
            if (axis.norm() < 1e-12)
                fail(je, "<joint name='" + joint.name + "'>: the axis is the zero vector");
            joint.axis = axis.normalized();
            const std::optional<std::string> limited = r.get("limited");
            const bool hasRange = r.get("range").has_value();
            const bool isLimited = limited ? limited == std::string("true") : (autoLimits_ && hasRange);
            if (isLimited)
            {
                const std::vector<double> range = r.numbers("range", 2);
                const double f = joint.type == JointType::Prismatic ? kMm : (degrees_ ? M_PI / 180.0 : 1.0);
                joint.limits = {range[0] * f, range[1] * f, false};
                if (joint.limits.lo > joint.limits.hi)
                    fail(je, "<joint name='" + joint.name + "'>: range lower bound above the upper one");
            }
            else if (joint.type == JointType::Revolute)
                joint.limits = {-M_PI, M_PI, true};
            else
                joint.limits = {-kMm, kMm, false}; // an unlimited slide: +-1 m, as Simox's default for lengths
            Eigen::Vector3d at = Eigen::Vector3d::Zero();
            if (r.get("pos"))
                at = Eigen::Map<const Eigen::Vector3d>(r.numbers("pos", 3).data()) * kMm;
            const bool last = i + 1 == joints.size();
            if (last && at.isZero(0.0))
            {
                body.node.localTransform = pending;
                body.node.joint = joint;
                pending = simox::Pose::Identity();
                continue;
            }
            RobotModelBuilder::NodeEntry n;
            n.node.name = joint.name;
            n.node.sourceFile = je.file();
            n.node.sourceLine = je.line();
            n.node.localTransform = pending * Eigen::Translation3d(at);
            n.node.joint = joint;
            n.node.joint.name.clear(); // the node is called like the joint
            chain.push_back(std::move(n));
            pending = simox::Pose(Eigen::Translation3d(-at));
        }
        if (!body.node.joint.isMovable())
            body.node.localTransform = pending; // the body pose itself when the body has no joint

        for (const auto& cp : e.children())
        {
            const Element& c = *cp;
            if (c.name() == "geom")
                readGeom(c, childClass, body.node);
            else if (c.name() == "inertial")
            {
                Resolved r = resolve(c, childClass);
                simox::model::Physics& p = body.node.physics;
                p.specified = true;
                p.massKg = r.numbers("mass", 1)[0];
                const simox::Pose ip = pose(r);
                p.comLocation = simox::model::Physics::CoMLocation::Custom;
                p.localCoM = ip.translation();
                Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
                if (r.get("diaginertia"))
                    I.diagonal() = Eigen::Map<const Eigen::Vector3d>(r.numbers("diaginertia", 3).data());
                else if (r.get("fullinertia"))
                {
                    const std::vector<double> v = r.numbers("fullinertia", 6);
                    I << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
                }
                p.inertia = ip.linear() * I * ip.linear().transpose();
                p.inertiaGiven = true;
            }
        }
        if (body.node.collision.present && body.node.collision.files.empty() && body.node.collision.primitives.empty())
            body.node.collision.present = false;
        if (body.node.visualization.present && body.node.visualization.files.empty() &&
            body.node.visualization.primitives.empty())
            body.node.visualization.present = false;
        // A body with collision geoms only is drawn with them.
        if (!body.node.visualization.present && body.node.collision.present)
            body.node.visualization = body.node.collision;

        for (const auto& cp : e.children())
            if (cp->name() == "body")
            {
                body.childNames.push_back(readBody(*cp, childClass, name));
                body.childLines.push_back(cp->line());
            }
        // Chain: joint nodes in order, then the body.
        const std::string first = chain.empty() ? name : chain.front().node.name;
        for (std::size_t i = 0; i < chain.size(); ++i)
        {
            chain[i].childNames.push_back(i + 1 < chain.size() ? chain[i + 1].node.name : name);
            chain[i].childLines.push_back(e.line());
            nodes_.push_back(std::move(chain[i]));
        }
        nodes_.push_back(std::move(body));
        return first;
    }

    struct MeshAsset
    {
        fs::path path;
        Eigen::Vector3d scale = Eigen::Vector3d::Ones();
        int line = 0;
    };

    const simox::xml::Document& document_;
    fs::path file_;
    const LoadOptions& options_;
    std::vector<std::unique_ptr<simox::xml::Document>> included_;
    std::vector<std::string> includeStack_;
    bool degrees_ = true; // MJCF's default
    bool autoLimits_ = true;
    std::string eulerSeq_ = "xyz";
    fs::path meshDir_;
    std::map<std::string, Defaults> classes_;
    std::map<std::string, MeshAsset> meshes_;
    std::map<std::string, simox::geometry::Color> materials_;
    std::vector<RobotModelBuilder::NodeEntry> nodes_;
    int unnamed_ = 0;
};

class MjcfModelReader final : public ModelReader
{
public:
    ModelFormat format() const override { return ModelFormat::Mjcf; }
    std::shared_ptr<const simox::model::RobotModel> read(const simox::xml::Document& document, const fs::path& file,
                                                         const LoadOptions& options) const override
    {
        return MjcfReader(document, file, withWarningSink(options)).read();
    }
};
} // namespace

const ModelReader& mjcfReader()
{
    static const MjcfModelReader reader;
    return reader;
}

} // namespace simox::io::detail
