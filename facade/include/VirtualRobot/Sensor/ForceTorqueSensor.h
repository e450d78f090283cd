#pragma once

#include <VirtualRobot/export.h>
#include <Eigen/Core>
#include <VirtualRobot/Sensor/Sensor.h>

namespace VirtualRobot
{

/// A force-torque sensor frame (<Sensor type='forcetorque'>). Its reading is set by a simulator
/// or driver; a kinematic model alone reads zero.
class SIMOX_FACADE_EXPORT ForceTorqueSensor : public Sensor
{
  public:
    /// (fx fy fz tx ty tz) in the sensor frame, N and N m.
    const Eigen::Matrix<float, 6, 1>& getWrench() const { return wrench_; }
    Eigen::Vector3f getForce() const { return wrench_.head<3>(); }
    Eigen::Vector3f getTorque() const { return wrench_.tail<3>(); }
    void updateSensor(const Eigen::Matrix<float, 6, 1>& wrench) { wrench_ = wrench; }

  private:
    friend class Robot;
    using Sensor::Sensor;
    Eigen::Matrix<float, 6, 1> wrench_ = Eigen::Matrix<float, 6, 1>::Zero();
};

} // namespace VirtualRobot
