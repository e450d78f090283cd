#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/Sensor/Sensor.h>

namespace VirtualRobot
{

/// A position sensor frame (<Sensor type='position'>).
class SIMOX_FACADE_EXPORT PositionSensor : public Sensor
{
  private:
    friend class Robot;
    using Sensor::Sensor;
};

} // namespace VirtualRobot
