#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>
#include <simox/kinematics/jacobian.hpp>
#include <simox/kinematics/pseudo_inverse.hpp>

namespace VirtualRobot
{

/// Something with a Jacobian and an error over a node set's joints: a task for HierarchicalIK.
/// Implementations provide the double-precision matrices; the float forms convert them.
class SIMOX_FACADE_EXPORT JacobiProvider
{
  public:
    enum InverseJacobiMethod
    {
        eSVD,       ///< singular values <= 1e-5 dropped
        eSVDDamped, ///< damped least squares, lambda 0.1
        eTranspose  ///< Simox's right pseudo-inverse J^T (J J^T)^-1
    };

    explicit JacobiProvider(RobotNodeSetPtr rns, InverseJacobiMethod invJacMethod = eSVD);
    virtual ~JacobiProvider();

    /// The Jacobian of everything set up (rows stacked per goal), one column per node of the set.
    virtual Eigen::MatrixXd getJacobianMatrixD() = 0;
    /// The error the Jacobian should remove, times `stepSize`.
    virtual Eigen::VectorXd getErrorD(float stepSize = 1.0f) = 0;
    /// True when the task is within its tolerances.
    virtual bool checkTolerances() = 0;
    virtual bool isInitialized() { return initialized_; }

    Eigen::MatrixXf getJacobianMatrix() { return getJacobianMatrixD().cast<float>(); }
    Eigen::VectorXf getError(float stepSize = 1.0f) { return getErrorD(stepSize).cast<float>(); }
    Eigen::MatrixXf getPseudoInverseJacobianMatrix();
    Eigen::MatrixXd getPseudoInverseJacobianMatrixD();
    /// The pseudo-inverse of `m` by this provider's method (`invParameter` <= 0: the default).
    Eigen::MatrixXd computePseudoInverseJacobianMatrixD(const Eigen::MatrixXd& m, float invParameter = 0.0f) const;
    Eigen::MatrixXf computePseudoInverseJacobianMatrix(const Eigen::MatrixXf& m, float invParameter = 0.0f) const;

    RobotNodeSetPtr getRobotNodeSet() const { return rns_; }
    InverseJacobiMethod getInverseJacobiMethod() const { return method_; }

  protected:
    static simox::kinematics::InverseMethod toEngine(InverseJacobiMethod method);

    RobotNodeSetPtr rns_;
    InverseJacobiMethod method_;
    bool initialized_ = false;
    mutable simox::kinematics::PseudoInverse inverse_;
};

using JacobiProviderPtr = std::shared_ptr<JacobiProvider>;

} // namespace VirtualRobot
