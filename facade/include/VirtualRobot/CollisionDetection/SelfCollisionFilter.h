#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

namespace VirtualRobot
{

/// Whether set queries (CollisionChecker over node sets and object sets, CDManager) skip the
/// pair, as a robot's self-collision check must: two nodes of one robot that are adjacent
/// links (one is the other's nearest ancestor with a collision model, so a chain of nodes
/// without geometry in between still counts as one joint), or where either names the other in
/// its physics IgnoreCollision entries. Pairs of other objects are never skipped.
SIMOX_FACADE_EXPORT bool isIgnoredCollisionPair(const SceneObject* a, const SceneObject* b);

} // namespace VirtualRobot
