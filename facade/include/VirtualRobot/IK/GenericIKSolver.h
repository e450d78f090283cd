#pragma once

#include <VirtualRobot/export.h>
#include <VirtualRobot/IK/AdvancedIKSolver.h>
#include <VirtualRobot/IK/DifferentialIK.h>
#include <map>

namespace VirtualRobot
{

/// The manual's Jacobian pseudo-inverse IK solver (spec/simox-algorithms.md 1.5): gradient descent
/// from the current configuration, then from random configurations within the limits.
class SIMOX_FACADE_EXPORT GenericIKSolver : public AdvancedIKSolver
{
  public:
    explicit GenericIKSolver(RobotNodeSetPtr rns, JacobiProvider::InverseJacobiMethod invJacMethod = JacobiProvider::eSVD);

    using AdvancedIKSolver::solve;
    bool solve(const Eigen::Matrix4f& globalPose, CartesianSelection selection = All, int maxLoops = 1) override;

    /// Step size of each gradient step (default 0.3) and steps per attempt (default 50).
    void setupJacobian(float stepSize, int maxLoops);
    /// Random seeds leave this (prismatic) joint at `initialValue`.
    void setupTranslationalJoint(const RobotNodePtr& node, float initialValue);
    DifferentialIKPtr getDifferentialIK() const { return jacobian_; }
    /// Steps taken by the last solve (all attempts).
    int getLastStepCount() const { return lastSteps_; }

  protected:
    JacobiProvider::InverseJacobiMethod method_;
    DifferentialIKPtr jacobian_;
    float stepSize_ = 0.3f;
    int maxSteps_ = 50;
    std::map<simox::model::NodeIndex, float> translationalJoints_;
    int lastSteps_ = 0;
    simox::kinematics::DifferentialIkWorkspace workspace_;
};

using GenericIKSolverPtr = std::shared_ptr<GenericIKSolver>;

} // namespace VirtualRobot
