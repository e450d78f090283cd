#include <VirtualRobot/IK/DifferentialIK.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <simox/math/pose.hpp>

namespace VirtualRobot
{
namespace kin = simox::kinematics;

namespace
{
// The manual's selection is passed to the engine by value (static_cast<unsigned>(mode)).
constexpr bool sameSelection(IKSolver::CartesianSelection a, kin::CartesianSelection b)
{
    return static_cast<unsigned>(a) == static_cast<unsigned>(b);
}
} // namespace
static_assert(sameSelection(IKSolver::X, kin::X) && sameSelection(IKSolver::Y, kin::Y) &&
                  sameSelection(IKSolver::Z, kin::Z) &&
                  sameSelection(IKSolver::Position, kin::Position) &&
                  sameSelection(IKSolver::Orientation, kin::Orientation) &&
                  sameSelection(IKSolver::All, kin::All),
              "IKSolver::CartesianSelection must equal simox::kinematics::CartesianSelection");

DifferentialIK::DifferentialIK(RobotNodeSetPtr rns, RobotNodePtr coordSystem, InverseJacobiMethod invJacMethod,
                               float invParameter)
    : JacobiProvider(std::move(rns), invJacMethod), invParameter_(invParameter)
{
    if (coordSystem)
        coordSystem_ = coordSystem->getIndex();
    group_ = kin::JointGroup(rns_->getRobot()->model(), rns_->getSpec().nodes);
}

std::size_t DifferentialIK::goalIndex(const RobotNodePtr& tcp) const
{
    const simox::model::NodeIndex index = tcp ? tcp->getIndex() : rns_->getSpec().tcp;
    for (std::size_t i = 0; i < goals_.size(); ++i)
        if (goals_[i].tcp == index)
            return i;
    return goals_.size();
}

void DifferentialIK::setGoal(const Eigen::Matrix4f& goal, RobotNodePtr tcp, IKSolver::CartesianSelection mode,
                             float tolerancePosition, float toleranceRotation)
{
    const simox::model::NodeIndex index = tcp ? tcp->getIndex() : rns_->getSpec().tcp;
    THROW_VR_EXCEPTION_IF(index == simox::model::kNoIndex, "DifferentialIK::setGoal: the node set '" +
                                                               rns_->getName() + "' has no TCP");
    kin::PoseGoal g{index, simox::math::fromMatrix4f(goal), static_cast<unsigned>(mode)};
    const std::size_t i = goalIndex(tcp);
    if (i < goals_.size())
    {
        goals_[i] = g;
        tolerancePosition_[i] = tolerancePosition;
        toleranceRotation_[i] = toleranceRotation;
    }
    else
    {
        goals_.push_back(g);
        tolerancePosition_.push_back(tolerancePosition);
        toleranceRotation_.push_back(toleranceRotation);
    }
    initialized_ = true;
}

void DifferentialIK::clearGoals()
{
    goals_.clear();
    tolerancePosition_.clear();
    toleranceRotation_.clear();
    initialized_ = false;
}

Eigen::MatrixXd DifferentialIK::getJacobianMatrixD()
{
    const Robot& robot = *rns_->getRobot();
    std::vector<kin::JacobianTarget> targets;
    for (const kin::PoseGoal& g : goals_)
        targets.push_back({g.tcp, g.selection});
    if (targets.empty()) // no goal yet: the set's TCP, all rows
        targets.push_back({rns_->getSpec().tcp, kin::All});
    Eigen::MatrixXd J;
    kin::computeJacobian(robot.model(), robot.data(), group_, targets, workspace_.jacobian, J, coordSystem_);
    return J;
}

Eigen::MatrixXd DifferentialIK::getJacobianMatrixD(RobotNodePtr tcp, IKSolver::CartesianSelection mode)
{
    const Robot& robot = *rns_->getRobot();
    const simox::model::NodeIndex index = tcp ? tcp->getIndex() : rns_->getSpec().tcp;
    Eigen::MatrixXd J;
    kin::computeJacobian(robot.model(), robot.data(), group_, {{index, static_cast<unsigned>(mode)}},
                         workspace_.jacobian, J, coordSystem_);
    return J;
}

Eigen::MatrixXf DifferentialIK::getJacobianMatrix(RobotNodePtr tcp, IKSolver::CartesianSelection mode)
{
    return getJacobianMatrixD(std::move(tcp), mode).cast<float>();
}

Eigen::MatrixXf DifferentialIK::getJacobianMatrix(RobotNodePtr tcp)
{
    const std::size_t i = goalIndex(tcp);
    const auto mode = i < goals_.size() ? static_cast<IKSolver::CartesianSelection>(goals_[i].selection) : IKSolver::All;
    return getJacobianMatrix(std::move(tcp), mode);
}

Eigen::MatrixXf DifferentialIK::getPseudoInverseJacobianMatrix(RobotNodePtr tcp, IKSolver::CartesianSelection mode)
{
    Eigen::MatrixXd inverse;
    inverse_.compute(getJacobianMatrixD(std::move(tcp), mode), toEngine(method_), invParameter_, inverse);
    return inverse.cast<float>();
}

Eigen::VectorXd DifferentialIK::getErrorD(float stepSize)
{
    const Robot& robot = *rns_->getRobot();
    Eigen::VectorXd e;
    kin::stackedError(robot.data(), goals_, e);
    Eigen::Index row = 0;
    for (const kin::PoseGoal& g : goals_)
    {
        const int positionRows = kin::selectedRowCount(g.selection & kin::Position);
        auto position = e.segment(row, positionRows);
        position *= stepSize;
        if (maxPositionStep_ > 0.0f && position.norm() > maxPositionStep_)
            position *= maxPositionStep_ / position.norm();
        if (g.selection & kin::Orientation)
            e.segment<3>(row + positionRows) *= stepSize;
        row += kin::selectedRowCount(g.selection);
    }
    return e;
}

Eigen::VectorXf DifferentialIK::getDeltaToGoal(RobotNodePtr tcp)
{
    const std::size_t i = tcp ? goalIndex(tcp) : 0;
    THROW_VR_EXCEPTION_IF(i >= goals_.size(), "DifferentialIK::getDeltaToGoal: no goal for that TCP");
    return kin::poseError(rns_->getRobot()->data().globalPose(goals_[i].tcp), goals_[i].goal).cast<float>();
}

float DifferentialIK::getErrorPosition(RobotNodePtr tcp)
{
    const std::size_t i = tcp ? goalIndex(tcp) : 0;
    THROW_VR_EXCEPTION_IF(i >= goals_.size(), "DifferentialIK::getErrorPosition: no goal for that TCP");
    double p = 0.0, r = 0.0;
    kin::goalErrors(rns_->getRobot()->data(), {goals_[i]}, p, r);
    return static_cast<float>(p);
}

float DifferentialIK::getErrorRotation(RobotNodePtr tcp)
{
    const std::size_t i = tcp ? goalIndex(tcp) : 0;
    THROW_VR_EXCEPTION_IF(i >= goals_.size(), "DifferentialIK::getErrorRotation: no goal for that TCP");
    double p = 0.0, r = 0.0;
    kin::goalErrors(rns_->getRobot()->data(), {goals_[i]}, p, r);
    return static_cast<float>(r);
}

bool DifferentialIK::checkTolerances()
{
    const simox::model::RobotData& data = rns_->getRobot()->data();
    for (std::size_t i = 0; i < goals_.size(); ++i)
    {
        double p = 0.0, r = 0.0;
        kin::goalErrors(data, {goals_[i]}, p, r);
        if (p > tolerancePosition_[i] || r > toleranceRotation_[i])
            return false;
    }
    return true;
}

simox::kinematics::DifferentialIkOptions
DifferentialIK::engineOptions(float stepSize, float minChange, int maxSteps) const
{
    THROW_VR_EXCEPTION_IF(goals_.empty(), "DifferentialIK::solveIK: no goal set (call setGoal first)");
    kin::DifferentialIkOptions options;
    options.method = toEngine(method_);
    options.inverseParameter = invParameter_;
    options.stepSize = stepSize;
    options.minChange = minChange;
    options.maxSteps = maxSteps;
    options.checkImprovements = checkImprovements_;
    // One tolerance for all goals: the strictest.
    options.positionTolerance = *std::min_element(tolerancePosition_.begin(), tolerancePosition_.end());
    options.orientationTolerance = *std::min_element(toleranceRotation_.begin(), toleranceRotation_.end());
    return options;
}

bool DifferentialIK::solveIK(float stepSize, float minChange, int maxSteps)
{
    const kin::DifferentialIkOptions options = engineOptions(stepSize, minChange, maxSteps);
    Robot& robot = *rns_->getRobot();
    kin::solveDifferentialIk(robot.model(), robot.data(), group_, goals_, options, workspace_);
    return checkTolerances();
}

} // namespace VirtualRobot
