#pragma once
// What a planner must reach: one state, a region (any state near enough by a distance
// function), or states a sampler produces during the search (IK-RRT and GraspRRT sample goal
// configurations by IK from grasps).

#include <simox/core/exception.hpp>
#include <simox/planning/state_space.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace simox::planning
{

class Goal
{
  public:
    virtual ~Goal() = default;
    /// How far `state` is from the goal (0 inside it), in the space's metric or the region's own.
    virtual double distanceTo(const State& state) const = 0;
    /// Whether a path ending at `state` reaches the goal.
    virtual bool isSatisfied(const State& state) const = 0;
};

/// One goal state; reached within `tolerance` in the space's metric.
class GoalState final : public Goal
{
  public:
    GoalState(const StateSpace& space, State state, double tolerance = 1e-9)
        : space_(space), state_(std::move(state)), tolerance_(tolerance)
    {
        space_.checkSize(state_, "GoalState");
    }
    const State& state() const { return state_; }
    double distanceTo(const State& state) const override { return space_.distance(state, state_); }
    bool isSatisfied(const State& state) const override { return distanceTo(state) <= tolerance_; }

  private:
    const StateSpace& space_;
    State state_;
    double tolerance_;
};

/// Every state whose `distance` is at most `threshold`, e.g. a TCP within 5 mm of a point.
class GoalRegion final : public Goal
{
  public:
    GoalRegion(std::function<double(const State&)> distance, double threshold)
        : distance_(std::move(distance)), threshold_(threshold)
    {
        if (!distance_ || !(threshold_ >= 0.0))
            throw Exception("GoalRegion: expected a distance function and a threshold >= 0");
    }
    double distanceTo(const State& state) const override { return distance_(state); }
    bool isSatisfied(const State& state) const override { return distance_(state) <= threshold_; }

  private:
    std::function<double(const State&)> distance_;
    double threshold_;
};

/// Goal states produced on demand. A sampler may run out (IK-RRT uses each grasp once); it is
/// used by one solve at a time (reset() at its start), so it may keep state.
class GoalSampler : public Goal
{
  public:
    /// Forgets what earlier solves sampled.
    virtual void reset() { sampled_.clear(); }
    /// A new valid goal state, or nothing (this attempt failed; see canSample()).
    std::optional<State> sampleGoal(Rng& rng)
    {
        std::optional<State> goal = doSampleGoal(rng);
        if (goal)
            sampled_.push_back(*goal);
        return goal;
    }
    /// False once no further goal can come.
    virtual bool canSample() const = 0;
    /// Every goal sampled since reset().
    const std::vector<State>& sampledGoals() const { return sampled_; }

    double distanceTo(const State& state) const override
    {
        double best = std::numeric_limits<double>::infinity();
        for (const State& goal : sampled_)
            best = std::min(best, (goal - state).norm());
        return best;
    }
    /// The path must end at one of the sampled goals; samplers with a task test (a TCP pose)
    /// override this.
    bool isSatisfied(const State& state) const override { return distanceTo(state) <= 1e-9; }

  protected:
    virtual std::optional<State> doSampleGoal(Rng& rng) = 0;

  private:
    std::vector<State> sampled_;
};

/// A sampler from a function, for tests and small tools; `maxSamples` 0: unlimited.
class FunctionGoalSampler final : public GoalSampler
{
  public:
    FunctionGoalSampler(std::function<std::optional<State>(Rng&)> sample,
                        std::size_t maxSamples = 0)
        : sample_(std::move(sample)), maxSamples_(maxSamples)
    {
    }
    void reset() override
    {
        GoalSampler::reset();
        attempts_ = 0;
    }
    bool canSample() const override { return maxSamples_ == 0 || attempts_ < maxSamples_; }

  protected:
    std::optional<State> doSampleGoal(Rng& rng) override
    {
        ++attempts_;
        return sample_(rng);
    }

  private:
    std::function<std::optional<State>(Rng&)> sample_;
    std::size_t maxSamples_;
    std::size_t attempts_ = 0;
};

} // namespace simox::planning
