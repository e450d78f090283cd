#pragma once
// Declared parameters: the one mechanism every plugin kind uses to expose its settings by name,
// so that configs ([KIND.NAME] tables), `simox config` and GUIs can list and set them.

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <simox/core/exception.hpp>
#include <simox/plugin/option_value.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace simox::plugin
{

/// One declared parameter as listed by params().
struct ParameterInfo
{
    std::string name;
    std::string description;
    /// The current value.
    OptionValue value;
    /// The value the member had when it was declared (the plugin's built-in default).
    OptionValue defaultValue;
};

/// Closed bounds for a numeric parameter; a value outside them is refused.
struct ParameterRange
{
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
};

/// Parameters bound to members of one object. Declaring stores a typed pointer to the member
/// (no code of the declaring library runs when a value is set), so values are checked and
/// converted here, on the caller's side. `owner` names the object in messages, e.g.
/// "ik-solver 'lm'".
class ParameterSet
{
  public:
    /// Declares `key` stored in `member`: bool, an integer type, float, double or std::string.
    /// The member's current value is the parameter's default. Declaring a key again replaces
    /// its binding (a derived class may re-declare a base class's parameter).
    template <class T>
    void declare(const std::string& key, std::string description, T& member,
                 ParameterRange range = {})
    {
        static_assert(std::is_same_v<T, bool> || std::is_integral_v<T> ||
                          std::is_floating_point_v<T> || std::is_same_v<T, std::string>,
                      "parameters are booleans, integers, floats or strings");
        static_assert(std::is_same_v<T, bool> || !std::is_integral_v<T> ||
                          sizeof(T) >= sizeof(short),
                      "character types are no parameters; use std::string or int");
        Entry entry;
        entry.description = std::move(description);
        entry.binding = bind(member);
        entry.range = range;
        entry.defaultValue = read(entry.binding);
        entries_[key] = std::move(entry);
    }

    bool contains(const std::string& key) const { return entries_.count(key) != 0; }
    bool empty() const { return entries_.empty(); }

    /// Sets a declared parameter. An integer is accepted for a float parameter. Throws
    /// simox::Exception "<owner> has no parameter 'k'; it has: ..." for an unknown key and
    /// "<owner> parameter 'k': expected an integer, got float 0.5" for a wrong type or range.
    void set(const std::string& owner, const std::string& key, const OptionValue& value)
    {
        Entry& entry = find(owner, key);
        std::visit([&](auto* member) { assign(owner, key, entry.range, *member, value); },
                   entry.binding);
    }

    OptionValue get(const std::string& owner, const std::string& key) const
    {
        auto found = entries_.find(key);
        if (found == entries_.end())
            throw unknownKey(owner, key);
        return read(found->second.binding);
    }

    /// Every parameter, sorted by name.
    std::vector<ParameterInfo> list() const
    {
        std::vector<ParameterInfo> infos;
        for (const auto& [key, entry] : entries_)
            infos.push_back({key, entry.description, read(entry.binding), entry.defaultValue});
        return infos;
    }

    /// "a, b, c" or "(none)".
    std::string names() const
    {
        std::string text;
        for (const auto& entry : entries_)
            text += (text.empty() ? "" : ", ") + entry.first;
        return text.empty() ? "(none)" : text;
    }

  private:
    using Binding =
        std::variant<bool*, short*, unsigned short*, int*, unsigned*, long*, unsigned long*,
                     long long*, unsigned long long*, float*, double*, std::string*>;

    struct Entry
    {
        std::string description;
        Binding binding;
        ParameterRange range;
        OptionValue defaultValue;
    };

    template <class T> static Binding bind(T& member) { return Binding(&member); }

    static OptionValue read(const Binding& binding)
    {
        return std::visit(
            [](const auto* member) -> OptionValue
            {
                using T = std::remove_const_t<std::remove_pointer_t<decltype(member)>>;
                if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>)
                    return *member;
                else if constexpr (std::is_integral_v<T>)
                    return static_cast<std::int64_t>(*member);
                else
                    return static_cast<double>(*member);
            },
            binding);
    }

    Entry& find(const std::string& owner, const std::string& key)
    {
        auto found = entries_.find(key);
        if (found == entries_.end())
            throw unknownKey(owner, key);
        return found->second;
    }

    simox::Exception unknownKey(const std::string& owner, const std::string& key) const
    {
        return simox::Exception(owner + " has no parameter '" + key + "'; it has: " + names());
    }

    static std::string boundsText(const ParameterRange& range, bool integral)
    {
        auto bound = [integral](double v)
        {
            if (std::isinf(v))
                return std::string(v < 0 ? "-inf" : "inf");
            if (integral)
                return std::to_string(static_cast<long long>(v));
            return optionToString(OptionValue(v));
        };
        return "[" + bound(range.min) + ", " + bound(range.max) + "]";
    }

    static simox::Exception wrongValue(const std::string& owner, const std::string& key,
                                       const std::string& expected, const OptionValue& got)
    {
        return simox::Exception(owner + " parameter '" + key + "': expected " + expected +
                                ", got " + optionTypeName(got) + " " + optionToString(got));
    }

    template <class T>
    static void assign(const std::string& owner, const std::string& key,
                       const ParameterRange& range, T& member, const OptionValue& value)
    {
        const bool bounded = !std::isinf(range.min) || !std::isinf(range.max);
        if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>)
        {
            (void)range;
            (void)bounded;
            if (!std::holds_alternative<T>(value))
                throw wrongValue(owner, key, std::is_same_v<T, bool> ? "a boolean" : "a string",
                                 value);
            member = std::get<T>(value);
        }
        else if constexpr (std::is_integral_v<T>)
        {
            const std::string expected =
                bounded ? "an integer in " + boundsText(range, true) : std::string("an integer");
            if (!std::holds_alternative<std::int64_t>(value))
                throw wrongValue(owner, key, expected, value);
            const std::int64_t v = std::get<std::int64_t>(value);
            bool fits = false;
            if constexpr (std::is_signed_v<T>)
                fits = v >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
                       v <= static_cast<std::int64_t>(std::numeric_limits<T>::max());
            else
                fits = v >= 0 && static_cast<std::uint64_t>(v) <=
                                     static_cast<std::uint64_t>(std::numeric_limits<T>::max());
            if (!fits || static_cast<double>(v) < range.min || static_cast<double>(v) > range.max)
                throw wrongValue(owner, key,
                                 bounded ? expected
                                         : (std::is_signed_v<T>
                                                ? "an integer of at most " +
                                                      std::to_string(8 * sizeof(T)) + " bits"
                                                : std::string("a non-negative integer")),
                                 value);
            member = static_cast<T>(v);
        }
        else
        {
            const std::string expected =
                bounded ? "a float in " + boundsText(range, false) : std::string("a float");
            double v = 0.0;
            if (std::holds_alternative<std::int64_t>(value))
                v = static_cast<double>(std::get<std::int64_t>(value));
            else if (std::holds_alternative<double>(value))
                v = std::get<double>(value);
            else
                throw wrongValue(owner, key, expected, value);
            if (std::isnan(v) || v < range.min || v > range.max)
                throw wrongValue(owner, key, expected, value);
            member = static_cast<T>(v);
        }
    }

    std::map<std::string, Entry> entries_;
};

