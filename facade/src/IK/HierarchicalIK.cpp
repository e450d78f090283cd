#include <VirtualRobot/IK/HierarchicalIK.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <string>

namespace VirtualRobot
{

HierarchicalIK::HierarchicalIK(RobotNodeSetPtr rns, JacobiProvider::InverseJacobiMethod method)
    : rns_(std::move(rns)), method_(method)
{
    THROW_VR_EXCEPTION_IF(!rns_, "HierarchicalIK: the RobotNodeSet is null");
}

Eigen::MatrixXd HierarchicalIK::pinv(const Eigen::MatrixXd& m) const
{
    simox::kinematics::PseudoInverse inverse;
    Eigen::MatrixXd out;
    switch (method_)
    {
    case JacobiProvider::eSVD:
        inverse.compute(m, simox::kinematics::InverseMethod::SVD, 1e-5, out);
        break;
    case JacobiProvider::eSVDDamped:
        inverse.compute(m, simox::kinematics::InverseMethod::SVDDamped, 10.0, out);
        break;
    case JacobiProvider::eTranspose: // the plain transpose here, as Simox's HierarchicalIK
        out = m.transpose();
        break;
    }
    return out;
}

Eigen::VectorXd HierarchicalIK::computeStepD(const std::vector<JacobiDefinition>& jacDefs, double stepSize)
{
    THROW_VR_EXCEPTION_IF(jacDefs.empty(), "HierarchicalIK::computeStep: no task");
    const Eigen::Index n = rns_->getSize();
    Eigen::MatrixXd stacked(0, n);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(n);
    for (std::size_t i = 0; i < jacDefs.size(); ++i)
    {
        THROW_VR_EXCEPTION_IF(!jacDefs[i].jacProvider, "HierarchicalIK::computeStep: task " + std::to_string(i) + " is null");
        const Eigen::MatrixXd J = jacDefs[i].jacProvider->getJacobianMatrixD();
        const Eigen::VectorXd e = jacDefs[i].jacProvider->getErrorD(static_cast<float>(stepSize));
        THROW_VR_EXCEPTION_IF(J.cols() != n || J.rows() != e.size(),
                              "HierarchicalIK::computeStep: task " + std::to_string(i) + " has a " +
                                  std::to_string(J.rows()) + "x" + std::to_string(J.cols()) + " Jacobian and " +
                                  std::to_string(e.size()) + " error rows; expected " + std::to_string(n) + " columns");
        if (i == 0)
        {
            dq = jacDefs[i].jacProvider->computePseudoInverseJacobianMatrixD(J) * e;
        }
        else
        {
            const Eigen::MatrixXd projector = Eigen::MatrixXd::Identity(n, n) - pinv(stacked) * stacked;
            dq += pinv(J * projector) * (e - J * dq);
        }
        stacked.conservativeResize(stacked.rows() + J.rows(), Eigen::NoChange);
        stacked.bottomRows(J.rows()) = J;
    }
    return dq;
}

Eigen::VectorXf HierarchicalIK::computeStep(const std::vector<JacobiDefinition>& jacDefs, float stepSize)
{
    return computeStepD(jacDefs, stepSize).cast<float>();
}

} // namespace VirtualRobot
