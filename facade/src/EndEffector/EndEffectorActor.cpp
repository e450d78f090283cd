#include <VirtualRobot/EndEffector/EndEffectorActor.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>

namespace VirtualRobot
{

std::vector<RobotNodePtr> EndEffectorActor::getRobotNodes() const
{
    std::vector<RobotNodePtr> result;
    for (const simox::model::ActorNodeSpec& n : spec_.nodes)
        result.push_back(robot_->getRobotNodeAt(n.node));
    return result;
}

std::vector<EndEffectorActor::ActorDefinition> EndEffectorActor::getDefinition() const
{
    std::vector<ActorDefinition> result;
    for (const simox::model::ActorNodeSpec& n : spec_.nodes)
        result.push_back({robot_->getRobotNodeAt(n.node), static_cast<float>(n.direction),
                          static_cast<int>(n.considerCollisions)});
    return result;
}

const simox::model::ActorNodeSpec* EndEffectorActor::find(const RobotNodePtr& node) const
{
    if (!node || !robot_->hasRobotNode(node))
        return nullptr;
    for (const simox::model::ActorNodeSpec& n : spec_.nodes)
        if (n.node == node->getIndex())
            return &n;
    return nullptr;
}

bool EndEffectorActor::hasNode(const RobotNodePtr& node) const
{
    return find(node) != nullptr;
}

float EndEffectorActor::getDirection(const RobotNodePtr& node) const
{
    const simox::model::ActorNodeSpec* n = find(node);
    return n ? static_cast<float>(n->direction) : 0.0f;
}

bool EndEffectorActor::isColliding(const RobotNodePtr& node, CollisionMode mode) const
{
    const simox::model::ActorNodeSpec* n = find(node);
    return n && (n->considerCollisions & static_cast<std::uint8_t>(mode)) != 0;
}

void EndEffectorActor::open()
{
    for (const simox::model::ActorNodeSpec& n : spec_.nodes)
    {
        const simox::model::Joint& joint = robot_->model().node(n.node).joint;
        if (!joint.isMovable())
            continue;
        // Closing moves along `direction`, so opening ends at the opposite limit.
        robot_->getRobotNodeAt(n.node)->setJointValue(
            static_cast<float>(n.direction > 0 ? joint.limits.lo : joint.limits.hi));
    }
}

} // namespace VirtualRobot
