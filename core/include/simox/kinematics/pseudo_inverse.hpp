#pragma once
// Pseudo-inverses as Simox's JacobiProvider computes them (spec/simox-algorithms.md 1.3).

#include <simox/core/export.hpp>

#include <Eigen/Core>
#include <Eigen/SVD>

namespace simox::kinematics
{

enum class InverseMethod
{
    SVD,        ///< V S+ U^T, 1/s -> 0 for s <= tolerance (default 1e-5)
    SVDDamped,  ///< V diag(s / (s^2 + lambda^2)) U^T (default lambda 0.1)
    Transpose   ///< Simox's eTranspose: the right pseudo-inverse J^T (J J^T)^-1
};

/// The default parameter of a method: SVD tolerance 1e-5, damping 0.1, none for Transpose.
SIMOX_CORE_EXPORT double defaultInverseParameter(InverseMethod method);

/// Computes pseudo-inverses, keeping its decomposition buffers between calls.
class SIMOX_CORE_EXPORT PseudoInverse
{
  public:
    /// `parameter` <= 0 means the method's default.
    void compute(const Eigen::MatrixXd& jacobian, InverseMethod method, double parameter,
                 Eigen::MatrixXd& out);

  private:
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
    Eigen::VectorXd scaled_;
    Eigen::MatrixXd square_;
};

} // namespace simox::kinematics
