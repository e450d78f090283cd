#pragma once

#include <VirtualRobot/VirtualRobotException.h>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <simox/planning/planner_status.hpp>
#include <simox/planning/state_space.hpp>
#include <simox/planning/state_validity_checker.hpp>
#include <simox/plugin/guarded_call.hpp>
#include <simox/plugin/option_value.hpp>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace simox::planning
{

struct PlannerResult
{
    PlannerStatus status;
    /// From start to goal (or to the state nearest the goal for an approximate solution);
    /// empty without a solution. Consecutive states are connected by straight segments.
    std::vector<State> path;
};

/// Plugin kind "planner": a single-query motion planner over a StateSpace, robot-agnostic.
///
/// Use: setup(space, checker, params), then solve(start, goal, timeLimit) as often as needed.
/// Planners declare their parameters by name (declareParam, as in OMPL) so that configs,
/// GUIs and `simox config` can set and list them. One planner object serves one thread.
class Planner
{
  public:
    static constexpr const char* kPluginKind = "planner";

    using ParamMap = std::map<std::string, plugin::OptionValue>;

    struct ParamInfo
    {
        std::string name;
        std::string description;
        plugin::OptionValue value;
    };

    Planner() = default;
    Planner(const Planner&) = delete; // declared parameters refer to this object's members
    Planner& operator=(const Planner&) = delete;
    virtual ~Planner() = default;

    virtual std::string name() const = 0;

    /// Binds the planner to a problem's space and checker and applies `params`. Throws a
    /// VirtualRobotException for an unknown parameter or a value of the wrong type.
    void setup(std::shared_ptr<const StateSpace> space,
               std::shared_ptr<const StateValidityChecker> checker, const ParamMap& params = {})
    {
        if (!space || !checker)
            throw VirtualRobot::VirtualRobotException(
                "Planner::setup: expected a space and a checker, got null");
        for (const auto& [key, value] : params)
            setParam(key, value);
        space_ = std::move(space);
        checker_ = std::move(checker);
        plugin::guardedCall(kPluginKind, name(), [&] { onSetup(); });
    }

    /// Plans from `start` to `goal` within `timeLimitSeconds` of wall-clock time. Reports
    /// every failure, including exceptions inside the planner, in the status.
    PlannerResult solve(const State& start, const State& goal, double timeLimitSeconds)
    {
        PlannerResult failure;
        if (!space_)
        {
            failure.status = {PlannerStatus::Code::NotSetUp, "call setup() first"};
            return failure;
        }
        if (!space_->satisfiesBounds(start) || !checker_->isValid(start))
        {
            failure.status = {PlannerStatus::Code::InvalidStart,
                              "the start is out of bounds or invalid"};
            return failure;
        }
        if (!space_->satisfiesBounds(goal) || !checker_->isValid(goal))
        {
            failure.status = {PlannerStatus::Code::InvalidGoal,
                              "the goal is out of bounds or invalid"};
            return failure;
        }
        try
        {
            return doSolve(start, goal, timeLimitSeconds);
        }
        catch (const std::exception& e)
        {
            failure.status = {PlannerStatus::Code::Error, e.what()};
        }
        catch (...)
        {
            failure.status = {PlannerStatus::Code::Error, "unknown exception"};
        }
        return failure;
    }

    /// Sets a declared parameter. An integer is accepted for a float parameter.
    void setParam(const std::string& key, const plugin::OptionValue& value)
    {
        auto found = params_.find(key);
        if (found == params_.end())
            throw VirtualRobot::VirtualRobotException(
                "planner '" + name() + "' has no parameter '" + key + "'; it has: " + paramNames());
        found->second.set(value);
    }

    plugin::OptionValue param(const std::string& key) const
    {
        auto found = params_.find(key);
        if (found == params_.end())
            throw VirtualRobot::VirtualRobotException(
                "planner '" + name() + "' has no parameter '" + key + "'; it has: " + paramNames());
        return found->second.get();
    }

    std::vector<ParamInfo> params() const
    {
        std::vector<ParamInfo> infos;
        for (const auto& [key, param] : params_)
            infos.push_back({key, param.description, param.get()});
        return infos;
    }

  protected:
    /// Declares a parameter stored in `member` (bool, an integer type, double or std::string).
    template <class T> void declareParam(const std::string& key, std::string description, T& member)
    {
        static_assert(std::is_same_v<T, bool> || std::is_integral_v<T> ||
                          std::is_floating_point_v<T> || std::is_same_v<T, std::string>,
                      "parameters are booleans, integers, floats or strings");
        Param param;
        param.description = std::move(description);
        param.get = [&member]() -> plugin::OptionValue
        {
            if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>)
                return member;
            else if constexpr (std::is_integral_v<T>)
                return static_cast<std::int64_t>(member);
            else
                return static_cast<double>(member);
        };
        param.set = [this, key, &member](const plugin::OptionValue& value)
        {
            if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string>)
            {
                if (!std::holds_alternative<T>(value))
                    throw wrongType(key, std::is_same_v<T, bool> ? "a boolean" : "a string", value);
                member = std::get<T>(value);
            }
            else if constexpr (std::is_integral_v<T>)
            {
                if (!std::holds_alternative<std::int64_t>(value))
                    throw wrongType(key, "an integer", value);
                member = static_cast<T>(std::get<std::int64_t>(value));
            }
            else
            {
                if (std::holds_alternative<std::int64_t>(value))
                    member = static_cast<T>(std::get<std::int64_t>(value));
                else if (std::holds_alternative<double>(value))
                    member = static_cast<T>(std::get<double>(value));
                else
                    throw wrongType(key, "a float", value);
            }
        };
        params_[key] = std::move(param);
    }

    /// Called at the end of setup(), e.g. to size buffers. space() and checker() are set.
    virtual void onSetup() {}

    /// The planner itself. start and goal are valid and inside the bounds.
    virtual PlannerResult doSolve(const State& start, const State& goal,
                                  double timeLimitSeconds) = 0;

    const StateSpace& space() const { return *space_; }
    const StateValidityChecker& checker() const { return *checker_; }

  private:
    struct Param
    {
        std::string description;
        std::function<plugin::OptionValue()> get;
        std::function<void(const plugin::OptionValue&)> set;
    };

    VirtualRobot::VirtualRobotException wrongType(const std::string& key, const char* expected,
                                                  const plugin::OptionValue& got) const
    {
        return VirtualRobot::VirtualRobotException(
            "planner '" + name() + "' parameter '" + key + "': expected " + expected + ", got " +
            plugin::optionTypeName(got) + " " + plugin::optionToString(got));
    }

    std::string paramNames() const
    {
        std::string names;
        for (const auto& entry : params_)
            names += (names.empty() ? "" : ", ") + entry.first;
        return names.empty() ? "(none)" : names;
    }

    std::shared_ptr<const StateSpace> space_;
    std::shared_ptr<const StateValidityChecker> checker_;
    std::map<std::string, Param> params_;
};

} // namespace simox::planning