/// The declared-parameter part of a plugin interface (CRTP: `class CollisionBackend : public
/// plugin::Parameterized<CollisionBackend>`). Messages name the plugin as
/// "<Interface::kPluginKind> '<name()>'". The parameters point into the object, so plugin
/// objects are neither copied nor moved.
template <class Interface> class Parameterized
{
  public:
    using ParamMap = std::map<std::string, OptionValue>;
    using ParamInfo = ParameterInfo;

    Parameterized(const Parameterized&) = delete;
    Parameterized& operator=(const Parameterized&) = delete;

    /// Sets a declared parameter; see ParameterSet::set for the rules and messages.
    void setParam(const std::string& key, const OptionValue& value)
    {
        parameters_.set(owner(), key, value);
    }

    /// Sets several parameters, in key order; the first bad one throws.
    void setParams(const ParamMap& values)
    {
        for (const auto& [key, value] : values)
            setParam(key, value);
    }

    OptionValue param(const std::string& key) const { return parameters_.get(owner(), key); }

    bool hasParam(const std::string& key) const { return parameters_.contains(key); }

    /// Every declared parameter with its current and default value, sorted by name.
    std::vector<ParameterInfo> params() const { return parameters_.list(); }

    /// "ik-solver 'lm'": how messages name this object.
    std::string owner() const
    {
        return std::string(Interface::kPluginKind) + " '" +
               static_cast<const Interface*>(this)->name() + "'";
    }

  protected:
    Parameterized() = default;
    ~Parameterized() = default;

    /// Declares a parameter stored in `member` (bool, an integer type, float, double or
    /// std::string), usually in the constructor. Numeric parameters may have bounds.
    template <class T>
    void declareParam(const std::string& key, std::string description, T& member,
                      ParameterRange range = {})
    {
        parameters_.declare(key, std::move(description), member, range);
    }

  private:
    ParameterSet parameters_;
};

} // namespace simox::plugin
