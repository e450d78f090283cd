#include "numeric_option.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

namespace simox::tool
{

namespace
{

std::string formatNumber(double value)
{
    // The shortest form that reads back the same value, fixed or scientific, whichever is shorter
    // (1000 stays "1000", not %g's "1e+03"): the rule of the XML readers' messages.
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
}

std::string describeIntegerRange(std::int64_t min, std::int64_t max)
{
    const bool low = min != std::numeric_limits<std::int64_t>::lowest();
    const bool high = max != std::numeric_limits<std::int64_t>::max();
    if (low && high)
        return "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    if (low)
        return "an integer >= " + std::to_string(min);
    if (high)
        return "an integer <= " + std::to_string(max);
    return "an integer";
}

/// The text as shown in a message: empty text and long garbage made visible.
std::string shown(const std::string& text)
{
    if (text.empty())
        return "''";
    if (text.size() > 40)
        return "'" + text.substr(0, 40) + "...'";
    for (const char c : text)
        if (c == ' ' || c == '\t' || static_cast<unsigned char>(c) < 0x20)
            return "'" + text + "'";
    return text;
}

} // namespace

std::string NumberRange::describe() const
{
    const bool low = std::isfinite(min);
    const bool high = std::isfinite(max);
    if (low && high)
        return std::string("a number in ") + (minExclusive ? "(" : "[") + formatNumber(min) +
               ", " + formatNumber(max) + (maxExclusive ? ")" : "]");
    if (low)
        return std::string("a number ") + (minExclusive ? "> " : ">= ") + formatNumber(min);
    if (high)
        return std::string("a number ") + (maxExclusive ? "< " : "<= ") + formatNumber(max);
    return "a number";
}

double parseNumberOption(const std::string& option, const std::string& text,
                         const NumberRange& range)
{
    const std::string expected = option + ": expected " + range.describe() + ", got ";
    double value = 0.0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (text.empty() || stop != end || (error != std::errc() && error != std::errc::result_out_of_range))
        throw UsageError(expected + shown(text));
    if (error == std::errc::result_out_of_range)
    {
        // Told apart in a wider type: overflow (1e400) or underflow (1e-400).
        long double wide = 0.0L;
        const auto widened = std::from_chars(begin, end, wide);
        const bool tiny = widened.ec == std::errc() && std::fabs(wide) < 1.0L;
        throw UsageError(expected + shown(text) +
                         (tiny ? " (too close to 0 for a double)"
                               : " (out of range: a double ends at about 1.8e308)"));
    }
    if (!std::isfinite(value))
        throw UsageError(expected + shown(text) + " (not a finite number)");
    const bool belowMin = range.minExclusive ? !(value > range.min) : !(value >= range.min);
    const bool aboveMax = range.maxExclusive ? !(value < range.max) : !(value <= range.max);
    if (belowMin || aboveMax)
        throw UsageError(expected + shown(text));
    return value;
}

std::int64_t parseIntegerOptionIn(const std::string& option, const std::string& text,
                                  std::int64_t min, std::int64_t max, bool maxIsTypeLimit)
{
    const std::string expected =
        option + ": expected " +
        describeIntegerRange(min, maxIsTypeLimit ? std::numeric_limits<std::int64_t>::max() : max) +
        ", got ";
    const std::string tooLarge = maxIsTypeLimit ? " (too large: at most " + std::to_string(max) + ")" : "";
    std::int64_t value = 0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    const auto [stop, error] = std::from_chars(begin, end, value);
    if (!text.empty() && error == std::errc::result_out_of_range && stop == end)
        throw UsageError(expected + shown(text) +
                         (text[0] == '-' || tooLarge.empty() ? std::string(" (out of range)") : tooLarge));
    if (text.empty() || error != std::errc() || stop != end)
        throw UsageError(expected + shown(text));
    if (value < min)
        throw UsageError(expected + shown(text));
    if (value > max)
        throw UsageError(expected + shown(text) + tooLarge);
    return value;
}

} // namespace simox::tool
