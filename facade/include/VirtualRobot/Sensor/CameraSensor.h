#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/Sensor/Sensor.h>

namespace VirtualRobot
{

/// A camera sensor frame (<Sensor type='camera'>).
class SIMOX_FACADE_EXPORT CameraSensor : public Sensor
{
  private:
    friend class Robot;
    using Sensor::Sensor;
};

} // namespace VirtualRobot
