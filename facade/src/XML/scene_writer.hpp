#pragma once
// Facade Scene -> Simox scene XML (spec 8, 9). Internal to the library.

#include <VirtualRobot/VirtualRobot.h>

#include <simox/core/diagnostics.hpp>

#include <string>

namespace VirtualRobot::xmlio
{

std::string writeScene(const Scene& scene, const simox::WarningSink& warnings);

} // namespace VirtualRobot::xmlio
