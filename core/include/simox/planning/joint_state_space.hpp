#pragma once
// The state space of a robot's joints (Simox's CSpace over a RobotNodeSet): one dimension per
// joint, bounds from the limits, limitless revolute joints wrapping.

#include <simox/core/export.hpp>
#include <simox/model/robot_model.hpp>
#include <simox/planning/state_space.hpp>

#include <memory>
#include <vector>

namespace simox::planning
{

/// One dimension per node of `joints` (in that order), named after the node: [lo, hi] from its
/// limits; a limitless revolute joint wraps over [-pi, pi). `weights` (empty: all 1) scale the
/// metric. Throws simox::Exception for a node that is not a joint or a weights size mismatch.
SIMOX_CORE_EXPORT std::shared_ptr<const StateSpace>
jointStateSpace(const model::RobotModel& model, const std::vector<model::NodeIndex>& joints,
                const std::vector<double>& weights = {});

} // namespace simox::planning
