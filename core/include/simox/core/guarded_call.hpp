#pragma once

#include <exception>
#include <simox/core/exception.hpp>
#include <string>

namespace simox
{

/// Runs `call` (a call into plugin code) and converts whatever it throws into a
/// simox::Exception that names the plugin, so callers only ever see the library's own
/// exception type. A simox::Exception keeps its message but is thrown anew here: the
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
    catch (const simox::Exception& e)
    {
        if (e.file().empty())
            throw simox::Exception(e.message());
        throw simox::Exception(e.file(), e.line(), e.message());
    }
    catch (const std::exception& e)
    {
        throw simox::Exception(std::string(kind) + " plugin '" + pluginName + "': " + e.what());
    }
    catch (...)
    {
        throw simox::Exception(std::string(kind) + " plugin '" + pluginName +
                               "': unknown exception");
    }
}

} // namespace simox

namespace simox::plugin
{
/// Where plugin code has called it since the plugin kinds were written.
using simox::guardedCall;
} // namespace simox::plugin
