#pragma once
// One planning query: where to start and what to reach.

#include <simox/planning/goal.hpp>
#include <simox/planning/state_space.hpp>

#include <memory>
#include <utility>

namespace simox::planning
{

struct ProblemDefinition
{
    State start;
    /// A GoalState, a GoalRegion or a GoalSampler. A sampler keeps per-solve state, so a
    /// problem with one is solved by one planner at a time.
    std::shared_ptr<Goal> goal;

    ProblemDefinition() = default;
    ProblemDefinition(State startState, std::shared_ptr<Goal> goalOfProblem)
        : start(std::move(startState)), goal(std::move(goalOfProblem))
    {
    }

    /// From start to one goal state.
    static ProblemDefinition between(const StateSpace& space, State startState, State goalState)
    {
        return {std::move(startState), std::make_shared<GoalState>(space, std::move(goalState))};
    }
};

} // namespace simox::planning
