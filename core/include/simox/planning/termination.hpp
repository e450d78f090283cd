#pragma once
// When a planner stops: after a wall-clock time, a number of iterations, or when a callback
// (a GUI's cancel button, another thread's result) says so; whichever comes first.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

namespace simox::planning
{

struct TerminationCondition
{
    /// Wall-clock seconds from the start of solve(); infinity: no time limit.
    double timeLimitSeconds = std::numeric_limits<double>::infinity();
    /// Planner iterations (cycles); 0: no limit.
    std::uint64_t maxIterations = 0;
    /// Polled once per iteration; true stops the planner.
    std::function<bool()> stopRequested;

    static TerminationCondition afterSeconds(double seconds)
    {
        TerminationCondition condition;
        condition.timeLimitSeconds = seconds;
        return condition;
    }
    static TerminationCondition afterIterations(std::uint64_t iterations)
    {
        TerminationCondition condition;
        condition.maxIterations = iterations;
        return condition;
    }

    /// "" when the condition can end a search; otherwise what is wrong (a limit of 0 or NaN, or
    /// no limit at all, which would let a planner without a solution run forever).
    std::string problem() const
    {
        if (std::isnan(timeLimitSeconds) || timeLimitSeconds <= 0.0)
            return "expected a time limit > 0 s, got " + std::to_string(timeLimitSeconds);
        if (std::isinf(timeLimitSeconds) && maxIterations == 0 && !stopRequested)
            return "expected a time limit, an iteration limit or a stop callback; got none";
        return {};
    }
};

/// A TerminationCondition running: started by Planner::solve, polled by the planner.
class Termination
{
  public:
    using Clock = std::chrono::steady_clock;

    explicit Termination(TerminationCondition condition)
        : condition_(std::move(condition)), start_(Clock::now())
    {
        if (std::isfinite(condition_.timeLimitSeconds))
            deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(condition_.timeLimitSeconds));
        else
            deadline_ = Clock::time_point::max();
    }

    /// Call once per iteration with the number of iterations done.
    bool shouldStop(std::uint64_t iterations)
    {
        if (condition_.maxIterations != 0 && iterations >= condition_.maxIterations)
        {
            reason_ = "iteration limit (" + std::to_string(condition_.maxIterations) + ") reached";
            return true;
        }
        if (Clock::now() >= deadline_)
        {
            reason_ = "time limit (" + std::to_string(condition_.timeLimitSeconds) + " s) reached";
            return true;
        }
        if (condition_.stopRequested && condition_.stopRequested())
        {
            reason_ = "stopped on request";
            return true;
        }
        return false;
    }

    /// Why shouldStop() said true.
    const std::string& reason() const { return reason_; }
    double elapsedSeconds() const
    {
        return std::chrono::duration<double>(Clock::now() - start_).count();
    }

  private:
    TerminationCondition condition_;
    Clock::time_point start_;
    Clock::time_point deadline_;
    std::string reason_;
};

} // namespace simox::planning
