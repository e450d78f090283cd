#pragma once
// The one rule for which pairs of a robot's links are never checked against each other: used by
// the collision world's matrix and by the facade's set queries alike.

#include <simox/collision/allowed_collision_matrix.hpp>
#include <simox/core/export.hpp>
#include <simox/model/robot_model.hpp>

namespace simox::collision
{

/// Which of the model's reasons apply.
struct LinkPairRules
{
    /// A link against its parent link: the nearest ancestor with collision geometry, so that a
    /// chain of frames without geometry in between still counts as one joint (as Simox does).
    bool ignoreAdjacentLinks = true;
    /// The pairs the model file lists in <Physics><IgnoreCollision>.
    bool ignoreFilePairs = true;
    /// Links that no joint moves relative to each other: their verdict never changes.
    bool ignoreRigidPairs = true;
};

/// Why the collision geometry of nodes `a` and `b` is not checked (AllowedReason::Checked when it
/// is). Nodes with collision geometry are those with a collision mesh.
SIMOX_CORE_EXPORT AllowedReason linkPairReason(const model::RobotModel& robot, model::NodeIndex a,
                                               model::NodeIndex b, const LinkPairRules& rules = {});

/// True when no movable joint lies between the two nodes, so their relative pose never changes.
SIMOX_CORE_EXPORT bool rigidlyConnected(const model::RobotModel& robot, model::NodeIndex a,
                                        model::NodeIndex b);

} // namespace simox::collision
