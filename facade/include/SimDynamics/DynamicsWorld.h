#pragma once
// SimDynamics in the spirit of Simox's: a world of DynamicsRobot and DynamicsObject on a physics
// engine plugin (bullet or ode). A thin stateful layer over simox::physics (the engine's
// PhysicsWorld and the scene-to-world conversion); the manual's units: mm, rad, kg, Matrix4f.

#include <SimDynamics/DynamicsObject.h>
#include <SimDynamics/DynamicsRobot.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

#include <simox/physics/physics_engine.hpp>
#include <simox/physics/scene_world.hpp>

#include <memory>
#include <string>
#include <vector>

namespace SimDynamics
{

class SIMOX_FACADE_EXPORT DynamicsWorld : public std::enable_shared_from_this<DynamicsWorld>
{
  public:
    /// A world on `engine` ("bullet", "ode"), or by the config (`[physics] backend`), else the
    /// first engine found. Throws VirtualRobotException when there is none.
    static DynamicsWorldPtr Init(const std::string& engine = "");
    ~DynamicsWorld();

    std::string getEngineName() const;
    /// The engine plugin, to set its declared parameters before the first step.
    simox::physics::PhysicsEngine& getEngine() { return *engine_; }

    /// The floor z = heightMm (none until this is called).
    void createFloorPlane(float heightMm = 0.0f);
    /// The fixed step (s), default 0.001.
    void setTimeStep(float seconds);
    float getTimeStep() const;

    /// A dynamics robot of `robot` in its current configuration and pose (root fixed).
    DynamicsRobotPtr CreateDynamicsRobot(const VirtualRobot::RobotPtr& robot);
    /// A dynamics object of an obstacle or manipulation object at its pose, with its <Physics>.
    DynamicsObjectPtr CreateDynamicsObject(const VirtualRobot::ObstaclePtr& object);
    /// Robots and objects join the world before its first step (else VirtualRobotException).
    void addRobot(const DynamicsRobotPtr& robot);
    void addObject(const DynamicsObjectPtr& object);
    std::vector<DynamicsRobotPtr> getRobots() const { return robots_; }
    std::vector<DynamicsObjectPtr> getObjects() const { return objects_; }

    /// Advances by `seconds` in fixed steps (rounded to whole steps). The first call builds the
    /// engine's world: bad <Physics> fails here, naming the node.
    void stepSimulation(float seconds);
    /// Simulated seconds so far.
    double getTime() const;

    /// The engine's world (null before the first step) and what was made of each robot.
    simox::physics::PhysicsWorld* getPhysicsWorld() { return world_.get(); }
    const simox::physics::SceneWorld& getSceneWorld() const { return scene_; }

  private:
    friend class DynamicsRobot;
    friend class DynamicsObject;
    DynamicsWorld() = default;
    simox::physics::PhysicsWorld& started();
    void requireNotStarted(const std::string& what) const;

    std::shared_ptr<simox::physics::PhysicsEngine> engine_;
    simox::physics::SceneWorldOptions options_;
    simox::physics::SceneWorld scene_;
    std::shared_ptr<simox::physics::PhysicsWorld> world_;
    std::vector<DynamicsRobotPtr> robots_;
    std::vector<DynamicsObjectPtr> objects_;
};

} // namespace SimDynamics
