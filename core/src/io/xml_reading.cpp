#include "xml_reading.hpp"

#include "model_readers.hpp"

#include <simox/core/exception.hpp>
#include <simox/io/load_options.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace simox::io::detail
{
namespace fs = std::filesystem;

void fail(const Element& e, const std::string& message)
{
    throw simox::Exception(e.file(), e.line(), message);
}

void fail(const Element& e, const Attribute& a, const std::string& message)
{
    throw simox::Exception(e.file(), a.line > 0 ? a.line : e.line(), message);
}

void warn(const simox::WarningSink& sink, const Element& e, const std::string& message)
{
    if (sink)
        sink(simox::Warning{e.file(), e.line(), message});
}

std::string toLower(std::string_view s)
{
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

bool isTrue(std::string_view value)
{
    const std::string v = toLower(value);
    return v == "true" || v == "1" || v == "yes";
}

const Attribute& requireAttribute(const Element& e, std::string_view name)
{
    const Attribute* a = e.attribute(name);
    if (!a)
        fail(e, "<" + e.name() + "> is missing attribute '" + std::string(name) + "'");
    return *a;
}

std::string attributeOr(const Element& e, std::string_view name, const std::string& fallback)
{
    const Attribute* a = e.attribute(name);
    return a ? a->value : fallback;
}

void checkAllowedAttributes(const Element& e, std::initializer_list<std::string_view> allowed)
{
    for (const Attribute& a : e.attributes())
    {
        const std::string lower = toLower(a.name);
        if (std::none_of(allowed.begin(), allowed.end(), [&](std::string_view n) { return toLower(n) == lower; }))
            fail(e, a, "<" + e.name() + "> contains unknown attribute '" + a.name + "'");
    }
}

double parseNumber(const Element& e, const Attribute& a)
{
    const std::string& s = a.value;
    std::size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
        ++i;
    if (i < s.size() && s[i] == '+')
        ++i;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data() + i, s.data() + s.size(), value);
    if (ec == std::errc::result_out_of_range)
        fail(e, a, "attribute '" + a.name + "' of <" + e.name() + ">: the number '" + s +
                       "' is out of range (a double holds magnitudes from about 2.2e-308 to 1.8e308)");
    if (ec != std::errc() || end == s.data() + i)
        fail(e, a, "attribute '" + a.name + "' of <" + e.name() + ">: expected a number, got '" + s + "'");
    if (!std::isfinite(value))
        fail(e, a, "attribute '" + a.name + "' of <" + e.name() + ">: expected a finite number, got '" + s + "'");
    return value;
}

double requireNumber(const Element& e, std::string_view name) { return parseNumber(e, requireAttribute(e, name)); }

double convertUnit(const Element& e, std::string_view attribute, double value, double factor)
{
    const double converted = value * factor;
    if (!std::isfinite(converted))
        fail(e, "attribute '" + std::string(attribute) + "' of <" + e.name() + ">: " + formatNumber(value) +
                    " is out of range once converted to the internal unit (x" + formatNumber(factor) +
                    " is not a finite number)");
    return converted;
}

double requireConverted(const Element& e, std::string_view name, double factor)
{
    return convertUnit(e, name, requireNumber(e, name), factor);
}

double numberOr(const Element& e, std::string_view name, double fallback)
{
    const Attribute* a = e.attribute(name);
    return a ? parseNumber(e, *a) : fallback;
}

std::optional<Unit> parseUnit(std::string_view value)
{
    const std::string v = toLower(value);
    if (v == "mm" || v == "millimeter")
        return Unit{UnitKind::Length, 1.0, v};
    if (v == "m" || v == "meter")
        return Unit{UnitKind::Length, 1000.0, v};
    if (v == "rad" || v == "radian")
        return Unit{UnitKind::Angle, 1.0, v};
    if (v == "deg" || v == "degree")
        return Unit{UnitKind::Angle, M_PI / 180.0, v};
    if (v == "g" || v == "gram")
        return Unit{UnitKind::Weight, 0.001, v};
    if (v == "kg" || v == "kilogram")
        return Unit{UnitKind::Weight, 1.0, v};
    if (v == "t" || v == "ton")
        return Unit{UnitKind::Weight, 1000.0, v};
    if (v == "s" || v == "sec" || v == "second")
        return Unit{UnitKind::Time, 1.0, v};
    if (v == "min" || v == "minute")
        return Unit{UnitKind::Time, 60.0, v};
    if (v == "h" || v == "hour")
        return Unit{UnitKind::Time, 3600.0, v};
    return std::nullopt;
}

namespace
{
const char* kindName(UnitKind k)
{
    switch (k)
    {
    case UnitKind::Length:
        return "length";
    case UnitKind::Angle:
        return "angle";
    case UnitKind::Weight:
        return "weight";
    case UnitKind::Time:
        return "time";
    }
    return "?";
}

const char* kindAttribute(UnitKind k)
{
    switch (k)
    {
    case UnitKind::Length:
        return "unitsLength";
    case UnitKind::Angle:
        return "unitsAngle";
    case UnitKind::Weight:
        return "unitsWeight";
    case UnitKind::Time:
        return "unitsTime";
    }
    return "units";
}

Unit unitOf(const Element& e, const Attribute& a)
{
    std::optional<Unit> u = parseUnit(a.value);
    if (!u)
        fail(e, a, "<" + e.name() + ">: unknown unit '" + a.value + "' in attribute '" + a.name +
                       "' (expected mm, millimeter, m, meter, rad, radian, deg, degree, g, gram, kg, "
                       "kilogram, t, ton, s, sec, second, min, minute, h, hour)");
    return *u;
}
} // namespace

std::optional<Unit> singleUnit(const Element& e, std::optional<UnitKind> expected, bool required)
{
    const Attribute* a = e.attribute("unit");
    if (!a)
        a = e.attribute("units");
    if (!a && expected)
        a = e.attribute(kindAttribute(*expected));
    if (!a && !expected)
        for (UnitKind k : {UnitKind::Angle, UnitKind::Length, UnitKind::Weight, UnitKind::Time})
            if ((a = e.attribute(kindAttribute(k))))
                break;
    if (!a)
    {
        if (required)
            fail(e, "Tag <" + e.name() + "> is missing a unit/units attribute" +
                        (expected ? std::string(" (expected a ") + kindName(*expected) + " unit)" : std::string()));
        return std::nullopt;
    }
    Unit u = unitOf(e, *a);
    if (expected && u.kind != *expected)
        fail(e, *a, "Wrong <Units> tag in <" + e.name() + ">: expecting a " + kindName(*expected) + " unit, got '" +
                        a->value + "'");
    return u;
}

UnitSet multiUnits(const Element& e)
{
    UnitSet set;
    for (const Attribute& a : e.attributes())
    {
        const std::string n = toLower(a.name);
        if (n != "unit" && n != "units" && n != "unitslength" && n != "unitsangle" && n != "unitsweight" &&
            n != "unitstime")
            continue;
        std::optional<Unit> u = parseUnit(a.value);
        if (!u)
            continue; // values of no known kind are ignored, as in Simox
        switch (u->kind)
        {
        case UnitKind::Length:
            set.length = u;
            break;
        case UnitKind::Angle:
            set.angle = u;
            break;
        case UnitKind::Weight:
            set.weight = u;
            break;
        case UnitKind::Time:
            set.time = u;
            break;
        }
    }
    return set;
}

namespace
{
double lengthFactor(const Element& e)
{
    const std::optional<Unit> u = singleUnit(e, UnitKind::Length, false);
    return u ? u->factor : 1.0;
}

// Rows row1..rowN with c1..cN; a missing row keeps the identity's values.
template <int N>
Eigen::Matrix<double, N, N> parseRows(const Element& e)
{
    Eigen::Matrix<double, N, N> m = Eigen::Matrix<double, N, N>::Identity();
    for (int r = 0; r < N; ++r)
    {
        const Element* row = e.firstChild("row" + std::to_string(r + 1));
        if (!row)
            continue;
        for (int c = 0; c < N; ++c)
            m(r, c) = numberOr(*row, "c" + std::to_string(c + 1), m(r, c));
    }
    return m;
}

/// A matrix used as the rotation of a pose must be one: orthonormal (within 1e-3, what the
/// digits written in Simox files give) with determinant +1. A matrix that scales, shears or
/// mirrors would silently distort every pose computed from it; a singular one has no inverse.
void checkRotation(const Element& c, const Eigen::Matrix3d& r)
{
    const double det = r.determinant();
    if (!(std::abs(det) > 1e-6))
        fail(c, "<" + c.name() + ">: the rotation part is singular (determinant " + formatNumber(det) +
                    "); a pose needs a rotation matrix");
    const double deviation = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (deviation > 1e-3)
        fail(c, "<" + c.name() + ">: the rotation part is not orthonormal (it scales or shears: column lengths " +
                    formatNumber(r.col(0).norm()) + ", " + formatNumber(r.col(1).norm()) + ", " +
                    formatNumber(r.col(2).norm()) + "); a pose needs a rotation matrix");
    if (det < 0)
        fail(c, "<" + c.name() + ">: the rotation part mirrors (determinant " + formatNumber(det) +
                    "); a pose needs a rotation matrix (determinant +1)");
}

simox::Pose parseTransformChild(const Element& c, const simox::WarningSink& warnings, bool& known)
{
    known = true;
    simox::Pose p = simox::Pose::Identity();
    if (c.is("translation") || c.is("trans"))
    {
        const double f = lengthFactor(c);
        p.translation() =
            Eigen::Vector3d(requireConverted(c, "x", f), requireConverted(c, "y", f), requireConverted(c, "z", f));
    }
    else if (c.is("rollpitchyaw") || c.is("rpy"))
    {
        const double f = singleUnit(c, UnitKind::Angle, true)->factor;
        p.linear() = simox::math::rpyToRotation(requireConverted(c, "roll", f), requireConverted(c, "pitch", f),
                                                requireConverted(c, "yaw", f));
    }
    else if (c.is("quaternion") || c.is("quat"))
    {
        Eigen::Quaterniond q(requireNumber(c, "w"), requireNumber(c, "x"), requireNumber(c, "y"),
                             requireNumber(c, "z"));
        const double n = q.norm();
        if (n < 1e-9)
            fail(c, "<" + c.name() + ">: the quaternion (0,0,0,0) is not a rotation");
        if (std::abs(n - 1.0) > 1e-3)
            warn(warnings, c, "<" + c.name() + ">: quaternion of norm " + formatNumber(n) + " normalised");
        p.linear() = q.normalized().toRotationMatrix();
    }
    else if (c.is("matrix3x3"))
    {
        p.linear() = parseRows<3>(c);
        checkRotation(c, p.linear());
    }
    else if (c.is("matrix4x4"))
    {
        const Eigen::Matrix4d m = parseRows<4>(c);
        // The same 1e-3 as checkRotation: Simox writes six digits (plate.xml's 0.999999).
        if ((m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-3)
            fail(c, "<" + c.name() + ">: the last row is (" + formatNumber(m(3, 0)) + " " + formatNumber(m(3, 1)) +
                        " " + formatNumber(m(3, 2)) + " " + formatNumber(m(3, 3)) +
                        "), expected (0 0 0 1) for a pose (a projective matrix is no pose)");
        p.linear() = m.block<3, 3>(0, 0);
        checkRotation(c, p.linear());
        const double f = lengthFactor(c);
        p.translation() = m.block<3, 1>(0, 3) * f;
        if (!p.translation().allFinite())
            fail(c, "<" + c.name() + ">: the translation is out of range once converted to mm (x" + formatNumber(f) +
                        " is not finite)");
    }
    else if (c.is("dh"))
    {
        const UnitSet u = multiUnits(c);
        const double lf = u.length ? u.length->factor : 1.0;
        const double af = u.angle ? u.angle->factor : 1.0;
        auto converted = [&](const char* name, double factor)
        { return convertUnit(c, name, numberOr(c, name, 0.0), factor); };
        p = simox::math::dhTransform(converted("theta", af), converted("d", lf), converted("a", lf),
                                     converted("alpha", af));
    }
    else
    {
        known = false;
    }
    return p;
}
} // namespace

simox::Pose parseTransform(const Element& transform, const simox::WarningSink& warnings)
{
    simox::Pose t = simox::Pose::Identity();
    for (const auto& child : transform.children())
    {
        bool known = false;
        const simox::Pose p = parseTransformChild(*child, warnings, known);
        if (!known)
        {
            warn(warnings, *child, "Ignoring unknown tag <" + child->name() + "> in <" + transform.name() + ">");
            continue;
        }
        t = t * p;
    }
    if ((t.linear().transpose() * t.linear() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3)
        warn(warnings, transform, "<" + transform.name() + "> has a rotation part that is not orthonormal");
    return t;
}

simox::Pose parseWrappedTransform(const Element& wrapper, const simox::WarningSink& warnings)
{
    const Element* t = wrapper.firstChild("transform");
    if (!t)
        fail(wrapper, "<" + wrapper.name() + ">: transformation node does not specify a <Transform> tag");
    return parseTransform(*t, warnings);
}

simox::model::ConfigurationSpec parseConfiguration(const Element& e, bool readTcp)
{
    simox::model::ConfigurationSpec config;
    const Attribute* name = e.attribute("name");
    if (!name || name->value.empty())
        fail(e, "Expecting a name in configuration tag <" + e.name() + "> (attribute name)");
    config.name = name->value;
    if (readTcp)
        config.tcp = attributeOr(e, "tcp", "");
    for (const auto& child : e.children())
    {
        if (!child->is("node"))
            fail(*child, "<" + child->name() + "> is not allowed in <" + e.name() + " name='" + config.name +
                             "'> (expected <Node name value unit>)");
        const std::string nodeName = requireAttribute(*child, "name").value;
        double value = requireNumber(*child, "value");
        const Unit u = *singleUnit(*child, std::nullopt, true);
        if (u.kind == UnitKind::Angle || u.kind == UnitKind::Length)
            value = convertUnit(*child, "value", value, u.factor); // deg -> rad, m -> mm (Simox divides by 1000 here: quirk 5, fixed)
        else
            fail(*child, "<Node name='" + nodeName + "'> in <" + e.name() + ">: expected an angle or length unit, got '" +
                             u.name + "'");
        config.values.emplace_back(nodeName, value);
    }
    return config;
}

namespace
{
/// An inertia tensor is symmetric and positive definite (principal moments > 0); anything else
/// makes a simulation diverge or a body accelerate the wrong way.
void checkInertia(const Element& c, const Eigen::Matrix3d& inertia)
{
    if (!inertia.allFinite())
        fail(c, "<" + c.name() + ">: the inertia is out of range once converted to kg m^2 (not finite)");
    const double scale = inertia.cwiseAbs().maxCoeff();
    const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
    if (asymmetry > 1e-6 * scale)
        fail(c, "<" + c.name() + ">: the inertia matrix is not symmetric (row1 c2 = " + formatNumber(inertia(0, 1)) +
                    ", row2 c1 = " + formatNumber(inertia(1, 0)) + "; largest difference " +
                    formatNumber(asymmetry) + ")");
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
    const double smallest = solver.eigenvalues().minCoeff();
    if (!(smallest > 0.0))
        fail(c, "<" + c.name() + ">: the inertia matrix is not positive definite (smallest principal moment " +
                    formatNumber(smallest) + " kg m^2)");
}
} // namespace

simox::model::Physics parsePhysics(const Element& e, const simox::WarningSink& warnings)
{
    using simox::model::Physics;
    Physics p;
    p.specified = true;
    bool haveMass = false;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("mass"))
        {
            p.massKg = requireConverted(c, "value", singleUnit(c, UnitKind::Weight, true)->factor);
            if (p.massKg < 0)
                fail(c, "<" + c.name() + ">: expected a mass >= 0, got " + formatNumber(p.massKg) + " kg");
            haveMass = true;
        }
        else if (c.is("com"))
        {
            const std::string loc = toLower(attributeOr(c, "location", "custom"));
            if (loc == "visualizationbboxcenter")
                p.comLocation = Physics::CoMLocation::VisualizationBBoxCenter;
            else if (loc == "joint")
                p.comLocation = Physics::CoMLocation::Joint;
            else if (loc == "custom")
                p.comLocation = Physics::CoMLocation::Custom;
            else
                fail(c, "Unsupported Physics <CoM> tag attribute location='" + attributeOr(c, "location", "") +
                            "' (expected VisualizationBBoxCenter, Joint or Custom)");
            if (p.comLocation != Physics::CoMLocation::VisualizationBBoxCenter)
            {
                const double f = lengthFactor(c);
                p.localCoM = Eigen::Vector3d(convertUnit(c, "x", numberOr(c, "x", 0), f),
                                             convertUnit(c, "y", numberOr(c, "y", 0), f),
                                             convertUnit(c, "z", numberOr(c, "z", 0), f));
            }
        }
        else if (c.is("inertiamatrix"))
        {
            const UnitSet u = multiUnits(c);
            const double wf = u.weight ? u.weight->factor : 1.0;
            const double lf = u.length ? u.length->factor / 1000.0 : 1.0; // length factor to metres
            Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
            for (int r = 0; r < 3; ++r)
                if (const Element* row = c.firstChild("row" + std::to_string(r + 1)))
                    for (int k = 0; k < 3; ++k)
                        m(r, k) = numberOr(*row, "c" + std::to_string(k + 1), 0.0);
            p.inertia = m * wf * lf * lf;
            p.inertiaGiven = !m.isZero(0.0);
            if (p.inertiaGiven)
                checkInertia(c, p.inertia);
        }
        else if (c.is("ignorecollision"))
            p.ignoreCollision.push_back(requireAttribute(c, "name").value);
        else if (c.is("simulationtype"))
        {
            const std::string v = toLower(requireAttribute(c, "value").value);
            p.simulationType = (v == "dynamic" || v == "dynamics") ? Physics::SimulationType::Dynamic
                               : v == "static"                     ? Physics::SimulationType::Static
                               : v == "kinematic"                  ? Physics::SimulationType::Kinematic
                                                                   : Physics::SimulationType::Unknown;
        }
        else if (c.is("friction"))
            p.friction = requireNumber(c, "value");
        else
            warn(warnings, c, "Ignoring unknown tag <" + c.name() + "> in <Physics>");
    }
    if (!haveMass)
        warn(warnings, e, "<Physics> without <Mass>: mass is 0");
    if (!p.inertiaGiven)
        p.inertia.setZero();
    return p;
}

namespace
{
bool isRegularFile(const std::string& p)
{
    std::error_code ec;
    return !p.empty() && fs::is_regular_file(p, ec);
}

std::string joinPath(const std::string& base, const std::string& name)
{
    if (base.empty())
        return name;
    // Simox joins with Boost.Filesystem v3, which appends even a name with a leading '/'.
    std::string rel = name;
    while (!rel.empty() && rel.front() == '/')
        rel.erase(rel.begin());
    return (fs::path(base) / rel).lexically_normal().string();
}
} // namespace

std::string resolveFileElement(const Element& file, const PathContext& context, const simox::WarningSink& warnings)
{
    const std::string& name = file.text();
    if (name.empty())
        fail(file, "Invalid file defined in FILE tag (empty <" + file.name() + ">)");
    if (const Attribute* path = file.attribute("path"))
    {
        const std::string v = toLower(path->value);
        if (v == "relative")
            return joinPath(context.basePath, name);
        if (v == "absolute")
            return name;
        fail(file, *path, "Unknown path attribute in <File> tag: '" + path->value + "' (expected relative or absolute)");
    }
    if (isRegularFile(name))
        return name;
    const std::string relative = joinPath(context.basePath, name);
    if (isRegularFile(relative))
        return relative;
    if (context.dataPaths)
    {
        if (const auto viaDataPath = findDataFile(name, *context.dataPaths))
            return viaDataPath->string();
        if (const auto relativeViaDataPath = findDataFile(relative, *context.dataPaths))
            return relativeViaDataPath->string();
    }
    warn(warnings, file, "Could not determine valid filename for '" + name + "'");
    return name;
}

namespace
{
/// <File pose="12 numbers: the rows of [R | t], t in mm" scale="sx sy sz">: where a mesh from a
/// URDF or MJCF robot sits in its node (written by writeRobot; Simox itself has no such attributes).
void readFilePlacement(const Element& file, simox::model::MeshFileRef& ref)
{
    if (const Attribute* pose = file.attribute("pose"))
    {
        const std::vector<double> v = parseNumbers(file, *pose, 12);
        Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c)
                m(r, c) = v[static_cast<std::size_t>(4 * r + c)];
        ref.pose.matrix() = m;
    }
    if (const Attribute* scale = file.attribute("scale"))
    {
        ref.scale = parseVector3(file, *scale);
        if (ref.scale.cwiseAbs().minCoeff() == 0.0)
            fail(file, *scale, "<File scale='" + scale->value + "'>: a scale of 0 flattens the mesh");
    }
}
} // namespace

