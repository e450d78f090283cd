#include <VirtualRobot/CollisionDetection/SelfCollisionFilter.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <simox/collision/link_pair_rules.hpp>

namespace VirtualRobot
{

bool isIgnoredCollisionPair(const SceneObject* a, const SceneObject* b)
{
    const auto* nodeA = dynamic_cast<const RobotNode*>(a);
    const auto* nodeB = dynamic_cast<const RobotNode*>(b);
    if (nodeA == nullptr || nodeB == nullptr || nodeA->getRobot() != nodeB->getRobot())
        return false;
    // The engine's rule, as the collision world applies it, less the rigid pairs: a set query
    // of the manual reports two overlapping links that no joint separates.
    simox::collision::LinkPairRules rules;
    rules.ignoreRigidPairs = false;
    return simox::collision::linkPairReason(nodeA->getRobot()->model(), nodeA->getIndex(),
                                            nodeB->getIndex(),
                                            rules) != simox::collision::AllowedReason::Checked;
}

} // namespace VirtualRobot
