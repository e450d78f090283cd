#include <simox/core/exception.hpp>
#include <simox/physics/world_spec.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace simox::physics
{
namespace
{

[[noreturn]] void fail(const std::string& file, int line, const std::string& message)
{
    if (file.empty())
        throw simox::Exception(message);
    throw simox::Exception(file, line, message);
}

std::string number(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

void checkShape(const BodySpec& body, const ShapeSpec& shape)
{
    auto bad = [&](const std::string& what)
    { fail(body.sourceFile, body.sourceLine, "body '" + body.name + "': " + what); };
    if (!shape.pose.matrix().allFinite())
        bad("a collision shape's pose is not finite");
    switch (shape.kind)
    {
    case ShapeSpec::Kind::Box:
        if (!(shape.halfExtents.minCoeff() > 0.0) || !shape.halfExtents.allFinite())
            bad("expected a box with positive finite sizes, got half extents " +
                number(shape.halfExtents.x()) + " " + number(shape.halfExtents.y()) + " " +
                number(shape.halfExtents.z()) + " m");
        break;
    case ShapeSpec::Kind::Sphere:
        if (!(shape.radius > 0.0) || !std::isfinite(shape.radius))
            bad("expected a sphere radius > 0, got " + number(shape.radius) + " m");
        break;
    case ShapeSpec::Kind::Cylinder:
        if (!(shape.radius > 0.0) || !(shape.height > 0.0) || !std::isfinite(shape.radius) ||
            !std::isfinite(shape.height))
            bad("expected a cylinder with radius and height > 0, got " + number(shape.radius) +
                " m, " + number(shape.height) + " m");
        break;
    case ShapeSpec::Kind::ConvexHull:
    case ShapeSpec::Kind::TriMesh:
        if (shape.vertices.size() < 3)
            bad("expected a mesh shape with at least 3 vertices, got " +
                std::to_string(shape.vertices.size()));
        for (const Eigen::Vector3d& v : shape.vertices)
            if (!v.allFinite())
                bad("a mesh shape has a vertex that is not finite");
        for (const auto& t : shape.triangles)
            for (std::uint32_t i : t)
                if (i >= shape.vertices.size())
                    bad("expected vertex indices below " + std::to_string(shape.vertices.size()) +
                        ", got " + std::to_string(i));
        if (shape.kind == ShapeSpec::Kind::TriMesh && shape.triangles.empty())
            bad("a triangle mesh shape has no triangles");
        break;
    }
}

} // namespace

void validate(const WorldSpec& spec)
{
    if (!(spec.timeStep > 0.0) || !std::isfinite(spec.timeStep))
        throw simox::Exception("physics world: expected a time step > 0 s, got " +
                               number(spec.timeStep) + " s");
    if (!spec.gravity.allFinite())
        throw simox::Exception("physics world: the gravity is not finite");
    if (!std::isfinite(spec.floorHeight) || !(spec.floorFriction >= 0.0))
        throw simox::Exception("physics world: expected a finite floor height and a floor "
                               "friction >= 0, got " +
                               number(spec.floorHeight) + " m, " + number(spec.floorFriction));
    for (const BodySpec& body : spec.bodies)
    {
        auto bad = [&](const std::string& what)
        { fail(body.sourceFile, body.sourceLine, "body '" + body.name + "': " + what); };
        if (!body.pose.matrix().allFinite() || !body.linearVelocity.allFinite() ||
            !body.angularVelocity.allFinite())
            bad("the pose or velocity is not finite");
        if (!(body.friction >= 0.0) || !std::isfinite(body.friction))
            bad("expected a friction >= 0, got " + number(body.friction));
        if (body.type == BodyType::Dynamic)
        {
            if (!(body.mass > 0.0) || !std::isfinite(body.mass))
                bad("expected a mass > 0 kg for a dynamic body, got " + number(body.mass) + " kg");
            if (!body.com.allFinite())
                bad("the centre of mass is not finite");
            const Eigen::Matrix3d& I = body.inertia;
            if (!I.allFinite() || !I.isApprox(I.transpose(), 1e-9 * std::max(1.0, I.norm())))
                bad("expected a symmetric inertia matrix, got one that is not");
            const Eigen::Vector3d eig =
                Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly)
                    .eigenvalues();
            if (!(eig.minCoeff() > 0.0))
                bad("expected a positive definite inertia matrix, got eigenvalues " +
                    number(eig.x()) + ", " + number(eig.y()) + ", " + number(eig.z()) + " kg m^2");
        }
        for (const ShapeSpec& shape : body.shapes)
            checkShape(body, shape);
    }
    const int n = static_cast<int>(spec.bodies.size());
    for (const JointSpec& joint : spec.joints)
    {
        auto bad = [&](const std::string& what)
        { fail(joint.sourceFile, joint.sourceLine, "joint '" + joint.name + "': " + what); };
        if (joint.child < 0 || joint.child >= n || joint.parent < -1 || joint.parent >= n ||
            joint.parent == joint.child)
            bad("expected a child body in [0, " + std::to_string(n) + ") and another parent (or -1, the world), got child " +
                std::to_string(joint.child) + ", parent " + std::to_string(joint.parent));
        if (!joint.anchor.allFinite() || !joint.axis.allFinite() || !(joint.axis.norm() > 1e-9))
            bad("expected a finite anchor and a non-zero axis");
        if (!std::isfinite(joint.position))
            bad("the initial position is not finite");
        if (joint.limited && !(joint.lo <= joint.hi))
            bad("expected limits lo <= hi, got " + number(joint.lo) + " > " + number(joint.hi));
    }
    for (const auto& [a, b] : spec.ignoredPairs)
        if (a < 0 || a >= n || b < 0 || b >= n)
            throw simox::Exception("physics world: an ignored collision pair names body " +
                                   std::to_string(std::max(a, b)) + " of " + std::to_string(n));
}

CollisionFilter::CollisionFilter(const WorldSpec& spec)
    : n_(static_cast<int>(spec.bodies.size()))
{
    const int m = n_ + 1;
    allowed_.assign(static_cast<std::size_t>(m * m), 1);
    auto disable = [&](int a, int b)
    {
        allowed_[static_cast<std::size_t>((a + 1) * m + (b + 1))] = 0;
        allowed_[static_cast<std::size_t>((b + 1) * m + (a + 1))] = 0;
    };
    auto moves = [&](int i) { return i >= 0 && spec.bodies[static_cast<std::size_t>(i)].type == BodyType::Dynamic; };
    for (int a = -1; a < n_; ++a)
        for (int b = -1; b < n_; ++b)
        {
            if (a == b || (!moves(a) && !moves(b)))
                disable(a, b);
            else if (a >= 0 && b >= 0)
            {
                const int ga = spec.bodies[static_cast<std::size_t>(a)].collisionGroup;
                if (ga >= 0 && ga == spec.bodies[static_cast<std::size_t>(b)].collisionGroup)
                    disable(a, b);
            }
        }
    for (const JointSpec& joint : spec.joints)
        disable(joint.parent, joint.child);
    for (const auto& [a, b] : spec.ignoredPairs)
        disable(a, b);
}

bool CollisionFilter::collides(int a, int b) const
{
    if (a < -1 || b < -1 || a >= n_ || b >= n_)
        return false;
    return allowed_[static_cast<std::size_t>((a + 1) * (n_ + 1) + (b + 1))] != 0;
}

PrincipalFrame principalFrame(const BodySpec& body)
{
    PrincipalFrame frame;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(body.inertia);
    Eigen::Matrix3d axes = solver.eigenvectors();
    if (axes.determinant() < 0.0)
        axes.col(2) = -axes.col(2);
    frame.inBody.linear() = axes;
    frame.inBody.translation() = body.com;
    frame.moments = solver.eigenvalues();
    return frame;
}

} // namespace simox::physics
