#pragma once

#include <simox/core/exception.hpp>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <simox/planning/planner_status.hpp>
#include <simox/planning/state_space.hpp>
#include <simox/planning/state_validity_checker.hpp>
#include <simox/core/guarded_call.hpp>
#include <simox/plugin/option_value.hpp>
#include <simox/plugin/parameters.hpp>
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
class Planner : public plugin::Parameterized<Planner>
{
  public:
    static constexpr const char* kPluginKind = "planner";

    Planner() = default;
    virtual ~Planner() = default;

    virtual std::string name() const = 0;

    /// Binds the planner to a problem's space and checker and applies `params`. Throws a
    /// simox::Exception for an unknown parameter or a value of the wrong type.
    void setup(std::shared_ptr<const StateSpace> space,
               std::shared_ptr<const StateValidityChecker> checker, const ParamMap& params = {})
    {
        if (!space || !checker)
            throw simox::Exception(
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

    // setParam / setParams / param / params / declareParam: plugin::Parameterized.

  protected:
    /// Called at the end of setup(), e.g. to size buffers. space() and checker() are set.
    virtual void onSetup() {}

    /// The planner itself. start and goal are valid and inside the bounds.
    virtual PlannerResult doSolve(const State& start, const State& goal,
                                  double timeLimitSeconds) = 0;

    const StateSpace& space() const { return *space_; }
    const StateValidityChecker& checker() const { return *checker_; }

  private:
    std::shared_ptr<const StateSpace> space_;
    std::shared_ptr<const StateValidityChecker> checker_;
};

} // namespace simox::planning
