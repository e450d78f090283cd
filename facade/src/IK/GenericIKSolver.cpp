#include <VirtualRobot/IK/GenericIKSolver.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <simox/kinematics/differential_ik.hpp>
#include <simox/model/kinematics.hpp>

#include <cmath>

namespace VirtualRobot
{
namespace kin = simox::kinematics;

GenericIKSolver::GenericIKSolver(RobotNodeSetPtr rns, JacobiProvider::InverseJacobiMethod invJacMethod)
    : AdvancedIKSolver(std::move(rns)), method_(invJacMethod)
{
    jacobian_ = std::make_shared<DifferentialIK>(rns_, RobotNodePtr(), method_);
    jacobian_->checkImprovements(true);
}

void GenericIKSolver::setupJacobian(float stepSize, int maxLoops)
{
    stepSize_ = stepSize;
    maxSteps_ = maxLoops;
}

void GenericIKSolver::setupTranslationalJoint(const RobotNodePtr& node, float initialValue)
{
    THROW_VR_EXCEPTION_IF(!node || !rns_->hasRobotNode(node), "GenericIKSolver::setupTranslationalJoint: node not in the set");
    translationalJoints_[node->getIndex()] = initialValue;
}

bool GenericIKSolver::solve(const Eigen::Matrix4f& globalPose, CartesianSelection selection, int maxLoops)
{
    lastSteps_ = 0;
    if (!checkReachable(globalPose))
        return false;
    jacobian_->clearGoals();
    jacobian_->setGoal(globalPose, rns_->getTCP(), selection, maxErrorPositionMM_, maxErrorOrientationRad_);
    Robot& robot = *rns_->getRobot();
    const kin::JointGroup& group = jacobian_->getJointGroup();
    kin::ModelIkChain chain(robot.model(), robot.data(), group);
    kin::DifferentialIkSearch search;
    search.maxAttempts = std::max(1, maxLoops);
    search.restart = [&](Eigen::VectorXd& q) { // a random configuration within the limits
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        q.resize(group.size());
        for (std::size_t n = 0; n < group.nodes.size(); ++n)
        {
            const auto fixed = translationalJoints_.find(group.nodes[n]);
            for (Eigen::Index i = group.column[n]; i < group.column[n] + group.width(n); ++i)
            {
                const double span = group.hi[i] - group.lo[i];
                q[i] = fixed != translationalJoints_.end() ? fixed->second
                       : std::isfinite(span) ? group.lo[i] + span * unit(random_)
                                             : 0.0; // a free joint's translation has no range
            }
        }
    };
    search.accept = [&](const Eigen::VectorXd&) { // verified by a full forward kinematics pass
        simox::model::forwardKinematics(robot.model(), robot.data());
        return jacobian_->checkTolerances() && checkValid();
    };
    const kin::DifferentialIkSearchResult result = kin::searchDifferentialIk(
        chain, jacobian_->getGoals(), jacobian_->engineOptions(stepSize_, 0.0f, maxSteps_), search,
        workspace_);
    lastSteps_ = result.steps;
    return result.success;
}

} // namespace VirtualRobot
