#pragma once

#include <string>

namespace simox::planning
{

/// How a solve() ended. Planners report failure with a status, never with an exception.
struct PlannerStatus
{
    enum class Code
    {
        ExactSolution,       ///< the path reaches the goal
        ApproximateSolution, ///< the path ends near the goal (planner-specific tolerance)
        Timeout,             ///< no solution within the time limit
        InvalidStart,        ///< the start is out of bounds or invalid
        InvalidGoal,         ///< the goal is out of bounds or invalid
        NotSetUp,            ///< solve() before setup()
        InvalidRequest,      ///< a malformed request (state size, no goal, no way to stop)
        Error,               ///< the planner failed; see message
    };

    Code code = Code::NotSetUp;
    std::string message;

    bool solved() const { return code == Code::ExactSolution || code == Code::ApproximateSolution; }

    static const char* codeName(Code code)
    {
        switch (code)
        {
        case Code::ExactSolution:
            return "exact solution";
        case Code::ApproximateSolution:
            return "approximate solution";
        case Code::Timeout:
            return "timeout";
        case Code::InvalidStart:
            return "invalid start";
        case Code::InvalidGoal:
            return "invalid goal";
        case Code::NotSetUp:
            return "not set up";
        case Code::InvalidRequest:
            return "invalid request";
        case Code::Error:
            return "error";
        }
        return "unknown";
    }

    std::string toString() const
    {
        return message.empty() ? codeName(code) : std::string(codeName(code)) + ": " + message;
    }
};

} // namespace simox::planning
