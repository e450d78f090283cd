#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/IK/JacobiProvider.h>
#include <vector>

namespace VirtualRobot
{

/// A task stack solved by null-space projection (manual 3.2.8; spec/simox-algorithms.md 1.6):
/// each task acts only in the null space of the tasks above it.
class SIMOX_FACADE_EXPORT HierarchicalIK
{
  public:
    struct JacobiDefinition
    {
        JacobiProviderPtr jacProvider;
    };

    /// Pseudo-inverses: SVD (tolerance 1e-5), damped SVD (lambda 10, as Simox) or transpose.
    explicit HierarchicalIK(RobotNodeSetPtr rns, JacobiProvider::InverseJacobiMethod method = JacobiProvider::eSVD);
    virtual ~HierarchicalIK() = default;

    /// The joint step for the tasks in priority order; every task's error is scaled by stepSize.
    Eigen::VectorXf computeStep(const std::vector<JacobiDefinition>& jacDefs, float stepSize = 0.2f);
    Eigen::VectorXd computeStepD(const std::vector<JacobiDefinition>& jacDefs, double stepSize = 0.2);

  protected:
    Eigen::MatrixXd pinv(const Eigen::MatrixXd& m) const;

    RobotNodeSetPtr rns_;
    JacobiProvider::InverseJacobiMethod method_;
};

using HierarchicalIKPtr = std::shared_ptr<HierarchicalIK>;

} // namespace VirtualRobot
