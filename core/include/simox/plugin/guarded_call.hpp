#pragma once

#include <VirtualRobot/VirtualRobotException.h>
#include <exception>
#include <string>

namespace simox::plugin
{

/// Runs `call` (a call into plugin code) and converts whatever it throws into a
/// VirtualRobotException that names the plugin, so callers only ever see the library's own
/// exception type. A VirtualRobotException keeps its message but is thrown anew here: the
/// original object was made by plugin code (with the plugin's copy of the inline destructor),
/// and destroying it after the plugin's library is
/// unloaded (an exception that ends a program) would call into unmapped code.
template <class Call>
auto guardedCall(const char* kind, const std::string& pluginName, Call&& call) -> decltype(call())
{
    try
    {
        return call();
    }
    catch (const VirtualRobot::VirtualRobotException& e)
    {
        if (e.file().empty())
            throw VirtualRobot::VirtualRobotException(e.message());
        throw VirtualRobot::VirtualRobotException(e.file(), e.line(), e.message());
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
