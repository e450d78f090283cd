#pragma once
// Pieces the robot, object and scene writers share. Internal to simox::io.

#include <simox/math/pose.hpp>
#include <simox/model/end_effector_spec.hpp>
#include <simox/model/geometry_spec.hpp>
#include <simox/model/physics.hpp>

#include <functional>
#include <string>

namespace simox::io::detail
{

std::string xmlEscape(const std::string& s);
/// ` name="value"` with the value escaped.
std::string xmlAttribute(const std::string& name, const std::string& value);
std::string matrix4x4Xml(const simox::Pose& pose, const std::string& indent);
/// `meshFile`, when set, gives the path written for each mesh file (RobotWriteOptions::meshFile).
std::string geometryXml(const simox::model::GeometrySpec& spec, const std::string& tag, const std::string& indent,
                        bool useAsCollisionModel,
                        const std::function<std::string(const std::string&)>& meshFile = {});
std::string physicsXml(const simox::model::Physics& physics, const std::string& indent);
std::string configurationXml(const simox::model::ConfigurationSpec& config, const std::string& tag,
                             const std::string& indent);

/// One level of indentation in every written file.
inline const std::string kIndentStep = "    ";

} // namespace simox::io::detail
