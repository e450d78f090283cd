#pragma once

#include <VirtualRobot/export.h>
#include <Eigen/Core>
#include <VirtualRobot/IK/JacobiProvider.h>

namespace VirtualRobot
{

/// Moves the centre of mass of a set of bodies to a target (manual 3.2.9; spec/simox-algorithms.md
/// 1.7). The Jacobian is the mass-weighted mean of the point Jacobians of each body's global CoM
/// over the joints of `rnsJoints`; with 2 dimensions only its x and y rows are used.
class SIMOX_FACADE_EXPORT CoMIK : public JacobiProvider
{
  public:
    /// `coordSystem` (optional): the target, the CoM and the Jacobian are in that node's frame.
    /// `dimensions`: 2 (x, y: a target on the floor) or 3.
    CoMIK(RobotNodeSetPtr rnsJoints, RobotNodeSetPtr rnsBodies, RobotNodePtr coordSystem = {},
          int dimensions = 2, InverseJacobiMethod invJacMethod = eSVD);

    /// The CoM target (2 or 3 rows; with 2 rows only x and y are controlled); tolerance in mm.
    void setGoal(const Eigen::VectorXf& goal, float tolerance = 5.0f);

    /// dimensions x joints: d CoM / d q (mm per rad, mm per mm for prismatic joints).
    Eigen::MatrixXd getJacobianMatrixD() override;
    using JacobiProvider::getJacobianMatrix;
    /// (goal - CoM) over the controlled dimensions, times stepSize.
    Eigen::VectorXd getErrorD(float stepSize = 1.0f) override;
    /// True when the norm of the error is below the tolerance.
    bool checkTolerances() override;

    /// The CoM of the bodies (global or in coordSystem), all three components.
    Eigen::Vector3f getCoM() const;
    /// The joint step J+ * (stepSize * error).
    Eigen::VectorXf computeStep(float stepSize = 0.2f);
    /// Applies steps (joint limits respected) until the tolerance holds (true), the step gets
    /// smaller than minChange, or maxSteps steps were made (false). With checkImprovements, it
    /// stops (false) when a step is larger than the one before.
    bool solveIK(float stepSize = 0.2f, float minChange = 0.0f, int maxSteps = 50);
    void checkImprovements(bool enable) { checkImprovements_ = enable; }

    RobotNodeSetPtr getBodies() const { return bodies_; }
    int getDimensions() const { return dimensions_; }

  protected:
    RobotNodeSetPtr bodies_;
    RobotNodePtr coordSystem_;
    int dimensions_ = 2;
    Eigen::Vector3f goal_ = Eigen::Vector3f::Zero();
    float tolerance_ = 5.0f;
    bool checkImprovements_ = false;
    simox::kinematics::JointGroup group_;
    Eigen::MatrixXd pointJacobian_;
};

using CoMIKPtr = std::shared_ptr<CoMIK>;

} // namespace VirtualRobot
