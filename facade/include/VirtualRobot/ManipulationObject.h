#pragma once

#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// An object that can be grasped: an obstacle with grasp sets per robot type and end effector.
class SIMOX_FACADE_EXPORT ManipulationObject : public Obstacle
{
  public:
    ManipulationObject(const std::string& name, VisualizationNodePtr visualization = {},
                       CollisionModelPtr collisionModel = {}, const Physics& physics = {});
    ~ManipulationObject() override;

    /// Adds a grasp set. Throws VirtualRobotException for null, a set already added, or a set
    /// with the name of one already added. Several sets per end effector are allowed.
    void addGraspSet(const GraspSetPtr& graspSet);
    bool removeGraspSet(const GraspSetPtr& graspSet);
    bool hasGraspSet(const GraspSetPtr& graspSet) const;
    bool hasGraspSet(const std::string& robotType, const std::string& eefName) const;
    /// The first set for the robot type and end effector; null when there is none.
    GraspSetPtr getGraspSet(const std::string& robotType, const std::string& eefName) const;
    GraspSetPtr getGraspSet(const EndEffectorPtr& eef) const;
    /// The set of that name; null when there is none.
    GraspSetPtr getGraspSet(const std::string& name) const;
    const std::vector<GraspSetPtr>& getGraspSets() const { return graspSets_; }
    /// The first grasp of that name in any set; null when there is none.
    GraspPtr getGrasp(const std::string& name) const;

    /// A copy at the same pose with its own geometry objects and copies of the grasp sets.
    ManipulationObjectPtr clone(const std::string& newName = "") const;

    std::string toString() const override;

  private:
    std::vector<GraspSetPtr> graspSets_;
};

} // namespace VirtualRobot
