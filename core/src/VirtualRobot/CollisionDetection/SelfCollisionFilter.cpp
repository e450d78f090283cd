#include <VirtualRobot/CollisionDetection/SelfCollisionFilter.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <algorithm>

namespace VirtualRobot
{

namespace
{

/// The nearest ancestor of `node` that has collision geometry (null at the root).
RobotNodePtr collidingParent(const RobotNode& node)
{
    RobotNodePtr parent = node.getParent();
    while (parent && !parent->getCollisionModel())
        parent = parent->getParent();
    return parent;
}

bool names(const SceneObject& object, const std::string& other)
{
    const std::vector<std::string>& ignored = object.getPhysics().ignoreCollisions;
    return std::find(ignored.begin(), ignored.end(), other) != ignored.end();
}

} // namespace

bool isIgnoredCollisionPair(const SceneObject* a, const SceneObject* b)
{
    const auto* nodeA = dynamic_cast<const RobotNode*>(a);
    const auto* nodeB = dynamic_cast<const RobotNode*>(b);
    if (nodeA == nullptr || nodeB == nullptr || nodeA->getRobot() != nodeB->getRobot())
        return false;
    if (names(*nodeA, nodeB->getName()) || names(*nodeB, nodeA->getName()))
        return true;
    return collidingParent(*nodeA).get() == nodeB || collidingParent(*nodeB).get() == nodeA;
}

} // namespace VirtualRobot
