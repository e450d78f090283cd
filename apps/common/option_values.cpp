#include "option_values.hpp"

#include <charconv>
#include <cmath>

namespace simox::tool
{

double parseFiniteNumber(const std::string& option, const std::string& text)
{
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        throw UsageError(option + ": '" + text + "' is not a finite number");
    return value;
}

std::pair<std::string, double> parseJointAssignment(const std::string& text)
{
    const std::size_t eq = text.rfind('=');
    if (eq == std::string::npos || eq == 0)
        throw UsageError("--set expects NODE=VALUE, got '" + text + "'");
    return {text.substr(0, eq), parseFiniteNumber("--set " + text, text.substr(eq + 1))};
}

int parsePixelSize(const std::string& option, const std::string& text, int minimum, int maximum)
{
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < minimum || value > maximum)
        throw UsageError(option + ": '" + text + "' is not a size in pixels (" + std::to_string(minimum) + ".." +
                         std::to_string(maximum) + ")");
    return value;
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
