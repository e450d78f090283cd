#pragma once
// Plugin kind "physics": a physics engine that simulates a WorldSpec with a fixed step.
//
// The engine plugin only integrates bodies and joints (BackendWorld). Everything that must be the
// same on every engine lives here, in the core: the input checks, the joint readback (computed
// from the body poses), the position controller that turns a position target into a velocity
// motor command, the units (SI inside; scene_world.hpp converts from the model's mm).

#include <simox/core/export.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/physics/world_spec.hpp>
#include <simox/plugin/parameters.hpp>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace simox::physics
{

/// A body's state (SI): the pose of the body frame, velocities of the body frame origin.
struct BodyState
{
    Pose pose = Pose::Identity();
    Eigen::Vector3d linearVelocity = Eigen::Vector3d::Zero();
    Eigen::Vector3d angularVelocity = Eigen::Vector3d::Zero();
};

/// The constraint force and torque a joint applied to its child body in the last step (world
/// frame, N and N m, the torque about the child's centre of mass).
struct JointFeedback
{
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero();
};

/// One contact point of the last step (world frame, m).
struct ContactPoint
{
    int bodyA = -1; ///< body index; -1 is the floor
    int bodyB = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    /// Unit normal from A towards B.
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double depth = 0.0;       ///< penetration (m, >= 0)
    double normalForce = 0.0; ///< N, >= 0
};

/// What a backend drives a joint with.
enum class MotorMode
{
    Free,     ///< no motor (limits still act)
    Velocity, ///< reach `value` (rad/s, m/s) with at most `maxEffort`
    Torque    ///< apply `value` (N m, N) to the child, its opposite to the parent
};

/// One engine's simulation of one WorldSpec. Written by plugins; used through PhysicsWorld.
class BackendWorld
{
  public:
    virtual ~BackendWorld() = default;
    /// Advances by one fixed step of the spec's timeStep.
    virtual void step() = 0;
    /// Takes effect from the next step on, until set again.
    virtual void setMotor(int joint, MotorMode mode, double value, double maxEffort) = 0;
    virtual BodyState bodyState(int body) const = 0;
    /// Moves a kinematic body (the caller checked its type).
    virtual void setBodyState(int body, const BodyState& state) = 0;
    virtual JointFeedback jointFeedback(int joint) const = 0;
    virtual std::vector<ContactPoint> contacts() const = 0;
};

/// Plugin kind "physics". Shared parameters (declared here, so every engine has them and a
/// config's [physics.NAME] table sets them): the position controller's gains and the default
/// motor effort. Engines add their own (solver iterations, ...).
class PhysicsWorld;
class SIMOX_CORE_EXPORT PhysicsEngine : public std::enable_shared_from_this<PhysicsEngine>,
                                        public plugin::Parameterized<PhysicsEngine>
{
  public:
    static constexpr const char* kPluginKind = "physics";

    virtual ~PhysicsEngine();
    virtual std::string name() const = 0;

    /// A world simulating `spec` (checked by validate(spec) first). The world keeps the engine,
    /// and with it the plugin library, alive.
    std::shared_ptr<PhysicsWorld> createWorld(const WorldSpec& spec);

    /// Position control: velocity command = v_ref + kp (q_ref - q) + kd (v_ref - v), clamped to
    /// the joint's max velocity, driven by the engine's velocity motor (SimDynamics' scheme).
    double positionGain() const { return positionGain_; }
    double velocityGain() const { return velocityGain_; }
    double defaultMaxEffort() const { return defaultMaxEffort_; }

    template <class Call> auto guarded(Call&& call) const -> decltype(call())
    {
        return plugin::guardedCall(kPluginKind, name(), std::forward<Call>(call));
    }

  protected:
    PhysicsEngine();
    virtual std::unique_ptr<BackendWorld> doCreateWorld(const WorldSpec& spec) = 0;

  private:
    double positionGain_ = 100.0;
    double velocityGain_ = 0.0;
    double defaultMaxEffort_ = 1000.0;
};

/// How a joint is driven.
struct JointCommand
{
    enum class Mode
    {
        Free,
        Position,
        Velocity,
        Torque
    };
    Mode mode = Mode::Free;
    double position = 0.0; ///< rad or m (Position)
    double velocity = 0.0; ///< rad/s or m/s (Position: the feed-forward; Velocity)
    double torque = 0.0;   ///< N m or N (Torque)
};

struct JointState
{
    double position = 0.0; ///< rad or m, in the JointSpec's convention (position at the start)
    double velocity = 0.0;
    /// The motor's torque (N m) or force (N) along the axis in the last step (Torque: the command).
    double effort = 0.0;
};

struct StateRequest
{
    bool contacts = true;
};

struct WorldState
{
    double time = 0.0; ///< simulated seconds
    std::vector<BodyState> bodies;
    std::vector<JointState> joints;
    std::vector<ContactPoint> contacts;
};

struct StepRequest
{
    /// Number of fixed steps, >= 0.
    long steps = 1;
};

struct StepResult
{
    double time = 0.0; ///< simulated seconds after the steps
    long steps = 0;
};

/// A running simulation: a WorldSpec, the engine's BackendWorld, the joint commands.
class SIMOX_CORE_EXPORT PhysicsWorld
{
  public:
    PhysicsWorld(std::shared_ptr<const PhysicsEngine> engine, WorldSpec spec,
                 std::unique_ptr<BackendWorld> backend);
    ~PhysicsWorld();
    PhysicsWorld(const PhysicsWorld&) = delete;
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;

    const WorldSpec& spec() const { return spec_; }
    const std::string& engineName() const { return engineName_; }
    /// -1 when there is none of that name.
    int findBody(const std::string& name) const;
    int findJoint(const std::string& name) const;

    /// Throws simox::Exception for an unknown joint or a value that is not finite.
    void setCommand(int joint, const JointCommand& command);
    const JointCommand& command(int joint) const;

    /// Runs `request.steps` fixed steps; the controller updates every position-controlled motor
    /// before each step.
    StepResult step(const StepRequest& request);
    double time() const { return time_; }

    BodyState body(int index) const;
    JointState joint(int index) const;
    WorldState state(const StateRequest& request = {}) const;
    /// Places a kinematic body (throws for other types).
    void setKinematicState(int body, const BodyState& state);

  private:
    void applyCommands();
    double rawPosition(int joint, double near) const;
    void checkBody(int index) const;
    void checkJoint(int index) const;

    std::shared_ptr<const PhysicsEngine> engine_;
    std::string engineName_;
    WorldSpec spec_;
    std::unique_ptr<BackendWorld> backend_;
    std::vector<JointCommand> commands_;
    /// Per joint: the child's initial pose in the parent's, for the readback.
    std::vector<Pose> childInParent0_;
    /// Per joint: the unit axis in the parent's frame (the world's for parent -1).
    std::vector<Eigen::Vector3d> axisInParent_;
    /// Per joint: the unwrapped position after the last step.
    std::vector<double> positions_;
    double time_ = 0.0;
    long steps_ = 0;
};

} // namespace simox::physics
