#include <VirtualRobot/IK/CoMIK.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

namespace VirtualRobot
{
namespace kin = simox::kinematics;

CoMIK::CoMIK(RobotNodeSetPtr rnsJoints, RobotNodeSetPtr rnsBodies, RobotNodePtr coordSystem, int dimensions,
             InverseJacobiMethod invJacMethod)
    : JacobiProvider(std::move(rnsJoints), invJacMethod), bodies_(std::move(rnsBodies)),
      coordSystem_(std::move(coordSystem)), dimensions_(dimensions)
{
    THROW_VR_EXCEPTION_IF(!bodies_, "CoMIK: the body node set is null");
    THROW_VR_EXCEPTION_IF(dimensions_ != 2 && dimensions_ != 3, "CoMIK: dimensions must be 2 or 3");
    THROW_VR_EXCEPTION_IF(bodies_->getMass() <= 0.0f, "CoMIK: the bodies of '" + bodies_->getName() +
                                                          "' have no mass");
    group_ = kin::JointGroup(rns_->getRobot()->model(), rns_->getSpec().nodes);
    pointJacobian_.resize(3, group_.size());
}

void CoMIK::setGoal(const Eigen::VectorXf& goal, float tolerance)
{
    THROW_VR_EXCEPTION_IF(goal.size() < 2 || goal.size() > 3, "CoMIK::setGoal: expected 2 or 3 rows");
    goal_.setZero();
    goal_.head(goal.size()) = goal;
    if (goal.size() == 2)
        dimensions_ = 2;
    tolerance_ = tolerance;
    initialized_ = true;
}

Eigen::Vector3f CoMIK::getCoM() const
{
    const Eigen::Vector3f com = bodies_->getCoM();
    return coordSystem_ ? coordSystem_->toLocalCoordinateSystemVec(com) : com;
}

Eigen::MatrixXd CoMIK::getJacobianMatrixD()
{
    const Robot& robot = *rns_->getRobot();
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, group_.size());
    double mass = 0.0;
    for (const RobotNodePtr& body : bodies_->getAllRobotNodes())
    {
        const double m = body->getMass();
        if (m <= 0.0)
            continue;
        kin::computePointJacobian(robot.model(), robot.data(), group_, body->getIndex(),
                                  body->getCoMGlobal().cast<double>(), pointJacobian_);
        J += m * pointJacobian_;
        mass += m;
    }
    J /= mass;
    if (coordSystem_)
        J = coordSystem_->getGlobalPose().block<3, 3>(0, 0).transpose().cast<double>() * J;
    return J.topRows(dimensions_);
}

Eigen::VectorXd CoMIK::getErrorD(float stepSize)
{
    const Eigen::Vector3f e = goal_ - getCoM();
    return (e.head(dimensions_) * stepSize).cast<double>();
}

bool CoMIK::checkTolerances()
{
    return getErrorD(1.0f).norm() < tolerance_;
}

Eigen::VectorXf CoMIK::computeStep(float stepSize)
{
    THROW_VR_EXCEPTION_IF(!initialized_, "CoMIK::computeStep: no goal set (call setGoal first)");
    return (computePseudoInverseJacobianMatrixD(getJacobianMatrixD()) * getErrorD(stepSize)).cast<float>();
}

bool CoMIK::solveIK(float stepSize, float minChange, int maxSteps)
{
    THROW_VR_EXCEPTION_IF(!initialized_, "CoMIK::solveIK: no goal set (call setGoal first)");
    Eigen::VectorXf last = rns_->getJointValuesEigen();
    float lastChange = -1.0f;
    for (int step = 0; step < maxSteps; ++step)
    {
        const Eigen::VectorXf dTheta = computeStep(stepSize);
        if (!dTheta.allFinite())
            return false;
        const float change = dTheta.norm();
        if (checkImprovements_ && lastChange >= 0.0f && change > lastChange)
        {
            rns_->setJointValues(last);
            return false;
        }
        last = rns_->getJointValuesEigen();
        rns_->setJointValues(Eigen::VectorXf(last + dTheta));
        lastChange = change;
        if (checkTolerances())
            return true;
        if (change < minChange)
            return false;
    }
    return checkTolerances();
}

} // namespace VirtualRobot
