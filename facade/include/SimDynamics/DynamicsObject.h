#pragma once
// A scene object simulated by a DynamicsWorld (SimDynamics::DynamicsObject).

#include <SimDynamics/SimDynamics.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

#include <Eigen/Core>

#include <string>

namespace SimDynamics
{

class SIMOX_FACADE_EXPORT DynamicsObject
{
  public:
    VirtualRobot::ObstaclePtr getSceneObject() const { return object_; }
    std::string getName() const;
    VirtualRobot::SceneObject::Physics::SimulationType getSimType() const;

    /// The simulated pose (mm); the object's own pose before the first step.
    Eigen::Matrix4f getSimulatedPose() const;
    /// mm/s and rad/s of the object's frame.
    Eigen::Vector3f getLinearVelocity() const;
    Eigen::Vector3f getAngularVelocity() const;
    /// Moves a kinematic object (VirtualRobotException for other types or before the first step).
    void setPose(const Eigen::Matrix4f& pose);
    /// Copies the simulated pose into the scene object.
    void syncSceneObject();

  private:
    friend class DynamicsWorld;
    DynamicsObject(VirtualRobot::ObstaclePtr object, std::weak_ptr<DynamicsWorld> world)
        : object_(std::move(object)), world_(std::move(world))
    {
    }
    VirtualRobot::ObstaclePtr object_;
    std::weak_ptr<DynamicsWorld> world_;
    int body_ = -1; ///< in the world's spec, once added
};

} // namespace SimDynamics
