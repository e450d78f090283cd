#include <VirtualRobot/IK/JacobiProvider.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

namespace VirtualRobot
{

JacobiProvider::JacobiProvider(RobotNodeSetPtr rns, InverseJacobiMethod invJacMethod)
    : rns_(std::move(rns)), method_(invJacMethod)
{
    THROW_VR_EXCEPTION_IF(!rns_, "JacobiProvider: the RobotNodeSet is null");
}

JacobiProvider::~JacobiProvider() = default;

simox::kinematics::InverseMethod JacobiProvider::toEngine(InverseJacobiMethod method)
{
    switch (method)
    {
    case eSVD:
        return simox::kinematics::InverseMethod::SVD;
    case eSVDDamped:
        return simox::kinematics::InverseMethod::SVDDamped;
    case eTranspose:
        return simox::kinematics::InverseMethod::Transpose;
    }
    return simox::kinematics::InverseMethod::SVD;
}

Eigen::MatrixXd JacobiProvider::computePseudoInverseJacobianMatrixD(const Eigen::MatrixXd& m, float invParameter) const
{
    Eigen::MatrixXd out;
    inverse_.compute(m, toEngine(method_), invParameter, out);
    return out;
}

Eigen::MatrixXf JacobiProvider::computePseudoInverseJacobianMatrix(const Eigen::MatrixXf& m, float invParameter) const
{
    return computePseudoInverseJacobianMatrixD(m.cast<double>(), invParameter).cast<float>();
}

Eigen::MatrixXd JacobiProvider::getPseudoInverseJacobianMatrixD()
{
    return computePseudoInverseJacobianMatrixD(getJacobianMatrixD());
}

Eigen::MatrixXf JacobiProvider::getPseudoInverseJacobianMatrix()
{
    return getPseudoInverseJacobianMatrixD().cast<float>();
}

} // namespace VirtualRobot
