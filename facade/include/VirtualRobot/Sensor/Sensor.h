#pragma once

#include <Eigen/Core>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <simox/model/sensor.hpp>
#include <string>

namespace VirtualRobot
{

/// A sensor frame on a robot node (<Sensor>): global pose = node pose · local transform.
/// Owned by the robot; a SensorPtr keeps the robot alive.
class SIMOX_FACADE_EXPORT Sensor : public SceneObject
{
  public:
    ~Sensor() override;

    /// The node the sensor hangs on.
    RobotNodePtr getRobotNode() const;
    RobotNodePtr getParentNode() const { return getRobotNode(); }
    simox::model::SensorSpec::Type getSensorType() const { return spec_.type; }
    const simox::model::SensorSpec& getSpec() const { return spec_; }

    /// The transform from the node's frame to the sensor's.
    Eigen::Matrix4f getRobotNodeToSensorTransformation() const;
    Eigen::Matrix4f getGlobalPose() const override;
    /// Sensors move with their node: throws VirtualRobotException.
    void setGlobalPose(const Eigen::Matrix4f& pose) override;

    std::string toString() const override;

  protected:
    friend class Robot;
    Sensor(Robot& robot, simox::model::SensorSpec spec);

    Robot* robot_;
    simox::model::SensorSpec spec_;
};

} // namespace VirtualRobot
