#pragma once

#include <VirtualRobot/VirtualRobotException.h>
#include <exception>
#include <string>

namespace simox::plugin
{

/// Runs `call` (a call into plugin code) and converts whatever it throws into a
/// VirtualRobotException that names the plugin, so callers only ever see the library's own
/// exception type. A VirtualRobotException passes through unchanged.
template <class Call>
auto guardedCall(const char* kind, const std::string& pluginName, Call&& call) -> decltype(call())
{
    try
    {
        return call();
    }
    catch (const VirtualRobot::VirtualRobotException&)
    {
        throw;
    }
    catch (const std::exception& e)
    {
        throw VirtualRobot::VirtualRobotException(std::string(kind) + " plugin '" + pluginName +
                                                  "': " + e.what());
    }
    catch (...)
    {
        throw VirtualRobot::VirtualRobotException(std::string(kind) + " plugin '" + pluginName +
                                                  "': unknown exception");
    }
}

} // namespace simox::plugin
