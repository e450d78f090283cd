#pragma once
// Saba::GraspIkRrt, IK-RRT (spec/simox-algorithms.md 2.4): a BiRRT whose goal tree is rooted at IK
// solutions for the grasps of a grasp set on an object; no goal configuration is needed.

#include <MotionPlanning/Planner/BiRrt.h>

#include <VirtualRobot/IK/AdvancedIKSolver.h>

#include <simox/planning/ik_goal_sampler.hpp>

namespace Saba
{

class SIMOX_FACADE_EXPORT GraspIkRrt : public BiRrt
{
  public:
    /// IK by the engine's GenericIK (the "jacobian" ik-solver: the damped pseudo-inverse of
    /// GenericIKSolver) for `ikSolver`'s node set (which must be the CSpace's) and TCP, to its
    /// maximum errors; each grasp is used once, with the object at its current pose. Throws
    /// VirtualRobotException for a null argument, an empty grasp set or a node set that is not
    /// the CSpace's.
    GraspIkRrt(CSpaceSampledPtr cspace, VirtualRobot::ManipulationObjectPtr object,
               VirtualRobot::AdvancedIKSolverPtr ikSolver, VirtualRobot::GraspSetPtr graspSet,
               float probabSampleGoal = 0.1f);

    /// GraspIkRrt has no goal configuration: false.
    bool setGoal(const Eigen::VectorXf& config) override;
    bool plan(bool quiet = false) override;
    /// The grasp the solution ends at (null before a solution).
    VirtualRobot::GraspPtr getSolutionGrasp() const { return solutionGrasp_; }

  protected:
    simox::planning::ProblemDefinition problem() const override;
    bool needsGoal() const override { return false; }

  private:
    VirtualRobot::ManipulationObjectPtr object_;
    VirtualRobot::AdvancedIKSolverPtr ikSolver_;
    VirtualRobot::GraspSetPtr graspSet_;
    mutable std::shared_ptr<simox::planning::IkGoalSampler> sampler_;
    VirtualRobot::GraspPtr solutionGrasp_;
};

} // namespace Saba
