#pragma once
// The planners' validity question for a robot: a state is valid when its joint values lie within
// the limits and the robot, set to them, collides with nothing in the collision world.

#include <simox/collision/collision_world.hpp>
#include <simox/core/export.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/planning/state_validity_checker.hpp>

#include <cstdint>
#include <vector>

namespace simox::planning
{

/// States are the values of `joints` (in that order); every other joint and the base keep the
/// values of `reference`. Thread-safe: each thread works on its own copy of the reference.
class SIMOX_CORE_EXPORT RobotStateValidityChecker final : public StateValidityChecker
{
  public:
    /// `pairs` (empty: every checked pair of the world) says what must not collide, e.g. only
    /// the robot against the scene. Throws simox::Exception for a world without a robot, a joint
    /// index that is not a joint, or a reference of another robot.
    RobotStateValidityChecker(collision::CollisionWorldPtr world,
                              std::vector<model::NodeIndex> joints, model::RobotData reference,
                              collision::PairSet pairs = {});

    bool isValid(const State& state) const override;

    /// Within the limits (limitless joints always are). Throws for a state of the wrong size.
    bool withinLimits(const State& state) const;

    /// The reference with `state` applied, poses updated (for pictures and tests).
    model::RobotData dataAt(const State& state) const;

    const collision::CollisionWorld& world() const { return *world_; }
    const std::vector<model::NodeIndex>& joints() const { return joints_; }
    /// The pairs checked; null: every checked pair of the world.
    const collision::PairSet* pairSet() const { return allPairs_ ? nullptr : &pairs_; }

  private:
    void checkSize(const State& state) const;
    void apply(const State& state, model::RobotData& data) const;

    collision::CollisionWorldPtr world_;
    std::vector<model::NodeIndex> joints_;
    model::RobotData reference_;
    collision::PairSet pairs_;
    bool allPairs_ = true;
    /// Tells this checker's per-thread copy from another checker's.
    std::uint64_t id_ = 0;
};

} // namespace simox::planning
