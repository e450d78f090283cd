#pragma once

#include <cstdint>
#include <string>
#include <variant>

namespace simox::plugin
{

/// One option value as configs and planner parameters carry it (a TOML scalar).
using OptionValue = std::variant<bool, std::int64_t, double, std::string>;

/// "boolean", "integer", "float" or "string": the words error messages use.
inline const char* optionTypeName(const OptionValue& value)
{
    static constexpr const char* kNames[] = {"boolean", "integer", "float", "string"};
    return kNames[value.index()];
}

/// The value as a config file would spell it: true, 3, 0.05, "text".
inline std::string optionToString(const OptionValue& value)
{
    struct Printer
    {
        std::string operator()(bool b) const { return b ? "true" : "false"; }
        std::string operator()(std::int64_t i) const { return std::to_string(i); }
        std::string operator()(double d) const
        {
            std::string text = std::to_string(d);
            // std::to_string prints 6 decimals; drop the trailing zeros but keep one digit.
            while (text.size() > 1 && text.back() == '0' && text[text.size() - 2] != '.')
                text.pop_back();
            return text;
        }
        std::string operator()(const std::string& s) const { return "\"" + s + "\""; }
    };
    return std::visit(Printer{}, value);
}

} // namespace simox::plugin
