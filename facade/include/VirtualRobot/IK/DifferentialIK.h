#pragma once

#include <VirtualRobot/export.h>
#include <Eigen/Core>
#include <VirtualRobot/IK/IKSolver.h>
#include <VirtualRobot/IK/JacobiProvider.h>
#include <cmath>
#include <simox/kinematics/differential_ik.hpp>
#include <vector>

namespace VirtualRobot
{

/// Jacobians, errors and gradient-descent IK for one or several TCPs over a node set (manual
/// 3.2.7; spec/simox-algorithms.md 1.1-1.4). Works on the node set's robot.
class SIMOX_FACADE_EXPORT DifferentialIK : public JacobiProvider
{
  public:
    /// `coordSystem` (optional): Jacobians are expressed in that node's frame; errors stay global.
    explicit DifferentialIK(RobotNodeSetPtr rns, RobotNodePtr coordSystem = {},
                            InverseJacobiMethod invJacMethod = eSVD, float invParameter = 0.0f);

    /// Adds a goal for `tcp` (the set's TCP when null), or replaces the goal of that TCP.
    void setGoal(const Eigen::Matrix4f& goal, RobotNodePtr tcp = {},
                 IKSolver::CartesianSelection mode = IKSolver::All, float tolerancePosition = 5.0f,
                 float toleranceRotation = 3.0f / 180.0f * static_cast<float>(M_PI));
    void clearGoals();

    using JacobiProvider::getJacobianMatrix;
    Eigen::MatrixXd getJacobianMatrixD() override;
    Eigen::MatrixXf getJacobianMatrix(RobotNodePtr tcp);
    Eigen::MatrixXf getJacobianMatrix(RobotNodePtr tcp, IKSolver::CartesianSelection mode);
    Eigen::MatrixXd getJacobianMatrixD(RobotNodePtr tcp, IKSolver::CartesianSelection mode);
    using JacobiProvider::getPseudoInverseJacobianMatrix;
    Eigen::MatrixXf getPseudoInverseJacobianMatrix(RobotNodePtr tcp, IKSolver::CartesianSelection mode = IKSolver::All);

    /// The stacked selected error of all goals times stepSize (position part clamped to the
    /// maximum position step when one is set).
    Eigen::VectorXd getErrorD(float stepSize = 1.0f) override;
    /// 6-vector: position and rotation-vector error of one TCP (the first goal's when null).
    Eigen::VectorXf getDeltaToGoal(RobotNodePtr tcp = {});
    /// Norm over the selected position axes (mm); rotation angle (rad, 0 when not selected).
    float getErrorPosition(RobotNodePtr tcp = {});
    float getErrorRotation(RobotNodePtr tcp = {});
    bool checkTolerances() override;

    /// Gradient descent from the current configuration (step, minimum change, steps), the
    /// engine's kinematics::solveDifferentialIk. The robot keeps the result; when it fails, with
    /// checkImprovements(true) that is the best configuration seen, else the last one.
    bool solveIK(float stepSize = 0.2f, float minChange = 0.0f, int maxSteps = 50);
    bool computeSteps(float stepSize, float minChange, int maxNStep) { return solveIK(stepSize, minChange, maxNStep); }
    void checkImprovements(bool enable) { checkImprovements_ = enable; }
    void setMaxPositionStep(float mm) { maxPositionStep_ = mm; }

    /// The engine's options for solveIK(stepSize, minChange, maxSteps): this object's inverse
    /// method and improvement check, the strictest of the goals' tolerances.
    simox::kinematics::DifferentialIkOptions engineOptions(float stepSize, float minChange,
                                                           int maxSteps) const;

    const simox::kinematics::JointGroup& getJointGroup() const { return group_; }
    const std::vector<simox::kinematics::PoseGoal>& getGoals() const { return goals_; }

  protected:
    std::size_t goalIndex(const RobotNodePtr& tcp) const;

    simox::model::NodeIndex coordSystem_ = simox::model::kNoIndex;
    float invParameter_ = 0.0f;
    simox::kinematics::JointGroup group_;
    std::vector<simox::kinematics::PoseGoal> goals_;
    std::vector<float> tolerancePosition_, toleranceRotation_;
    bool checkImprovements_ = false;
    float maxPositionStep_ = -1.0f;
    simox::kinematics::DifferentialIkWorkspace workspace_;
};

using DifferentialIKPtr = std::shared_ptr<DifferentialIK>;

} // namespace VirtualRobot
