#pragma once
// Rrt (LaValle 1998; Simox's Saba::Rrt): one tree from the start, grown towards random states and,
// with probability goal_bias, towards the goal.

#include <simox/planning/planner.hpp>

#include <memory>
#include <string>

namespace simox::planning
{

namespace rrt
{
class Tree;
}

/// Goals: a GoalState (grown towards with the bias) or a GoalRegion (every new node tested).
/// Parameters: mode (extend | connect | connect-complete, Simox's eConnect by default),
/// goal_bias (0.1), step_size (1.0, the longest tree edge), seed, max_iterations (0: only the
/// termination condition).
class SIMOX_CORE_EXPORT Rrt final : public Planner
{
  public:
    Rrt();
    ~Rrt() override;
    std::string name() const override { return "rrt"; }

  protected:
    PlannerResult doSolve(const ProblemDefinition& problem, Termination& termination) override;
    void getPlannerData(PlannerData& data) const override;

  private:
    std::string mode_ = "connect";
    double goalBias_ = 0.1;
    double stepSize_ = 1.0;
    std::uint64_t seed_ = 0;
    std::uint64_t maxIterations_ = 0;
    std::unique_ptr<rrt::Tree> tree_;
};

} // namespace simox::planning
