#pragma once

#include <VirtualRobot/Sensor/Sensor.h>

namespace VirtualRobot
{

/// A camera sensor frame (<Sensor type='camera'>).
class SIMOX_CORE_EXPORT CameraSensor : public Sensor
{
  private:
    friend class Robot;
    using Sensor::Sensor;
};

} // namespace VirtualRobot
