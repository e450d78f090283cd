#include <simox/planning/robot_clearance.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace simox::planning
{

RobotClearance::RobotClearance(std::shared_ptr<const RobotStateValidityChecker> checker)
    : checker_(std::move(checker))
{
    if (!checker_)
        throw Exception("RobotClearance: expected a validity checker, got null");
    const collision::CollisionWorld& world = checker_->world();
    const model::RobotModel& robot = *world.robot();
    if (robot.hasPropagations())
        throw Exception("RobotClearance: robot '" + robot.name() +
                        "' propagates joint values; the displacement bounds do not cover that");
    const std::vector<model::NodeIndex>& joints = checker_->joints();
    bounds_ = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints.size()));
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        const model::NodeIndex joint = joints[i];
        if (robot.node(joint).joint.type == model::JointType::Prismatic)
        {
            bounds_[static_cast<Eigen::Index>(i)] = robot.node(joint).joint.axis.norm();
            continue;
        }
        double lever = 0.0;
        for (const collision::Body& body : world.bodies())
        {
            if (body.node == model::kNoIndex || !robot.isAncestorOrSelf(joint, body.node))
                continue;
            // The node's origin is at most the sum of the offsets below the joint, plus the
            // strokes of the prismatic joints on the way, from the joint's origin, whatever the
            // joints in between do.
            double reach = 0.0;
            for (model::NodeIndex n = body.node; n != joint; n = robot.node(n).parent)
            {
                const model::Node& node = robot.node(n);
                reach += node.localTransform.translation().norm();
                if (node.joint.type == model::JointType::Prismatic)
                    reach += std::max(std::abs(node.joint.limits.lo + node.joint.offset),
                                      std::abs(node.joint.limits.hi + node.joint.offset)) *
                             node.joint.axis.norm();
            }
            const Eigen::Vector3d lo = body.localBounds.min.cast<double>();
            const Eigen::Vector3d hi = body.localBounds.max.cast<double>();
            const Eigen::Vector3d centre = body.pose * (0.5 * (lo + hi));
            reach += centre.norm() + 0.5 * (hi - lo).norm();
            lever = std::max(lever, reach);
        }
        bounds_[static_cast<Eigen::Index>(i)] = lever;
    }
}

double RobotClearance::clearance(const State& state, double enough) const
{
    const model::RobotData data = checker_->dataAt(state);
    collision::WorldDistanceRequest request;
    request.scope.pairs = checker_->pairSet();
    request.upperBound = std::max(0.0, enough);
    const double d = checker_->world().distance(data, request).distance;
    return std::max(0.0, d);
}

} // namespace simox::planning
