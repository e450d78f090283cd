#include <simox/collision/link_pair_rules.hpp>

#include <algorithm>

namespace simox::collision
{

namespace
{

model::NodeIndex parentLink(const model::RobotModel& robot, model::NodeIndex node)
{
    model::NodeIndex parent = robot.node(node).parent;
    while (parent != model::kNoIndex && !robot.node(parent).collision.hasMesh())
        parent = robot.node(parent).parent;
    return parent;
}

bool names(const model::Node& node, const std::string& other)
{
    const std::vector<std::string>& ignored = node.physics.ignoreCollision;
    return std::find(ignored.begin(), ignored.end(), other) != ignored.end();
}

} // namespace

bool rigidlyConnected(const model::RobotModel& robot, model::NodeIndex a, model::NodeIndex b)
{
    // Walk the deeper node up until both meet at the common ancestor; the ancestor's own joint
    // moves both alike, every other joint on the way moves one of them.
    while (a != b)
    {
        model::NodeIndex& deeper = a > b ? a : b; // preorder: a descendant has a larger index
        if (robot.node(deeper).joint.isMovable())
            return false;
        deeper = robot.node(deeper).parent;
        if (deeper == model::kNoIndex)
            return false;
    }
    return true;
}

AllowedReason linkPairReason(const model::RobotModel& robot, model::NodeIndex a, model::NodeIndex b,
                             const LinkPairRules& rules)
{
    if (a == b)
        return AllowedReason::SameBody;
    if (rules.ignoreAdjacentLinks && (parentLink(robot, a) == b || parentLink(robot, b) == a))
        return AllowedReason::Adjacent;
    if (rules.ignoreFilePairs &&
        (names(robot.node(a), robot.node(b).name) || names(robot.node(b), robot.node(a).name)))
        return AllowedReason::IgnoredByFile;
    if (rules.ignoreRigidPairs && rigidlyConnected(robot, a, b))
        return AllowedReason::FixedTogether;
    return AllowedReason::Checked;
}

} // namespace simox::collision
