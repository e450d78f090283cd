#include <simox/kinematics/pseudo_inverse.hpp>

#include <Eigen/LU>

namespace simox::kinematics
{

double defaultInverseParameter(InverseMethod method)
{
    switch (method)
    {
    case InverseMethod::SVD:
        return 1e-5;
    case InverseMethod::SVDDamped:
        return 0.1;
    case InverseMethod::Transpose:
        return 0.0;
    }
    return 0.0;
}

void PseudoInverse::compute(const Eigen::MatrixXd& jacobian, InverseMethod method, double parameter,
                            Eigen::MatrixXd& out)
{
    if (parameter <= 0.0)
        parameter = defaultInverseParameter(method);
    if (method == InverseMethod::Transpose)
    {
        square_.noalias() = jacobian * jacobian.transpose();
        out.noalias() = jacobian.transpose() * square_.inverse();
        return;
    }
    svd_.compute(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const Eigen::VectorXd& s = svd_.singularValues();
    scaled_.resize(s.size());
    for (Eigen::Index i = 0; i < s.size(); ++i)
    {
        if (method == InverseMethod::SVD)
            scaled_[i] = s[i] > parameter ? 1.0 / s[i] : 0.0;
        else
            scaled_[i] = s[i] / (s[i] * s[i] + parameter * parameter);
    }
    out.noalias() = svd_.matrixV() * scaled_.asDiagonal() * svd_.matrixU().transpose();
}

} // namespace simox::kinematics
