#pragma once

#include <VirtualRobot/export.h>
#include <Eigen/Core>
#include <VirtualRobot/Sensor/Sensor.h>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// A contact sensor on a node (<Sensor type='contact'>). Its contacts are set by a simulator;
/// a kinematic model alone reports none.
class SIMOX_FACADE_EXPORT ContactSensor : public Sensor
{
  public:
    struct Contact
    {
        std::string bodyName;                               ///< what the node touches
        Eigen::Vector3f position = Eigen::Vector3f::Zero(); ///< global, mm
        Eigen::Vector3f normal = Eigen::Vector3f::Zero();   ///< global, unit
        float force = 0.0f;                                 ///< N
    };

    const std::vector<Contact>& getContacts() const { return contacts_; }
    bool hasContact() const { return !contacts_.empty(); }
    void updateSensor(std::vector<Contact> contacts) { contacts_ = std::move(contacts); }

  private:
    friend class Robot;
    using Sensor::Sensor;
    std::vector<Contact> contacts_;
};

} // namespace VirtualRobot
