#include <simox/planning/planner.hpp>

#include <simox/planning/path.hpp>

#include "bisection_order.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>

namespace simox::planning
{

void Planner::setup(SpaceInformationPtr spaceInformation, const ParamMap& params)
{
    if (!spaceInformation)
        throw Exception("Planner::setup: expected a space information, got null");
    for (const auto& [key, value] : params)
        setParam(key, value);
    si_ = std::move(spaceInformation);
    plugin::guardedCall(kPluginKind, name(), [&] { onSetup(); });
}

void Planner::setup(std::shared_ptr<const StateSpace> space,
                    std::shared_ptr<const StateValidityChecker> checker, const ParamMap& params)
{
    if (!space || !checker)
        throw Exception("Planner::setup: expected a space and a checker, got null");
    setup(std::make_shared<SpaceInformation>(std::move(space), std::move(checker)), params);
}

PlannerResult Planner::solve(const State& start, const State& goal, double timeLimitSeconds)
{
    if (!si_)
        return {{PlannerStatus::Code::NotSetUp, "call setup() first"}, {}, {}};
    if (goal.size() != space().dimension())
        return {{PlannerStatus::Code::InvalidRequest,
                 "expected a goal of " + std::to_string(space().dimension()) + " values, got " +
                     std::to_string(goal.size())},
                {},
                {}};
    return solve(ProblemDefinition::between(space(), start, goal),
                 TerminationCondition::afterSeconds(timeLimitSeconds));
}

PlannerResult Planner::solve(const ProblemDefinition& problem,
                             const TerminationCondition& termination)
{
    const auto began = std::chrono::steady_clock::now();
    PlannerResult result;
    try
    {
        result = checkedSolve(problem, termination);
    }
    catch (const std::exception& e)
    {
        // guardedCall already names the plugin for foreign exceptions; the planner's own
        // simox::Exceptions (a bad mode, ...) get its name here.
        std::string message = e.what();
        if (message.rfind("planner", 0) != 0)
            message = "planner '" + name() + "': " + message;
        result = {{PlannerStatus::Code::Error, message}, {}, {}};
    }
    catch (...)
    {
        result = {{PlannerStatus::Code::Error, "planner '" + name() + "': unknown exception"},
                  {},
                  {}};
    }
    result.stats.statesChecked = counter_.states;
    result.stats.timeMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
            .count();
    return result;
}

PlannerResult Planner::checkedSolve(const ProblemDefinition& problem,
                                    const TerminationCondition& termination)
{
    using Code = PlannerStatus::Code;
    counter_ = {};
    verified_.clear();
    if (!si_)
        return {{Code::NotSetUp, "call setup() first"}, {}, {}};
    if (!problem.goal)
        return {{Code::InvalidRequest, "expected a goal, got none"}, {}, {}};
    if (const std::string problemText = termination.problem(); !problemText.empty())
        return {{Code::InvalidRequest, problemText}, {}, {}};
    if (problem.start.size() != space().dimension())
        return {{Code::InvalidRequest, "expected a start of " +
                                           std::to_string(space().dimension()) +
                                           " values, got " + std::to_string(problem.start.size())},
                {},
                {}};
    if (!space().satisfiesBounds(problem.start))
        return {{Code::InvalidStart, "the start is out of bounds"}, {}, {}};
    if (!isValid(problem.start))
        return {{Code::InvalidStart, "the start is invalid (in collision or violating a constraint)"},
                {},
                {}};
    if (const auto* goalState = dynamic_cast<const GoalState*>(problem.goal.get()))
    {
        if (goalState->state().size() != space().dimension())
            return {{Code::InvalidRequest, "expected a goal of " +
                                               std::to_string(space().dimension()) +
                                               " values, got " +
                                               std::to_string(goalState->state().size())},
                    {},
                    {}};
        if (!space().satisfiesBounds(goalState->state()))
            return {{Code::InvalidGoal, "the goal is out of bounds"}, {}, {}};
        if (!isValid(goalState->state()))
            return {{Code::InvalidGoal,
                     "the goal is invalid (in collision or violating a constraint)"},
                    {},
                    {}};
    }
    if (auto* sampler = dynamic_cast<GoalSampler*>(problem.goal.get()))
        sampler->reset();

    Termination running(termination);
    PlannerResult result =
        plugin::guardedCall(kPluginKind, name(), [&] { return doSolve(problem, running); });
    if (!result.status.solved())
    {
        result.path.clear();
        return result;
    }
    if (const std::string failure = verifyPath(problem, result.path); !failure.empty())
        return {{Code::Error, "planner '" + name() + "' returned a path that fails the re-check (" +
                                  failure + "): a bug in the planner"},
                {},
                result.stats};
    return result;
}

namespace
{

/// Whether segment `from` -> `to` passes at `step`: the states firstInvalidSegment() checks on
/// it (k / steps of the way for k = 1 .. steps, and k = 0 too when `withStart`), in its order
/// (the ends, then coarse to fine).
bool segmentValid(const SpaceInformation& si, const State& from, const State& to, double step,
                  bool withStart, CheckCounter* counter, State& between)
{
    const double length = si.space().distance(from, to);
    const long steps = std::max(1L, static_cast<long>(std::ceil(length / step - 1e-9)));
    auto valid = [&](long k)
    {
        si.space().interpolate(from, to, static_cast<double>(k) / static_cast<double>(steps),
                               between);
        return si.isValid(between, counter);
    };
    return (!withStart || valid(0)) && valid(steps) && detail::visitInBisectionOrder(steps, valid);
}

} // namespace

bool Planner::segmentVerified(const State& from, const State& to) const
{
    for (std::size_t i = 0; i + 1 < verified_.size(); i += 2)
        if (verified_[i] == from && verified_[i + 1] == to)
            return true;
    return false;
}

std::optional<std::size_t> Planner::firstFailingSegment(const std::vector<State>& path)
{
    const double step = recheckResolution();
    if (path.size() == 1)
        return si_->isValid(path.front(), &counter_) ? std::nullopt
                                                      : std::optional<std::size_t>(0);
    // A segment passed earlier in this solve (the same states, checked here) is not walked
    // again: planners that search on after a failing edge re-check only what is new.
    State between;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        if (segmentVerified(path[i], path[i + 1]))
            continue;
        if (!segmentValid(*si_, path[i], path[i + 1], step, i == 0, &counter_, between))
            return i;
        verified_.push_back(path[i]);
        verified_.push_back(path[i + 1]);
    }
    return std::nullopt;
}

std::string Planner::verifyPath(const ProblemDefinition& problem,
                                const std::vector<State>& path) const
{
    if (path.empty())
        return "the path is empty";
    if (space().distance(path.front(), problem.start) > 1e-9)
        return "it does not begin at the start";
    for (std::size_t i = 0; i < path.size(); ++i)
        if (path[i].size() != space().dimension() || !space().satisfiesBounds(path[i]))
            return "state " + std::to_string(i) + " is out of bounds";
    bool checkedAlready = path.size() >= 2;
    for (std::size_t i = 0; checkedAlready && i + 1 < path.size(); ++i)
        checkedAlready = segmentVerified(path[i], path[i + 1]);
    if (const auto segment = checkedAlready ? std::nullopt
                                            : planning::firstInvalidSegment(*si_, path,
                                                                            recheckResolution()))
        return "an invalid state on segment " + std::to_string(*segment) + " of " +
               std::to_string(path.size() - 1);
    if (!problem.goal->isSatisfied(path.back()))
        return "it does not reach the goal";
    return {};
}

} // namespace simox::planning
