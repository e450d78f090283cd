#include <SimDynamics/DynamicsWorld.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/math/pose.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/physics/select_engine.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>

#include <cmath>

namespace SimDynamics
{

using simox::physics::JointCommand;

DynamicsWorldPtr DynamicsWorld::Init(const std::string& engine)
{
    const simox::plugin::Config config =
        simox::plugin::loadConfig(simox::plugin::ConfigSearch::fromEnvironment());
    simox::plugin::PluginRegistry registry = simox::plugin::discoverPlugins(config);
    DynamicsWorldPtr world(new DynamicsWorld());
    world->engine_ = simox::physics::createEngine(registry, config, engine);
    world->options_.floor = false;
    world->scene_.spec.floor = false;
    return world;
}

DynamicsWorld::~DynamicsWorld() = default;

std::string DynamicsWorld::getEngineName() const { return engine_->name(); }

void DynamicsWorld::requireNotStarted(const std::string& what) const
{
    if (world_)
        throw VirtualRobot::VirtualRobotException("DynamicsWorld: " + what +
                                                  " before the first stepSimulation");
}

void DynamicsWorld::createFloorPlane(float heightMm)
{
    requireNotStarted("create the floor");
    scene_.spec.floor = true;
    scene_.spec.floorHeight = 0.001 * heightMm;
}

void DynamicsWorld::setTimeStep(float seconds)
{
    requireNotStarted("set the time step");
    if (!(seconds > 0.0f) || !std::isfinite(seconds))
        throw VirtualRobot::VirtualRobotException("DynamicsWorld: expected a time step > 0 s, got " +
                                                  std::to_string(seconds) + " s");
    scene_.spec.timeStep = seconds;
}

float DynamicsWorld::getTimeStep() const { return static_cast<float>(scene_.spec.timeStep); }

DynamicsRobotPtr DynamicsWorld::CreateDynamicsRobot(const VirtualRobot::RobotPtr& robot)
{
    if (!robot)
        throw VirtualRobot::VirtualRobotException("DynamicsWorld::CreateDynamicsRobot: no robot");
    return DynamicsRobotPtr(new DynamicsRobot(robot, weak_from_this()));
}

DynamicsObjectPtr DynamicsWorld::CreateDynamicsObject(const VirtualRobot::ObstaclePtr& object)
{
    if (!object)
        throw VirtualRobot::VirtualRobotException("DynamicsWorld::CreateDynamicsObject: no object");
    return DynamicsObjectPtr(new DynamicsObject(object, weak_from_this()));
}

void DynamicsWorld::addRobot(const DynamicsRobotPtr& robot)
{
    requireNotStarted("add robots");
    if (!robot || robot->added_ || robot->world_.lock().get() != this)
        throw VirtualRobot::VirtualRobotException(
            "DynamicsWorld::addRobot: expected a robot made by this world's CreateDynamicsRobot, not yet added");
    const VirtualRobot::RobotPtr& r = robot->getRobot();
    robot->index_ = simox::physics::addRobot(scene_, r->getName(), r->modelPtr(), r->data(), options_);
    robot->added_ = true;
    robots_.push_back(robot);
}

void DynamicsWorld::addObject(const DynamicsObjectPtr& object)
{
    requireNotStarted("add objects");
    if (!object || object->body_ >= 0 || object->world_.lock().get() != this)
        throw VirtualRobot::VirtualRobotException(
            "DynamicsWorld::addObject: expected an object made by this world's CreateDynamicsObject, not yet added");
    const VirtualRobot::ObstaclePtr& o = object->getSceneObject();
    simox::io::ObjectSpec spec;
    spec.kind = std::dynamic_pointer_cast<VirtualRobot::ManipulationObject>(o)
                    ? simox::io::ObjectKind::ManipulationObject
                    : simox::io::ObjectKind::Obstacle;
    spec.name = o->getName();
    spec.physics = o->getPhysics().toEngine();
    spec.globalPose = simox::math::fromMatrix4f(o->getGlobalPose());
    spec.sourceFile = o->getFilename();
    if (!o->getPrimitives().empty())
    {
        spec.collision.present = true;
        spec.collision.primitives = o->getPrimitives();
    }
    else if (o->getCollisionModel() && o->getCollisionModel()->getTriMeshModel())
    {
        spec.collision.present = true;
        spec.collision.mesh = o->getCollisionModel()->getTriMeshModel();
    }
    object->body_ = simox::physics::addObject(scene_, spec, options_);
    objects_.push_back(object);
}

simox::physics::PhysicsWorld& DynamicsWorld::started()
{
    if (!world_)
        world_ = engine_->createWorld(scene_.spec);
    return *world_;
}

void DynamicsWorld::stepSimulation(float seconds)
{
    if (!(seconds >= 0.0f) || !std::isfinite(seconds))
        throw VirtualRobot::VirtualRobotException("DynamicsWorld::stepSimulation: expected seconds >= 0, got " +
                                                  std::to_string(seconds));
    simox::physics::PhysicsWorld& world = started();
    world.step({std::lround(seconds / world.spec().timeStep)});
}

double DynamicsWorld::getTime() const { return world_ ? world_->time() : 0.0; }

// DynamicsObject

std::string DynamicsObject::getName() const { return object_->getName(); }

VirtualRobot::SceneObject::Physics::SimulationType DynamicsObject::getSimType() const
{
    using T = VirtualRobot::SceneObject::Physics;
    const std::shared_ptr<DynamicsWorld> world = world_.lock();
    if (!world || body_ < 0)
        return object_->getSimulationType();
    switch (world->scene_.spec.bodies[static_cast<std::size_t>(body_)].type)
    {
    case simox::physics::BodyType::Dynamic:
        return T::eDynamic;
    case simox::physics::BodyType::Kinematic:
        return T::eKinematic;
    case simox::physics::BodyType::Static:
        break;
    }
    return T::eStatic;
}

namespace
{
std::shared_ptr<DynamicsWorld> lockWorld(const std::weak_ptr<DynamicsWorld>& world)
{
    std::shared_ptr<DynamicsWorld> w = world.lock();
    if (!w)
        throw VirtualRobot::VirtualRobotException("SimDynamics: the DynamicsWorld is gone");
    return w;
}
} // namespace

Eigen::Matrix4f DynamicsObject::getSimulatedPose() const
{
    const std::shared_ptr<DynamicsWorld> world = lockWorld(world_);
    if (body_ < 0 || !world->getPhysicsWorld())
        return object_->getGlobalPose();
    return simox::math::toMatrix4f(simox::physics::toMillimetres(world->getPhysicsWorld()->body(body_).pose));
}

Eigen::Vector3f DynamicsObject::getLinearVelocity() const
{
    const std::shared_ptr<DynamicsWorld> world = lockWorld(world_);
    if (body_ < 0 || !world->getPhysicsWorld())
        return Eigen::Vector3f::Zero();
    return (1000.0 * world->getPhysicsWorld()->body(body_).linearVelocity).cast<float>();
}

Eigen::Vector3f DynamicsObject::getAngularVelocity() const
{
    const std::shared_ptr<DynamicsWorld> world = lockWorld(world_);
    if (body_ < 0 || !world->getPhysicsWorld())
        return Eigen::Vector3f::Zero();
    return world->getPhysicsWorld()->body(body_).angularVelocity.cast<float>();
}

void DynamicsObject::setPose(const Eigen::Matrix4f& pose)
{
    const std::shared_ptr<DynamicsWorld> world = lockWorld(world_);
    if (body_ < 0)
        throw VirtualRobot::VirtualRobotException("DynamicsObject '" + getName() + "': not added to the world");
    simox::physics::BodyState state;
    state.pose = simox::physics::toMetres(simox::math::fromMatrix4f(pose));
    world->started().setKinematicState(body_, state);
}

void DynamicsObject::syncSceneObject() { object_->setGlobalPose(getSimulatedPose()); }

// DynamicsRobot

std::shared_ptr<DynamicsWorld> DynamicsRobot::world() const
{
    std::shared_ptr<DynamicsWorld> w = lockWorld(world_);
    if (!added_)
        throw VirtualRobot::VirtualRobotException("DynamicsRobot '" + robot_->getName() +
                                                  "': not added to the world");
    return w;
}

int DynamicsRobot::jointOf(const std::string& node) const
{
    const std::shared_ptr<DynamicsWorld> w = world();
    const simox::physics::RobotBodies& bodies = w->scene_.robots[index_];
    const simox::model::NodeIndex n = bodies.model->findNode(node);
    if (n == simox::model::kNoIndex)
        throw VirtualRobot::VirtualRobotException("DynamicsRobot '" + robot_->getName() + "': no node '" + node + "'");
    const simox::model::JointIndex q = bodies.model->node(n).jointIndex;
    if (q == simox::model::kNoIndex || bodies.qJoint[static_cast<std::size_t>(q)] < 0)
        throw VirtualRobot::VirtualRobotException("DynamicsRobot '" + robot_->getName() + "': node '" + node +
                                                  "' is not a joint");
    return bodies.qJoint[static_cast<std::size_t>(q)];
}

void DynamicsRobot::actuateNode(const std::string& node, float jointValue, float jointVelocity)
{
    const std::shared_ptr<DynamicsWorld> w = world();
    const int j = jointOf(node);
    w->started().setCommand(j, {JointCommand::Mode::Position, w->scene_.jointValueToSi(j, jointValue),
                                w->scene_.jointValueToSi(j, jointVelocity), 0.0});
}

void DynamicsRobot::actuateNodeVel(const std::string& node, float jointVelocity)
{
    const std::shared_ptr<DynamicsWorld> w = world();
    const int j = jointOf(node);
    w->started().setCommand(j, {JointCommand::Mode::Velocity, 0.0, w->scene_.jointValueToSi(j, jointVelocity), 0.0});
}

void DynamicsRobot::actuateNodeTorque(const std::string& node, float torque)
{
    const std::shared_ptr<DynamicsWorld> w = world();
    w->started().setCommand(jointOf(node), {JointCommand::Mode::Torque, 0.0, 0.0, torque});
}

void DynamicsRobot::disableNodeActuation(const std::string& node)
{
    const std::shared_ptr<DynamicsWorld> w = world();
    w->started().setCommand(jointOf(node), {});
}

void DynamicsRobot::actuateAllAtCurrentValues()
{
    const std::shared_ptr<DynamicsWorld> w = world();
    simox::physics::PhysicsWorld& pw = w->started();
    for (int j : w->scene_.robots[index_].qJoint)
        if (j >= 0)
            pw.setCommand(j, {JointCommand::Mode::Position, pw.joint(j).position, 0.0, 0.0});
}

float DynamicsRobot::getJointAngle(const std::string& node) const
{
    const std::shared_ptr<DynamicsWorld> w = world();
    const int j = jointOf(node);
    return static_cast<float>(w->scene_.jointValueInModelUnits(j, w->started().joint(j).position));
}

float DynamicsRobot::getJointSpeed(const std::string& node) const
{
    const std::shared_ptr<DynamicsWorld> w = world();
    const int j = jointOf(node);
    return static_cast<float>(w->scene_.jointValueInModelUnits(j, w->started().joint(j).velocity));
}

float DynamicsRobot::getJointTorque(const std::string& node) const
{
    const std::shared_ptr<DynamicsWorld> w = world();
    return static_cast<float>(w->started().joint(jointOf(node)).effort);
}

Eigen::Matrix4f DynamicsRobot::getNodePose(const std::string& node) const
{
    const std::shared_ptr<DynamicsWorld> w = world();
    const simox::physics::RobotBodies& bodies = w->scene_.robots[index_];
    const simox::model::NodeIndex n = bodies.model->findNode(node);
    if (n == simox::model::kNoIndex)
        throw VirtualRobot::VirtualRobotException("DynamicsRobot '" + robot_->getName() + "': no node '" + node + "'");
    const int body = bodies.nodeBody[static_cast<std::size_t>(n)];
    return simox::math::toMatrix4f(simox::physics::toMillimetres(
        w->started().body(body).pose * bodies.nodeInBody[static_cast<std::size_t>(n)]));
}

void DynamicsRobot::syncRobot()
{
    const std::shared_ptr<DynamicsWorld> w = world();
    robot_->data() = w->scene_.robotData(index_, w->started().state({false}));
}

} // namespace SimDynamics
