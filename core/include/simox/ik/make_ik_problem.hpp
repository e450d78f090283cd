#pragma once
// The IkProblem of a robot's chain, built from the engine's (model, data, nodes, target): what
// the simox ik command, the benchmarks and the solvers' tests all need.

#include <simox/core/export.hpp>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/model/node_set_spec.hpp>

#include <vector>

namespace simox::ik
{

/// The problem of moving `nodes` (the q order) so that `tcp` reaches `target` (a global pose,
/// mm): dof and limits from the joints (0, 0 for fixed nodes), the engine view (model, data,
/// jointNodes, tcp) and the seed from the nodes' current values in `data`. Tolerances, budgets
/// and restarts keep IkProblem's defaults. The problem points at `model` and `data`: they must
/// outlive it. Throws simox::Exception for a node or tcp index out of range.
SIMOX_CORE_EXPORT IkProblem makeIkProblem(const model::RobotModel& model,
                                          const model::RobotData& data,
                                          const std::vector<model::NodeIndex>& nodes,
                                          model::NodeIndex tcp, const Pose& target);

/// The same for a node set: its nodes and its TCP (which it must have).
SIMOX_CORE_EXPORT IkProblem makeIkProblem(const model::RobotModel& model,
                                          const model::RobotData& data,
                                          const model::NodeSetSpec& set, const Pose& target);

} // namespace simox::ik
