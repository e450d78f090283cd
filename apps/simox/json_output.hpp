#pragma once
// How every command prints its --json output: one rule for text that is not valid UTF-8.
//
// A file name (Linux allows any bytes but '/' and NUL), a name read from a file the XML check
// did not see (a mesh path, a name built from a path) or an option's value can hold bytes that
// are not UTF-8, which a JSON string cannot hold. The output is still written: each invalid
// byte sequence becomes U+FFFD (the replacement character), and one warning on stderr says so,
// instead of the JSON library's exception text and exit status 2.

#include <nlohmann/json.hpp>

#include <iostream>
#include <string>

namespace simox::tool
{

/// The text of `value` (`indent` as nlohmann::json::dump; -1: one line), invalid UTF-8 replaced
/// by U+FFFD with the warning "simox: warning: the JSON output ... U+FFFD" on stderr.
inline std::string jsonText(const nlohmann::json& value, int indent = 2)
{
    try
    {
        return value.dump(indent);
    }
    catch (const nlohmann::json::type_error& error)
    {
        if (error.id != 316) // invalid UTF-8
            throw;
    }
    std::cerr << "simox: warning: the JSON output holds text that is not valid UTF-8 (a file or "
                 "name given in another encoding); each invalid byte is written as U+FFFD\n";
    return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

} // namespace simox::tool
