#pragma once
// The clock and the statistic every benchmark program reports: nanoseconds by steady_clock, the
// median (the upper middle value for an even count).

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace simox::bench
{

using Clock = std::chrono::steady_clock;

inline double nsSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::nano>(Clock::now() - start).count();
}

/// 0 for no values.
inline double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    std::nth_element(values.begin(),
                     values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    return values[values.size() / 2];
}

} // namespace simox::bench
