#pragma once
// Goal configurations by inverse kinematics (the goal side of IK-RRT): poses the TCP should
// reach (e.g. an object's grasps, placed in the world), each solved by any ik-solver plugin.

#include <simox/core/export.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/planning/goal.hpp>
#include <simox/planning/state_validity_checker.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::planning
{

struct IkGoalTarget
{
    std::string name; ///< e.g. the grasp's name
    Pose tcpPose;     ///< the global TCP pose to reach (mm)
};

struct IkGoalSamplerOptions
{
    double positionTolerance = 1.0;     ///< mm
    double orientationTolerance = 0.01; ///< rad
    /// Restarts per IK solve (Simox's GenericIK: maxLoops = 1, one attempt).
    int restarts = 0;
    /// A target is dropped after this many failed solves (Simox kept it for ever).
    int attemptsPerTarget = 10;
};

/// Picks a random target not used yet, solves IK from a random seed within the limits and
/// returns the solution if the checker accepts it; a solved target is not used again. States are
/// the values of `joints` (the planning node set) in order; the other joints and the base keep
/// `reference`'s values. One solve at a time (a GoalSampler keeps state).
class SIMOX_CORE_EXPORT IkGoalSampler final : public GoalSampler
{
  public:
    /// Throws simox::Exception for a null solver or checker, no targets, or a node or tcp index
    /// out of range.
    IkGoalSampler(std::shared_ptr<const ik::IkSolverPlugin> solver,
                  std::shared_ptr<const model::RobotModel> model, model::RobotData reference,
                  std::vector<model::NodeIndex> joints, model::NodeIndex tcp,
                  std::vector<IkGoalTarget> targets,
                  std::shared_ptr<const StateValidityChecker> checker,
                  IkGoalSamplerOptions options = {});

    void reset() override;
    bool canSample() const override { return !remaining_.empty(); }
    /// The TCP at `state` reaches one of the targets within twice the tolerances.
    bool isSatisfied(const State& state) const override;
    double distanceTo(const State& state) const override;

    /// The target of each sampled goal (sampledGoals() order).
    const std::vector<std::size_t>& sampledTargets() const { return sampledTargets_; }
    const std::vector<IkGoalTarget>& targets() const { return targets_; }

  protected:
    std::optional<State> doSampleGoal(Rng& rng) override;

  private:
    Pose tcpPoseAt(const State& state) const;

    std::shared_ptr<const ik::IkSolverPlugin> solver_;
    std::shared_ptr<const model::RobotModel> model_;
    model::RobotData reference_;
    std::vector<model::NodeIndex> joints_;
    model::NodeIndex tcp_;
    std::vector<IkGoalTarget> targets_;
    std::shared_ptr<const StateValidityChecker> checker_;
    IkGoalSamplerOptions options_;
    std::vector<std::size_t> remaining_;
    std::vector<int> failures_;
    std::vector<std::size_t> sampledTargets_;
};

} // namespace simox::planning
