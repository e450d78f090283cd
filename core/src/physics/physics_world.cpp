#include <simox/core/exception.hpp>
#include <simox/physics/physics_engine.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace simox::physics
{

PhysicsEngine::PhysicsEngine()
{
    declareParam("position_gain",
                 "position control: 1/s from position error to velocity command (kp)",
                 positionGain_, {0.0, 1e6});
    declareParam("velocity_gain",
                 "position control: share of the velocity error added to the command (kd)",
                 velocityGain_, {0.0, 1e3});
    declareParam("default_max_effort",
                 "motor torque (N m) or force (N) of joints without <MaxTorque>", defaultMaxEffort_,
                 {0.0, 1e9});
}

PhysicsEngine::~PhysicsEngine() = default;

std::shared_ptr<PhysicsWorld> PhysicsEngine::createWorld(const WorldSpec& spec)
{
    validate(spec);
    if (positionGain_ * spec.timeStep > 1.0)
        throw simox::Exception(owner() + ": position_gain " + std::to_string(positionGain_) +
                               " /s times the step " + std::to_string(spec.timeStep) +
                               " s exceeds 1 (the controller would overshoot every step)");
    std::unique_ptr<BackendWorld> backend = guarded([&] { return doCreateWorld(spec); });
    return std::make_shared<PhysicsWorld>(shared_from_this(), spec, std::move(backend));
}

namespace
{

/// The parent's initial pose (the world's for parent -1).
Pose parentPose(const WorldSpec& spec, int parent)
{
    return parent < 0 ? Pose::Identity() : spec.bodies[static_cast<std::size_t>(parent)].pose;
}

/// The angle of the rotation `r` about the unit axis `a` (the twist of a swing-twist split).
double twistAngle(const Eigen::Matrix3d& r, const Eigen::Vector3d& a)
{
    const Eigen::Quaterniond q(r);
    return 2.0 * std::atan2(q.vec().dot(a), q.w());
}

} // namespace

PhysicsWorld::PhysicsWorld(std::shared_ptr<const PhysicsEngine> engine, WorldSpec spec,
                           std::unique_ptr<BackendWorld> backend)
    : engine_(std::move(engine)), engineName_(engine_->name()), spec_(std::move(spec)),
      backend_(std::move(backend)), commands_(spec_.joints.size())
{
    for (const JointSpec& joint : spec_.joints)
    {
        const Pose parent = parentPose(spec_, joint.parent);
        childInParent0_.push_back(parent.inverse() *
                                  spec_.bodies[static_cast<std::size_t>(joint.child)].pose);
        axisInParent_.push_back((parent.linear().transpose() * joint.axis).normalized());
        positions_.push_back(joint.position);
    }
}

PhysicsWorld::~PhysicsWorld()
{
    // The backend world is plugin code: destroy it while the engine (the library) is alive.
    backend_.reset();
}

int PhysicsWorld::findBody(const std::string& name) const
{
    for (std::size_t i = 0; i < spec_.bodies.size(); ++i)
        if (spec_.bodies[i].name == name)
            return static_cast<int>(i);
    return -1;
}

int PhysicsWorld::findJoint(const std::string& name) const
{
    for (std::size_t i = 0; i < spec_.joints.size(); ++i)
        if (spec_.joints[i].name == name)
            return static_cast<int>(i);
    return -1;
}

void PhysicsWorld::checkBody(int index) const
{
    if (index < 0 || index >= static_cast<int>(spec_.bodies.size()))
        throw simox::Exception("physics world: expected a body index in [0, " +
                               std::to_string(spec_.bodies.size()) + "), got " +
                               std::to_string(index));
}

void PhysicsWorld::checkJoint(int index) const
{
    if (index < 0 || index >= static_cast<int>(spec_.joints.size()))
        throw simox::Exception("physics world: expected a joint index in [0, " +
                               std::to_string(spec_.joints.size()) + "), got " +
                               std::to_string(index));
}

void PhysicsWorld::setCommand(int joint, const JointCommand& command)
{
    checkJoint(joint);
    if (!std::isfinite(command.position) || !std::isfinite(command.velocity) ||
        !std::isfinite(command.torque))
        throw simox::Exception("joint '" + spec_.joints[static_cast<std::size_t>(joint)].name +
                               "': the command is not finite");
    commands_[static_cast<std::size_t>(joint)] = command;
}

const JointCommand& PhysicsWorld::command(int joint) const
{
    checkJoint(joint);
    return commands_[static_cast<std::size_t>(joint)];
}

void PhysicsWorld::applyCommands()
{
    for (std::size_t j = 0; j < spec_.joints.size(); ++j)
    {
        const JointSpec& spec = spec_.joints[j];
        const JointCommand& c = commands_[j];
        const double effort = spec.maxEffort > 0.0 ? spec.maxEffort : engine_->defaultMaxEffort();
        double velocity = c.velocity;
        switch (c.mode)
        {
        case JointCommand::Mode::Free:
            backend_->setMotor(static_cast<int>(j), MotorMode::Free, 0.0, 0.0);
            continue;
        case JointCommand::Mode::Torque:
            backend_->setMotor(static_cast<int>(j), MotorMode::Torque, c.torque, 0.0);
            continue;
        case JointCommand::Mode::Position:
        {
            const JointState s = joint(static_cast<int>(j));
            velocity = c.velocity + engine_->positionGain() * (c.position - s.position) +
                       engine_->velocityGain() * (c.velocity - s.velocity);
            break;
        }
        case JointCommand::Mode::Velocity:
            break;
        }
        if (spec.maxVelocity > 0.0)
            velocity = std::clamp(velocity, -spec.maxVelocity, spec.maxVelocity);
        backend_->setMotor(static_cast<int>(j), MotorMode::Velocity, velocity, effort);
    }
}

StepResult PhysicsWorld::step(const StepRequest& request)
{
    if (request.steps < 0)
        throw simox::Exception("physics world: expected a number of steps >= 0, got " +
                               std::to_string(request.steps));
    for (long i = 0; i < request.steps; ++i)
    {
        applyCommands();
        engine_->guarded([&] { backend_->step(); });
        time_ += spec_.timeStep;
        ++steps_;
        // Unwrap the joint angles: each reading is taken within half a turn of the last.
        for (std::size_t j = 0; j < spec_.joints.size(); ++j)
            positions_[j] = rawPosition(static_cast<int>(j), positions_[j]);
    }
    return {time_, request.steps};
}

double PhysicsWorld::rawPosition(int index, double near) const
{
    const JointSpec& spec = spec_.joints[static_cast<std::size_t>(index)];
    const Pose parent = spec.parent < 0 ? Pose::Identity() : backend_->bodyState(spec.parent).pose;
    const Pose child = backend_->bodyState(spec.child).pose;
    const Pose& c0 = childInParent0_[static_cast<std::size_t>(index)];
    const Eigen::Vector3d& axisInParent = axisInParent_[static_cast<std::size_t>(index)];
    const Pose childInParent = parent.inverse() * child;
    if (spec.kind == JointKind::Prismatic)
        return spec.position +
               axisInParent.dot(childInParent.translation() - c0.translation());
    double angle = spec.position +
                   twistAngle(childInParent.linear() * c0.linear().transpose(), axisInParent);
    const double turn = 2.0 * M_PI;
    angle += turn * std::round((near - angle) / turn);
    return angle;
}

BodyState PhysicsWorld::body(int index) const
{
    checkBody(index);
    return engine_->guarded([&] { return backend_->bodyState(index); });
}

JointState PhysicsWorld::joint(int index) const
{
    checkJoint(index);
    const JointSpec& spec = spec_.joints[static_cast<std::size_t>(index)];
    JointState state;
    state.position = positions_[static_cast<std::size_t>(index)];
    const BodyState parent = spec.parent < 0 ? BodyState{} : backend_->bodyState(spec.parent);
    const BodyState child = backend_->bodyState(spec.child);
    const Eigen::Vector3d axis =
        parent.pose.linear() * axisInParent_[static_cast<std::size_t>(index)];
    const Pose child0 = spec_.bodies[static_cast<std::size_t>(spec.child)].pose;
    const Eigen::Vector3d anchor = child.pose * (child0.inverse() * spec.anchor);
    const JointFeedback feedback = backend_->jointFeedback(index);
    const Eigen::Vector3d comChild =
        child.pose * spec_.bodies[static_cast<std::size_t>(spec.child)].com;
    if (spec.kind == JointKind::Revolute)
    {
        state.velocity = axis.dot(child.angularVelocity - parent.angularVelocity);
        state.effort = axis.dot(feedback.torque + (comChild - anchor).cross(feedback.force));
    }
    else
    {
        const Eigen::Vector3d parentPointVelocity =
            parent.linearVelocity +
            parent.angularVelocity.cross(child.pose.translation() - parent.pose.translation());
        state.velocity = axis.dot(child.linearVelocity - parentPointVelocity);
        state.effort = axis.dot(feedback.force);
    }
    const JointCommand& c = commands_[static_cast<std::size_t>(index)];
    if (c.mode == JointCommand::Mode::Torque)
        state.effort = c.torque;
    return state;
}

WorldState PhysicsWorld::state(const StateRequest& request) const
{
    WorldState result;
    result.time = time_;
    for (std::size_t i = 0; i < spec_.bodies.size(); ++i)
        result.bodies.push_back(body(static_cast<int>(i)));
    for (std::size_t j = 0; j < spec_.joints.size(); ++j)
        result.joints.push_back(joint(static_cast<int>(j)));
    if (request.contacts)
        result.contacts = engine_->guarded([&] { return backend_->contacts(); });
    return result;
}

void PhysicsWorld::setKinematicState(int index, const BodyState& state)
{
    checkBody(index);
    const BodySpec& body = spec_.bodies[static_cast<std::size_t>(index)];
    if (body.type != BodyType::Kinematic)
        throw simox::Exception("body '" + body.name + "': expected a kinematic body, got a " +
                               (body.type == BodyType::Dynamic ? "dynamic" : "static") + " one");
    if (!state.pose.matrix().allFinite() || !state.linearVelocity.allFinite() ||
        !state.angularVelocity.allFinite())
        throw simox::Exception("body '" + body.name + "': the state is not finite");
    engine_->guarded([&] { backend_->setBodyState(index, state); });
}

} // namespace simox::physics
