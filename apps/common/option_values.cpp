#include "option_values.hpp"

#include "numeric_option.hpp"

namespace simox::tool
{

std::pair<std::string, double> parseJointAssignment(const std::string& text)
{
    const std::size_t eq = text.rfind('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError("--set expects NODE=VALUE, got '" + text + "'");
    return {text.substr(0, eq), parseNumberOption("--set " + text, text.substr(eq + 1))};
}

int parsePixelSize(const std::string& option, const std::string& text, int minimum, int maximum)
{
    return parseIntegerOption<int>(option, text, minimum, maximum);
}

VirtualRobot::SceneObject::VisualizationType parseVisualizationMode(const std::string& text)
{
    if (text == "full")
        return VirtualRobot::SceneObject::Full;
    if (text == "collision")
        return VirtualRobot::SceneObject::Collision;
    if (text == "colldata" || text == "collisiondata")
        return VirtualRobot::SceneObject::CollisionData;
    throw UsageError("--mode must be full, collision or colldata, not '" + text + "'");
}

} // namespace simox::tool