GeometryTag parseGeometryTag(const Element& e, const PathContext& context, bool isVisualization,
                             const simox::WarningSink& warnings)
{
    GeometryTag tag;
    if (const Attribute* enable = e.attribute("enable"); enable && !isTrue(enable->value))
        return tag;
    tag.spec.present = true;
    if (isVisualization)
        if (const Attribute* a = e.attribute("useAsCollisionModel"))
            tag.spec.useAsCollisionModel = isTrue(a->value);
    const Element* primitivesTag = nullptr;
    for (const auto& cp : e.children())
    {
        const Element& c = *cp;
        if (c.is("file"))
        {
            simox::model::MeshFileRef ref;
            ref.type = toLower(attributeOr(c, "type", ""));
            ref.boundingBox = isTrue(attributeOr(c, "boundingbox", "false"));
            ref.line = c.line();
            readFilePlacement(c, ref); // this project's pose/scale (docs/file-formats.md)
            if (!tag.spec.files.empty() && ref.type != tag.spec.files.front().type)
            {
                warn(warnings, c, "Skipping <File> of type '" + ref.type + "': the first file of <" + e.name() +
                                      "> has type '" + tag.spec.files.front().type + "'");
                continue;
            }
            ref.path = resolveFileElement(c, context, warnings);
            tag.spec.files.push_back(std::move(ref));
        }
        else if (c.is("primitives"))
        {
            if (primitivesTag)
                fail(c, "<" + e.name() + "> has two <Primitives> tags");
            primitivesTag = &c;
        }
        else if (isVisualization && c.is("coordinateaxis"))
        {
            tag.axis.enabled = isTrue(attributeOr(c, "enable", "false"));
            tag.axis.scaling = numberOr(c, "scaling", 1.0);
            tag.axis.text = attributeOr(c, "text", "");
        }
        else if (isVisualization && c.is("useascollisionmodel"))
            tag.spec.useAsCollisionModel = true;
        else
            warn(warnings, c, "Ignoring unknown tag <" + c.name() + "> in <" + e.name() + ">");
    }
    if (primitivesTag && !tag.spec.files.empty())
        fail(*primitivesTag, "Multiple visualization sources defined in <" + e.name() + "> (<File> and <Primitives>)");
    if (primitivesTag)
    {
        std::vector<simox::geometry::PrimitiveShape> shapes;
        std::vector<Eigen::Isometry3d> transforms;
        for (const auto& pp : primitivesTag->children())
        {
            const Element& p = *pp;
            const std::optional<Unit> unit = singleUnit(p, UnitKind::Length, false);
            const double f = unit ? unit->factor : 1.0;
            auto dim = [&](const char* name) { return static_cast<float>(requireNumber(p, name) * f); };
            if (p.is("box"))
                shapes.push_back(simox::geometry::Box{dim("width"), dim("height"), dim("depth")});
            else if (p.is("sphere"))
                shapes.push_back(simox::geometry::Sphere{dim("radius")});
            else if (p.is("cylinder"))
                shapes.push_back(simox::geometry::Cylinder{dim("radius"), dim("height")});
            else
            {
                warn(warnings, p, "Ignoring unknown primitive <" + p.name() + "> in <Primitives>");
                continue;
            }
            try
            {
                simox::geometry::validate(shapes.back());
            }
            catch (const simox::Exception& ex)
            {
                fail(p, "<" + p.name() + ">: " + ex.message());
            }
            const Element* t = p.firstChild("transform");
            transforms.push_back(t ? parseTransform(*t, warnings) : simox::Pose::Identity());
        }
        tag.spec.primitives = simox::geometry::placePrimitives(shapes, transforms);
    }
    return tag;
}

