#pragma once

#include <GraspPlanning/ApproachMovementSurfaceNormal.h>
#include <GraspPlanning/GraspPlanner/GraspPlannerEvaluation.h>
#include <GraspPlanning/GraspQuality/GraspQualityMeasure.h>
#include <GraspPlanning/GraspStudio.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <simox/grasping/grasp_planner.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace GraspStudio
{

/// Simox's GenericGraspPlanner (the manual's 5.2, 5.3): approaches from the approach generator,
/// closing, rating with the quality measure; valid grasps are added to the grasp set. A facade
/// over simox::grasping::GraspPlanner: seeded (setSeed; each plan goes on where the last one
/// stopped), on setThreads threads.
class SIMOX_FACADE_EXPORT GenericGraspPlanner
{
  public:
    /// Throws VirtualRobotException for a null set, measure or approach, or a grasp set for
    /// another robot type or end effector.
    GenericGraspPlanner(VirtualRobot::GraspSetPtr graspSet, GraspQualityMeasurePtr graspQuality,
                        ApproachMovementSurfaceNormalPtr approach, float minQuality = 0.0f,
                        bool forceClosure = true);
    virtual ~GenericGraspPlanner();

    /// Plans up to nrGrasps grasps within timeOutMS milliseconds (0: no time limit, unlike
    /// Simox, where 0 returned at once; the attempts are limited to 1000 per grasp) and
    /// returns how many were added. With obstacles, a hand touching one is invalid.
    int plan(int nrGrasps, int timeOutMS = 0,
             VirtualRobot::SceneObjectSetPtr obstacles = VirtualRobot::SceneObjectSetPtr());

    /// The grasps added by the last plan().
    std::vector<VirtualRobot::GraspPtr> getPlannedGrasps() const { return planned_; }
    GraspPlannerEvaluation getEvaluation() const { return evaluation_; }
    VirtualRobot::GraspSetPtr getGraspSet() const { return graspSet_; }

    void setRetreatOnLowContacts(bool enable) { settings_.retreatOnLowContacts = enable; }
    void setVerbose(bool enable) { verbose_ = enable; }
    void setSeed(std::uint64_t seed);
    /// Threads evaluating candidates (0: one per core); the grasps do not depend on it.
    void setThreads(unsigned threads) { threads_ = threads; }

  private:
    VirtualRobot::GraspSetPtr graspSet_;
    GraspQualityMeasurePtr quality_;
    ApproachMovementSurfaceNormalPtr approach_;
    simox::grasping::GraspPlannerSettings settings_;
    std::uint64_t seed_ = 0;
    std::size_t nextAttempt_ = 0;
    unsigned threads_ = 1;
    bool verbose_ = false;
    std::vector<VirtualRobot::GraspPtr> planned_;
    GraspPlannerEvaluation evaluation_;
};

} // namespace GraspStudio
