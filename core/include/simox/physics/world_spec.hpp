#pragma once
// What a physics world is made of, as plain data in the engines' units: metres, kilograms,
// seconds, radians (the model is in millimetres; scene_world.hpp converts, once, at the
// boundary). Every physics-engine plugin builds its world from a WorldSpec.

#include <simox/core/export.hpp>
#include <simox/math/pose.hpp>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace simox::physics
{

/// How a body moves: under forces (Dynamic), only where it is put (Kinematic), never (Static).
enum class BodyType
{
    Dynamic,
    Kinematic,
    Static
};

/// One collision shape of a body, in the body frame (metres).
struct ShapeSpec
{
    enum class Kind
    {
        Box,        ///< halfExtents
        Sphere,     ///< radius
        Cylinder,   ///< radius, height; axis along the shape's local y (as Simox's primitives)
        ConvexHull, ///< vertices (the hull's corners; triangles give its faces)
        TriMesh     ///< vertices and triangles (static and kinematic bodies)
    };
    Kind kind = Kind::Box;
    Pose pose = Pose::Identity();
    Eigen::Vector3d halfExtents = Eigen::Vector3d::Zero();
    double radius = 0.0;
    double height = 0.0;
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct BodySpec
{
    std::string name;
    BodyType type = BodyType::Dynamic;
    /// kg; > 0 for dynamic bodies.
    double mass = 0.0;
    /// Centre of mass in the body frame (m).
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    /// Inertia about the centre of mass in body-frame axes (kg m^2); symmetric positive definite
    /// for dynamic bodies.
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();
    /// Coulomb friction coefficient; a contact uses the product of both bodies' values.
    double friction = 0.5;
    /// The body frame in the world (m).
    Pose pose = Pose::Identity();
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();  ///< of the body frame origin, m/s
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero(); ///< rad/s
    std::vector<ShapeSpec> shapes;
    /// Bodies with the same group >= 0 do not collide with each other (a robot's links).
    int collisionGroup = -1;
    /// Where the body was defined (the robot node or object), for messages.
    std::string sourceFile;
    int sourceLine = 0;
};

enum class JointKind
{
    Revolute,
    Prismatic
};

/// A joint between two bodies, given at the configuration the bodies are placed in.
struct JointSpec
{
    std::string name;
    JointKind kind = JointKind::Revolute;
    /// Body indices; parent -1 is the world.
    int parent = -1;
    int child = -1;
    /// A point on the axis and the axis direction (unit), in the world at the initial placement.
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    /// The joint value of the initial placement (rad or m); readback is relative to it.
    double position = 0.0;
    bool limited = true;
    double lo = -M_PI;
    double hi = M_PI;
    /// Largest motor torque (N m) or force (N); <= 0: the engine's default_max_effort.
    double maxEffort = -1.0;
    /// Largest commanded speed (rad/s or m/s); <= 0: unlimited.
    double maxVelocity = -1.0;
    std::string sourceFile;
    int sourceLine = 0;
};

struct WorldSpec
{
    Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
    /// The fixed step (s), > 0.
    double timeStep = 0.001;
    /// A static plane z = floorHeight (m) when `floor` is set.
    bool floor = true;
    double floorHeight = 0.0;
    double floorFriction = 1.0;
    std::vector<BodySpec> bodies;
    std::vector<JointSpec> joints;
    /// Body pairs that never collide (from <IgnoreCollision>), besides joint-connected bodies and
    /// bodies of one collision group.
    std::vector<std::pair<int, int>> ignoredPairs;
};

/// Throws simox::Exception, `FILE:LINE: body 'NAME': expected ..., got ...` (the file and line of
/// the node or object when known) for: a step <= 0 or not finite, a dynamic body with mass <= 0,
/// an inertia of a dynamic body that is not symmetric positive definite, a friction < 0, a
/// shape with a non-positive size or no vertices, a joint whose bodies do not exist, whose
/// axis is zero, or whose limits are reversed.
SIMOX_CORE_EXPORT void validate(const WorldSpec& spec);

/// Whether bodies `a` and `b` (indices; -1 the floor) may collide: not the same body, not the
/// same collision group, not joined by a joint, not an ignored pair, not both non-dynamic.
/// Built once for a world; every engine filters its contacts with it.
class SIMOX_CORE_EXPORT CollisionFilter
{
  public:
    CollisionFilter() = default;
    explicit CollisionFilter(const WorldSpec& spec);
    bool collides(int a, int b) const;

  private:
    int n_ = 0;
    std::vector<char> allowed_; ///< (n+1) x (n+1), index 0 is the floor
};

/// The frame engines simulate a body in: the centre of mass with principal axes. `inBody` is
/// that frame in the body frame; `moments` the principal moments (ascending).
struct PrincipalFrame
{
    Pose inBody = Pose::Identity();
    Eigen::Vector3d moments = Eigen::Vector3d::Ones();
};
SIMOX_CORE_EXPORT PrincipalFrame principalFrame(const BodySpec& body);

} // namespace simox::physics
