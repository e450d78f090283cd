#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>
#include <string>
#include <utility>
#include <vector>

namespace VirtualRobot
{

/// A collection of robots (with named configurations), obstacles, manipulation objects,
/// object sets and trajectories (<Scene>).
class SIMOX_FACADE_EXPORT Scene
{
  public:
    explicit Scene(const std::string& name);

    const std::string& getName() const { return name_; }

    /// Robots are looked up by name, then by type. Adding one twice does nothing.
    void addRobot(const RobotPtr& robot);
    bool removeRobot(const RobotPtr& robot);
    bool hasRobot(const RobotPtr& robot) const;
    bool hasRobot(const std::string& name) const;
    /// The robot with that name, else the first of that type; null when none matches.
    RobotPtr getRobot(const std::string& name) const;
    const std::vector<RobotPtr>& getRobots() const { return robots_; }

    /// Registers a configuration for `robot` (replaces one of the same name).
    void addRobotConfig(const RobotPtr& robot, const RobotConfigPtr& config);
    std::vector<RobotConfigPtr> getRobotConfigs(const RobotPtr& robot) const;
    /// Null when the robot (by name, then type) or the configuration is unknown.
    RobotConfigPtr getRobotConfig(const std::string& robotName, const std::string& name) const;

    void addObstacle(const ObstaclePtr& obstacle);
    bool removeObstacle(const ObstaclePtr& obstacle);
    bool hasObstacle(const std::string& name) const;
    ObstaclePtr getObstacle(const std::string& name) const;
    const std::vector<ObstaclePtr>& getObstacles() const { return obstacles_; }

    void addManipulationObject(const ManipulationObjectPtr& object);
    bool removeManipulationObject(const ManipulationObjectPtr& object);
    bool hasManipulationObject(const std::string& name) const;
    ManipulationObjectPtr getManipulationObject(const std::string& name) const;
    const std::vector<ManipulationObjectPtr>& getManipulationObjects() const
    {
        return manipulationObjects_;
    }

    void addSceneObjectSet(const SceneObjectSetPtr& set);
    bool hasSceneObjectSet(const std::string& name) const;
    SceneObjectSetPtr getSceneObjectSet(const std::string& name) const;
    const std::vector<SceneObjectSetPtr>& getSceneObjectSets() const { return sceneObjectSets_; }

    void addTrajectory(const TrajectoryPtr& trajectory);
    bool hasTrajectory(const std::string& name) const;
    TrajectoryPtr getTrajectory(const std::string& name) const;
    const std::vector<TrajectoryPtr>& getTrajectories() const { return trajectories_; }
    /// The trajectories of the robot with that name (or type).
    std::vector<TrajectoryPtr> getTrajectories(const std::string& robotName) const;

    std::string toString() const;
    void print() const;

  private:
    std::string name_;
    std::vector<RobotPtr> robots_;
    std::vector<std::pair<RobotPtr, std::vector<RobotConfigPtr>>> robotConfigs_;
    std::vector<ObstaclePtr> obstacles_;
    std::vector<ManipulationObjectPtr> manipulationObjects_;
    std::vector<SceneObjectSetPtr> sceneObjectSets_;
    std::vector<TrajectoryPtr> trajectories_;
};

} // namespace VirtualRobot
