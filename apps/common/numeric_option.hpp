#pragma once
// One reader for every numeric command-line option, so that each is type- and range-checked and
// refused in the same words everywhere:
//
//     --restarts: expected an integer >= 0, got 2.5
//     --pos-tol: expected a number > 0, got -1
//     --threads: expected an integer in [1, 1024], got 99999999999999999999 (out of range)
//
//     int restarts = parseIntegerOption<int>("--restarts", text, 0);
//     double tolerance = parseNumberOption("--pos-tol", text, NumberRange::positive());
//
// The whole text must be the number (no "10abc", no leading '+' or spaces); numbers are read in
// the C locale (std::from_chars), never NaN or infinity; integers take no fraction or exponent.

#include "command_line.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

namespace simox::tool
{

/// Bounds of a number option; each bound closed (>=, <=) unless marked exclusive (>, <).
struct NumberRange
{
    double min = -std::numeric_limits<double>::infinity();
    double max = std::numeric_limits<double>::infinity();
    bool minExclusive = false;
    bool maxExclusive = false;

    static NumberRange any() { return {}; }
    /// >= 0
    static NumberRange nonNegative() { return {0.0}; }
    /// > 0
    static NumberRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
    static NumberRange atLeast(double min) { return {min}; }
    /// [min, max]
    static NumberRange between(double min, double max) { return {min, max}; }

    /// "a number", "a number > 0", "a number in [0, 1]", ...
    std::string describe() const;
};

/// A finite number within `range`; UsageError "OPTION: expected a number ..., got TEXT".
double parseNumberOption(const std::string& option, const std::string& text,
                         const NumberRange& range = {});

/// An integer in [min, max]; UsageError "OPTION: expected an integer in [MIN, MAX], got TEXT".
/// `maxIsTypeLimit`: max is only the limit of the type the value is stored in, so the message
/// reads "expected an integer >= MIN, got TEXT" and adds "(too large: at most MAX)" when needed.
std::int64_t parseIntegerOptionIn(const std::string& option, const std::string& text,
                                  std::int64_t min, std::int64_t max, bool maxIsTypeLimit = false);

/// parseIntegerOptionIn() for the type the option is stored in: its limits bound the range,
/// so a value too large for the type is refused instead of wrapping.
template <class Int>
Int parseIntegerOption(const std::string& option, const std::string& text,
                       Int min = std::numeric_limits<Int>::lowest(),
                       Int max = std::numeric_limits<Int>::max())
{
    static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>, "an integer type");
    constexpr std::int64_t top = std::numeric_limits<std::int64_t>::max();
    std::int64_t high = top;
    if constexpr (std::is_unsigned_v<Int>)
        high = static_cast<std::uint64_t>(max) > static_cast<std::uint64_t>(top)
                   ? top
                   : static_cast<std::int64_t>(max);
    else
        high = static_cast<std::int64_t>(max);
    return static_cast<Int>(parseIntegerOptionIn(option, text, static_cast<std::int64_t>(min),
                                                 high, max == std::numeric_limits<Int>::max()));
}

} // namespace simox::tool
