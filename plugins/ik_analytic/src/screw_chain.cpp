#include <simox/plugins/ik_analytic/screw_chain.hpp>

#include <simox/model/kinematics.hpp>

#include <simox/core/exception.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>

namespace simox::ik
{

Pose ScrewChain::forward(const Eigen::VectorXd& q) const
{
    Pose t = Pose::Identity();
    for (Eigen::Index i = 0; i < dof(); ++i)
    {
        const auto j = static_cast<std::size_t>(i);
        // Rotation by q_i about the line through points[j] along axes[j].
        const Eigen::Matrix3d r = Eigen::AngleAxisd(q[i], axes[j]).toRotationMatrix();
        Pose screw = Pose::Identity();
        screw.linear() = r;
        screw.translation() = points[j] - r * points[j];
        t = t * screw;
    }
    return t * home;
}

bool ScrewChain::fitIntoLimits(Eigen::VectorXd& q, const Eigen::VectorXd& near, double tolerance) const
{
    constexpr double kTurn = 2.0 * M_PI;
    for (Eigen::Index i = 0; i < dof(); ++i)
    {
        const double lo = lowerLimits[i], hi = upperLimits[i];
        // Shifts k with lo <= q + k turn <= hi; the one nearest `near`.
        const double kMin = std::ceil((lo - tolerance - q[i]) / kTurn);
        const double kMax = std::floor((hi + tolerance - q[i]) / kTurn);
        if (kMin > kMax)
            return false;
        double k = std::round((near[i] - q[i]) / kTurn);
        k = std::min(std::max(k, kMin), kMax);
        q[i] = std::min(std::max(q[i] + k * kTurn, lo), hi);
    }
    return true;
}

ScrewChain extractScrewChain(const IkProblem& problem)
{
    SIMOX_THROW_IF(!problem.model || !problem.data || problem.tcp == model::kNoIndex,
                          "analytic IK: the problem needs the engine view of its chain (model, data, tcp)");
    const model::RobotModel& robot = *problem.model;
    const auto n = static_cast<Eigen::Index>(problem.jointNodes.size());
    SIMOX_THROW_IF(n != static_cast<Eigen::Index>(problem.dof) || problem.lowerLimits.size() != n ||
                              problem.upperLimits.size() != n,
                          "analytic IK: expected " + std::to_string(problem.dof) + " joint nodes and limits, got " +
                              std::to_string(n) + " nodes");
    model::RobotData data = *problem.data;
    data.enforceJointLimits = false;
    for (const model::NodeIndex node : problem.jointNodes)
    {
        const model::Node& spec = robot.node(node);
        SIMOX_THROW_IF(spec.joint.type != model::JointType::Revolute,
                              "analytic IK: joint '" + spec.name + "' is not revolute");
        SIMOX_THROW_IF(!spec.joint.propagations.empty(),
                              "analytic IK: joint '" + spec.name + "' propagates its value to other joints");
        data.q[spec.jointIndex] = 0.0;
    }
    // The product of exponentials runs from the root to the tip.
    for (Eigen::Index i = 0; i < n; ++i)
    {
        const model::NodeIndex node = problem.jointNodes[static_cast<std::size_t>(i)];
        const model::NodeIndex next = i + 1 < n ? problem.jointNodes[static_cast<std::size_t>(i + 1)] : problem.tcp;
        SIMOX_THROW_IF(node == next || !robot.isAncestorOrSelf(node, next),
                              "analytic IK: '" + robot.node(node).name + "' is not an ancestor of '" +
                                  robot.node(next).name + "': the joints must form one chain, root to tip, above the tcp");
    }
    model::forwardKinematics(robot, data);

    ScrewChain chain;
    chain.lowerLimits = problem.lowerLimits;
    chain.upperLimits = problem.upperLimits;
    for (const model::NodeIndex node : problem.jointNodes)
    {
        // The node frame already includes the joint's rotation at q = 0 (its offset), and a
        // rotation about an axis leaves that axis fixed: the axis is the node's, in world frame.
        const Pose& frame = data.globalPose(node);
        chain.axes.push_back((frame.linear() * robot.node(node).joint.axis).normalized());
        chain.points.push_back(frame.translation());
    }
    chain.home = data.globalPose(problem.tcp);
    return chain;
}

} // namespace simox::ik
