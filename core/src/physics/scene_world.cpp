#include <simox/core/exception.hpp>
#include <simox/geometry/convex_hull.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/physics/scene_world.hpp>

#include <cmath>
#include <variant>

namespace simox::physics
{
namespace
{

constexpr double kMetresPerMm = 0.001;

/// Mass properties gathered for one body (body frame, SI).
struct MassAccumulator
{
    double mass = 0.0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero(); ///< sum m_i c_i
    /// Inertia about the body-frame origin: sum R I R^T + m (|c|^2 E - c c^T).
    Eigen::Matrix3d inertiaAtOrigin = Eigen::Matrix3d::Zero();

    void add(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& inertiaAtCom,
             const Eigen::Matrix3d& rotation)
    {
        mass += m;
        moment += m * c;
        inertiaAtOrigin += rotation * inertiaAtCom * rotation.transpose() +
                           m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    }
    Eigen::Vector3d com() const { return mass > 0.0 ? Eigen::Vector3d(moment / mass) : Eigen::Vector3d::Zero(); }
    Eigen::Matrix3d inertiaAtCom() const
    {
        const Eigen::Vector3d c = com();
        return inertiaAtOrigin - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    }
};

void appendShapes(std::vector<ShapeSpec>& shapes, const model::GeometrySpec& geometry,
                  const Pose& inBody, bool dynamic)
{
    if (!geometry.present && geometry.primitives.empty() && !geometry.hasMesh())
        return;
    if (!geometry.primitives.empty() && geometry.files.empty())
    {
        for (const geometry::PlacedPrimitive& p : geometry.primitives)
        {
            ShapeSpec s;
            s.pose = inBody * toMetres(Pose(p.pose));
            if (const auto* box = std::get_if<geometry::Box>(&p.shape))
            {
                s.kind = ShapeSpec::Kind::Box;
                s.halfExtents = 0.5 * kMetresPerMm * Eigen::Vector3d(box->width, box->height, box->depth);
            }
            else if (const auto* sphere = std::get_if<geometry::Sphere>(&p.shape))
            {
                s.kind = ShapeSpec::Kind::Sphere;
                s.radius = kMetresPerMm * sphere->radius;
            }
            else if (const auto* cylinder = std::get_if<geometry::Cylinder>(&p.shape))
            {
                s.kind = ShapeSpec::Kind::Cylinder;
                s.radius = kMetresPerMm * cylinder->radius;
                s.height = kMetresPerMm * cylinder->height;
            }
            shapes.push_back(std::move(s));
        }
        return;
    }
    if (!geometry.hasMesh())
        return;
    ShapeSpec s;
    s.pose = inBody;
    if (dynamic)
    {
        // Moving bodies collide as convex hulls: every engine handles them robustly.
        const geometry::ConvexHull hull = geometry::computeConvexHull(*geometry.mesh);
        s.kind = ShapeSpec::Kind::ConvexHull;
        for (const Eigen::Vector3f& v : hull.mesh.vertices)
            s.vertices.push_back(kMetresPerMm * v.cast<double>());
        for (const auto& t : hull.mesh.triangles)
            s.triangles.push_back({t[0], t[1], t[2]});
    }
    else
    {
        s.kind = ShapeSpec::Kind::TriMesh;
        for (const Eigen::Vector3f& v : geometry.mesh->vertices)
            s.vertices.push_back(kMetresPerMm * v.cast<double>());
        for (const auto& t : geometry.mesh->triangles)
            s.triangles.push_back({t[0], t[1], t[2]});
    }
    shapes.push_back(std::move(s));
}

const model::GeometrySpec& collisionGeometry(const model::GeometrySpec& collision,
                                             const model::GeometrySpec& visualization)
{
    if (collision.present || !collision.primitives.empty() || collision.hasMesh())
        return collision;
    return visualization.useAsCollisionModel ? visualization : collision;
}

} // namespace

Pose toMetres(const Pose& poseMm)
{
    Pose p = poseMm;
    p.translation() *= kMetresPerMm;
    return p;
}

Pose toMillimetres(const Pose& poseM)
{
    Pose p = poseM;
    p.translation() /= kMetresPerMm;
    return p;
}

int addObject(SceneWorld& world, const io::ObjectSpec& object, const SceneWorldOptions& options)
{
    using SimType = model::Physics::SimulationType;
    const model::Physics& physics = object.physics;
    BodySpec body;
    body.name = object.name;
    body.sourceFile = object.sourceFile;
    body.sourceLine = object.sourceLine;
    if (physics.simulationType == SimType::Dynamic)
        body.type = BodyType::Dynamic;
    else if (physics.simulationType == SimType::Kinematic)
        body.type = BodyType::Kinematic;
    else if (physics.simulationType == SimType::Static || object.kind == io::ObjectKind::Obstacle)
        body.type = BodyType::Static;
    else
        body.type = physics.massKg > 0.0 ? BodyType::Dynamic : BodyType::Static;
    if (physics.massKg < 0.0)
        body.type = BodyType::Dynamic; // refused by validate(): a negative mass is never meant
    body.mass = physics.massKg;
    body.com = kMetresPerMm * physics.localCoM;
    body.inertia = physics.inertia;
    body.friction = physics.friction >= 0.0 ? physics.friction : options.defaultFriction;
    body.pose = toMetres(object.globalPose);
    appendShapes(body.shapes, collisionGeometry(object.collision, object.visualization),
                 Pose::Identity(), body.type == BodyType::Dynamic);
    world.spec.bodies.push_back(std::move(body));
    return static_cast<int>(world.spec.bodies.size()) - 1;
}

std::size_t addRobot(SceneWorld& world, const std::string& name,
                     std::shared_ptr<const model::RobotModel> modelPtr, const model::RobotData& data,
                     const SceneWorldOptions& options)
{
    using SimType = model::Physics::SimulationType;
    const model::RobotModel& model = *modelPtr;
    RobotBodies robot;
    robot.name = name;
    robot.model = modelPtr;
    robot.basePose = data.basePose;
    const std::size_t n = model.numberOfNodes();
    robot.nodeBody.assign(n, -1);
    robot.nodeInBody.assign(n, Pose::Identity());
    robot.qJoint.assign(static_cast<std::size_t>(model.nq()), -1);
    const int group = static_cast<int>(world.robots.size());
    const int firstBody = static_cast<int>(world.spec.bodies.size());
    std::vector<MassAccumulator> masses;
    std::vector<char> explicitDynamic;
    std::vector<model::NodeIndex> bodyNode;

    for (std::size_t i = 0; i < n; ++i)
    {
        const model::Node& node = model.node(static_cast<model::NodeIndex>(i));
        const Pose global = toMetres(data.globalPose(static_cast<model::NodeIndex>(i)));
        const bool root = node.parent == model::kNoIndex;
        int bodyIndex = -1;
        if (root || node.joint.isMovable())
        {
            BodySpec body;
            body.name = name + "/" + node.name;
            body.sourceFile = node.sourceFile;
            body.sourceLine = node.sourceLine;
            body.pose = global;
            body.type = root && options.fixedRobotBase ? BodyType::Static : BodyType::Dynamic;
            body.collisionGroup = options.selfCollision ? -1 : group;
            body.friction = options.defaultFriction;
            world.spec.bodies.push_back(std::move(body));
            bodyIndex = static_cast<int>(world.spec.bodies.size()) - 1;
            masses.emplace_back();
            explicitDynamic.push_back(0);
            bodyNode.push_back(static_cast<model::NodeIndex>(i));
        }
        else
            bodyIndex = robot.nodeBody[static_cast<std::size_t>(node.parent)];
        robot.nodeBody[i] = bodyIndex;
        BodySpec& body = world.spec.bodies[static_cast<std::size_t>(bodyIndex)];
        const std::size_t local = static_cast<std::size_t>(bodyIndex - firstBody);
        const Pose inBody = body.pose.inverse() * global;
        robot.nodeInBody[i] = inBody;
        const model::Physics& p = node.physics;
        if (p.simulationType == SimType::Dynamic)
            explicitDynamic[local] = 1;
        if (p.friction >= 0.0)
            body.friction = p.friction;
        if (p.massKg != 0.0)
            masses[local].add(p.massKg, inBody * (kMetresPerMm * p.localCoM), p.inertia,
                              inBody.linear());
        appendShapes(body.shapes, collisionGeometry(node.collision, node.visualization), inBody,
                     body.type == BodyType::Dynamic);
        SIMOX_THROW_IF(model::isMultiDof(node.joint.type),
                       "physics: node <" + node.name + "> has a " + model::toString(node.joint.type) +
                           " joint; the physics world simulates revolute and prismatic joints (robot roots are fixed)");
        if (node.joint.isMovable() && !root)
        {
            JointSpec joint;
            joint.name = node.name;
            joint.kind = node.joint.type == model::JointType::Revolute ? JointKind::Revolute
                                                                        : JointKind::Prismatic;
            joint.parent = robot.nodeBody[static_cast<std::size_t>(node.parent)];
            joint.child = bodyIndex;
            joint.anchor = global.translation();
            joint.axis = (global.linear() * node.joint.axis).normalized();
            const double scale = joint.kind == JointKind::Prismatic ? kMetresPerMm : 1.0;
            const double q = data.q[node.jointIndex];
            joint.position = q * scale;
            joint.limited = !(joint.kind == JointKind::Revolute && node.joint.limits.limitless);
            joint.lo = node.joint.limits.lo * scale;
            joint.hi = node.joint.limits.hi * scale;
            joint.maxEffort = node.joint.maxTorque;
            joint.maxVelocity = node.joint.maxVelocity;
            joint.sourceFile = node.sourceFile;
            joint.sourceLine = node.sourceLine;
            world.spec.joints.push_back(std::move(joint));
            robot.qJoint[static_cast<std::size_t>(node.jointIndex)] =
                static_cast<int>(world.spec.joints.size()) - 1;
        }
    }
    for (std::size_t b = 0; b < masses.size(); ++b)
    {
        BodySpec& body = world.spec.bodies[static_cast<std::size_t>(firstBody) + b];
        const MassAccumulator& m = masses[b];
        if (body.type != BodyType::Dynamic)
            continue;
        if (m.mass > 0.0 || explicitDynamic[b] || m.mass < 0.0)
        {
            body.mass = m.mass;
            body.com = m.com();
            body.inertia = m.mass > 0.0 ? m.inertiaAtCom() : Eigen::Matrix3d::Zero();
            continue;
        }
        const model::Node& node = model.node(bodyNode[b]);
        body.mass = options.defaultLinkMassKg;
        body.com = Eigen::Vector3d::Zero();
        body.inertia = 0.01 * body.mass * Eigen::Matrix3d::Identity(); // a 0.1 m radius of gyration
        world.warnings.push_back((node.sourceFile.empty() ? std::string()
                                                          : node.sourceFile + ":" +
                                                                std::to_string(node.sourceLine) + ": ") +
                                 "node '" + node.name + "' of robot '" + name +
                                 "' moves but has no mass: simulated with " +
                                 std::to_string(options.defaultLinkMassKg) + " kg");
    }
    // <IgnoreCollision> names nodes of this robot.
    for (std::size_t i = 0; i < n; ++i)
        for (const std::string& other : model.node(static_cast<model::NodeIndex>(i)).physics.ignoreCollision)
        {
            const model::NodeIndex j = model.findNode(other);
            if (j != model::kNoIndex && robot.nodeBody[i] != robot.nodeBody[static_cast<std::size_t>(j)])
                world.spec.ignoredPairs.emplace_back(robot.nodeBody[i],
                                                     robot.nodeBody[static_cast<std::size_t>(j)]);
        }
    world.robots.push_back(std::move(robot));
    return world.robots.size() - 1;
}

SceneWorld buildSceneWorld(const io::SceneSpec& scene, const SceneWorldOptions& options)
{
    SceneWorld world;
    world.spec.timeStep = options.timeStep;
    world.spec.floor = options.floor;
    world.spec.floorHeight = kMetresPerMm * options.floorHeightMm;
    world.spec.floorFriction = options.floorFriction;
    for (const io::SceneRobotSpec& r : scene.robots)
    {
        model::RobotData data(*r.model);
        data.basePose = r.globalPose;
        if (!r.initConfig.empty())
            for (const model::ConfigurationSpec& c : r.configurations)
                if (c.name == r.initConfig)
                    for (const auto& [nodeName, value] : c.values)
                    {
                        const model::NodeIndex node = r.model->findNode(nodeName);
                        if (node != model::kNoIndex)
                            model::setJointValue(*r.model, data, node, value);
                    }
        model::forwardKinematics(*r.model, data);
        addRobot(world, r.name, r.model, data, options);
    }
    for (const io::ObjectSpec& o : scene.obstacles)
        addObject(world, o, options);
    for (const io::ObjectSpec& o : scene.manipulationObjects)
        addObject(world, o, options);
    return world;
}

double SceneWorld::jointValueInModelUnits(int joint, double siValue) const
{
    return spec.joints[static_cast<std::size_t>(joint)].kind == JointKind::Prismatic
               ? siValue / kMetresPerMm
               : siValue;
}

double SceneWorld::jointValueToSi(int joint, double modelValue) const
{
    return spec.joints[static_cast<std::size_t>(joint)].kind == JointKind::Prismatic
               ? modelValue * kMetresPerMm
               : modelValue;
}

model::RobotData SceneWorld::robotData(std::size_t index, const WorldState& state) const
{
    const RobotBodies& robot = robots.at(index);
    const model::RobotModel& model = *robot.model;
    model::RobotData data(model);
    data.enforceJointLimits = false;
    for (std::size_t q = 0; q < robot.qJoint.size(); ++q)
        if (robot.qJoint[q] >= 0)
            data.q[static_cast<Eigen::Index>(q)] = jointValueInModelUnits(
                robot.qJoint[q], state.joints[static_cast<std::size_t>(robot.qJoint[q])].position);
    // The base where the root body is; every node where its body is (joint drift included).
    const int rootBody = robot.nodeBody[0];
    data.basePose = toMillimetres(state.bodies[static_cast<std::size_t>(rootBody)].pose *
                                  robot.nodeInBody[0]) *
                    model.node(0).localTransform.inverse();
    model::forwardKinematics(model, data);
    for (std::size_t i = 0; i < robot.nodeBody.size(); ++i)
        data.globalPoses[i] = toMillimetres(
            state.bodies[static_cast<std::size_t>(robot.nodeBody[i])].pose * robot.nodeInBody[i]);
    return data;
}

} // namespace simox::physics
