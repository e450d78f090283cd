#pragma once
// RobotModel + RobotData -> Simox robot XML text. Internal to the library.

#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>

#include <string>

namespace VirtualRobot::xmlio
{

struct RobotWriteOptions
{
    bool endEffectors = true;
    bool nodeSets = true;
    bool sensors = true;
};

/// The model as Simox XML; the data's joint values become the nodes' initial values and the
/// transforms are written as exact Matrix4x4 (shortest round-trip decimal form).
std::string writeRobot(const simox::model::RobotModel& model, const simox::model::RobotData& data,
                       const RobotWriteOptions& options);

/// Pieces shared with the object and scene writers.
std::string xmlEscape(const std::string& s);
std::string matrix4x4Xml(const simox::Pose& pose, const std::string& indent);
std::string geometryXml(const simox::model::GeometrySpec& spec, const std::string& tag, const std::string& indent,
                        bool useAsCollisionModel);
std::string physicsXml(const simox::model::Physics& physics, const std::string& indent);
std::string configurationXml(const simox::model::ConfigurationSpec& config, const std::string& tag,
                             const std::string& indent);

} // namespace VirtualRobot::xmlio
