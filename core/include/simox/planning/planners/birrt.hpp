#pragma once
// BiRrt (Kuffner and LaValle 2000; Simox's Saba::BiRrt) and IK-RRT (Vahrenkamp et al. 2009;
// Saba::GraspIkRrt): a tree from the start and a tree from the goal(s), grown towards random valid
// states and towards each other until they meet.

#include <simox/planning/planner.hpp>

#include <memory>
#include <string>

namespace simox::planning
{

namespace rrt
{
class Tree;
}

/// Goals: a GoalState (the goal tree's root) or a GoalSampler (goal roots sampled during the
/// search, as IK-RRT). Parameters: mode_a, mode_b (how the tree grown towards a random state
/// and the other tree grow: extend | connect | connect-complete, both connect by default),
/// step_size (1.0, the longest tree edge), goal_probability (0.1: the chance per iteration of
/// sampling a new goal root, with a GoalSampler), lazy_factor (4: the trees check motions this
/// many resolutions apart, the final re-check completes a joining path; 1: Simox's checks),
/// seed, max_iterations (0: only the termination condition).
class SIMOX_CORE_EXPORT BiRrt : public Planner
{
  public:
    BiRrt();
    ~BiRrt() override;
    std::string name() const override { return "birrt"; }

  protected:
    /// For IkRrt: a planner of another name that refuses goals other than samplers.
    BiRrt(bool requireSampler);

    PlannerResult doSolve(const ProblemDefinition& problem, Termination& termination) override;
    void getPlannerData(PlannerData& data) const override;

  private:
    void declareParams();

    bool requireSampler_ = false;
    std::string modeA_ = "connect";
    std::string modeB_ = "connect";
    double stepSize_ = 1.0;
    double goalProbability_ = 0.1;
    /// Lazy by default: on the Panda shelf 4 checks about half the states of 1 (Simox's) with
    /// the same 50/50 solved (docs/planning.md).
    double lazyFactor_ = 4.0;
    std::uint64_t seed_ = 0;
    std::uint64_t maxIterations_ = 0;
    std::unique_ptr<rrt::Tree> startTree_;
    std::unique_ptr<rrt::Tree> goalTree_;
};

/// IK-RRT: a BiRrt whose goal tree is rooted at sampled goals (e.g. IkGoalSampler: IK solutions
/// of a grasp set). Only GoalSampler goals.
class SIMOX_CORE_EXPORT IkRrt final : public BiRrt
{
  public:
    IkRrt() : BiRrt(true) {}
    std::string name() const override { return "ik-rrt"; }
};

} // namespace simox::planning
