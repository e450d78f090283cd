#pragma once

#include <VirtualRobot/export.h>
#include <Eigen/Core>
#include <VirtualRobot/IK/IKSolver.h>
#include <functional>
#include <random>
#include <vector>

namespace VirtualRobot
{

/// An IK solver for one node set with tolerances, grasp targets and optional hooks: a
/// reachability pre-check of the target and a validity (e.g. collision) check of a solution.
class SIMOX_FACADE_EXPORT AdvancedIKSolver : public IKSolver
{
  public:
    explicit AdvancedIKSolver(RobotNodeSetPtr rns);

    /// Moves the node set's joints to reach `globalPose` with the set's TCP; true on success
    /// (verified by forward kinematics). `maxLoops` attempts: the current configuration first,
    /// then random ones. On failure the robot keeps the best configuration found.
    virtual bool solve(const Eigen::Matrix4f& globalPose, CartesianSelection selection = All, int maxLoops = 1) = 0;
    /// Tries the object's grasps for the end effector whose TCP is the set's TCP, in random order,
    /// until one is solved. The successful grasp is returned by getLastGrasp().
    virtual bool solve(const ManipulationObjectPtr& object, CartesianSelection selection = All, int maxLoops = 1);
    /// The TCP target object pose * grasp^-1 (Grasp::getTcpPoseGlobal).
    virtual bool solve(const ManipulationObjectPtr& object, const GraspPtr& grasp,
                       CartesianSelection selection = All, int maxLoops = 1);

    void setMaximumError(float maxErrorPositionMM = 1.0f, float maxErrorOrientationRad = 0.02f);
    /// `isReachable(pose)` false makes solve() fail at once (a reachability map's query).
    void setReachabilityCheck(std::function<bool(const Eigen::Matrix4f&)> isReachable);
    /// `isValid()` (called with the robot at the candidate) must be true for a success, e.g. a
    /// collision check through a CDManager.
    void collisionDetection(std::function<bool()> isValid);
    /// The manual's form: a candidate counts only when `cdm` reports no collision for it (the
    /// solver then tries the next random start). Null removes the check.
    void collisionDetection(const CDManagerPtr& cdm);
    void setRandomSeed(unsigned seed) { random_.seed(seed); }

    GraspPtr getLastGrasp() const { return lastGrasp_; }
    RobotNodeSetPtr getRobotNodeSet() const { return rns_; }
    float getMaxErrorPosition() const { return maxErrorPositionMM_; }
    float getMaxErrorOrientation() const { return maxErrorOrientationRad_; }

  protected:
    bool checkReachable(const Eigen::Matrix4f& pose) const { return !isReachable_ || isReachable_(pose); }
    bool checkValid() const { return !isValid_ || isValid_(); }
    /// The end effector whose TCP is the set's TCP (null when none).
    EndEffectorPtr findEndEffector() const;

    RobotNodeSetPtr rns_;
    float maxErrorPositionMM_ = 1.0f;
    float maxErrorOrientationRad_ = 0.02f;
    std::function<bool(const Eigen::Matrix4f&)> isReachable_;
    std::function<bool()> isValid_;
    std::mt19937 random_;
    GraspPtr lastGrasp_;
};

using AdvancedIKSolverPtr = std::shared_ptr<AdvancedIKSolver>;

} // namespace VirtualRobot