NodeSetTag parseNodeSetTag(const Element& e)
{
    NodeSetTag tag;
    std::vector<std::string> seen;
    for (const Attribute& a : e.attributes())
    {
        const std::string n = toLower(a.name);
        if (std::find(seen.begin(), seen.end(), n) != seen.end())
            fail(e, a, "<" + e.name() + "> has attribute '" + a.name + "' twice");
        seen.push_back(n);
        if (n == "name")
            tag.name = a.value;
        else if (n == "kinematicroot")
            tag.kinematicRoot = a.value;
        else if (n == "tcp")
            tag.tcp = a.value;
    }
    for (const auto& child : e.children())
    {
        if (!child->is("node"))
            fail(*child, "<" + child->name() + "> not supported in <" + e.name() + " name='" + tag.name +
                             "'> (expected <Node>)");
        const std::string& nodeName = requireAttribute(*child, "name").value;
        // A node twice would count twice in the set's Jacobian: IK then "converges" on it.
        for (std::size_t k = 0; k < tag.nodeNames.size(); ++k)
            if (tag.nodeNames[k] == nodeName)
                fail(*child, "<Node name='" + nodeName + "'> is listed twice in <" + e.name() + " name='" + tag.name +
                                 "'> (first on line " + std::to_string(tag.nodes[k]->line()) + ")");
        tag.nodeNames.push_back(nodeName);
        tag.nodes.push_back(child.get());
    }
    return tag;
}

std::string formatNumber(double value)
{
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

} // namespace simox::io::detail
