#pragma once

#include <GraspPlanning/GraspStudio.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <simox/collision/collision_world.hpp>
#include <simox/grasping/surface_normal_approach.hpp>

#include <Eigen/Core>

#include <memory>
#include <random>
#include <string>

namespace GraspStudio
{

/// Grasp hypotheses from the object's surface (Simox's ApproachMovementSurfaceNormal, the
/// manual's 5.2): the end effector's robot is cloned (getEEFRobotClone), and each new approach
/// puts the clone's grasp centre point on a random surface point, facing into the object, backed
/// off until the open hand is free. The object's pose is read when the approach is made.
/// A facade over simox::grasping::SurfaceNormalApproach.
class SIMOX_FACADE_EXPORT ApproachMovementSurfaceNormal
{
  public:
    /// Throws VirtualRobotException for a null object or end effector, an object without a
    /// collision model, or an unknown preshape.
    ApproachMovementSurfaceNormal(VirtualRobot::SceneObjectPtr object,
                                  VirtualRobot::EndEffectorPtr eef,
                                  const std::string& graspPreshape = "",
                                  float maxRandDist = 0.0f, bool usefaceAreaDistribution = false);
    virtual ~ApproachMovementSurfaceNormal();

    /// The robot the hypotheses move (a clone of the end effector's robot).
    VirtualRobot::RobotPtr getEEFRobotClone() const { return clone_; }
    /// The end effector of the clone.
    VirtualRobot::EndEffectorPtr getEEF() const;
    VirtualRobot::EndEffectorPtr getEEFOriginal() const { return eef_; }
    VirtualRobot::SceneObjectPtr getObject() const { return object_; }
    const std::string& getGraspPreshape() const { return settings_.preshape; }

    /// Moves the clone to a new random approach; returns its TCP pose (the preshape's TCP
    /// when it names one). When no free pose was found the clone keeps its last pose.
    Eigen::Matrix4f createNewApproachPose();
    /// The direction the hand moved towards the object in the last approach (global).
    Eigen::Vector3f getApproachDirGlobal() const { return approachDir_.cast<float>(); }
    /// Opens the clone's hand (the preshape, or the opening limits).
    void openHand();
    /// The seed of the random approaches.
    void setSeed(std::uint64_t seed) { random_.seed(seed); }

    /// The engine approach over the clone and the object (obstacles: the planner's).
    simox::grasping::SurfaceNormalApproach
    engineApproach(const std::vector<VirtualRobot::SceneObjectPtr>& obstacles = {}) const;

  private:
    VirtualRobot::SceneObjectPtr object_;
    VirtualRobot::EndEffectorPtr eef_;
    VirtualRobot::RobotPtr clone_;
    simox::grasping::SurfaceNormalApproachSettings settings_;
    std::mt19937_64 random_;
    Eigen::Vector3d approachDir_ = Eigen::Vector3d::UnitZ();
};

} // namespace GraspStudio
