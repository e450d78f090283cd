#pragma once
// What the viewer shows: one robot, object or scene file, loaded through the facade.

#include "view_settings.hpp"

#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/VirtualRobot.h>
#include <simox/visualization/draw_list.hpp>

#include <memory>
#include <string>
#include <vector>

namespace simox::viewer
{

enum class ModelKind
{
    Robot,
    ManipulationObject,
    Obstacle,
    Scene
};

/// A grasp set of a manipulation object, as the grasp panel lists them.
struct GraspSetEntry
{
    VirtualRobot::ManipulationObjectPtr object;
    VirtualRobot::GraspSetPtr graspSet;
    /// "Cup: DemoHandGrasps (DemoArm/Hand)"
    std::string label() const;
};

/// The robots and objects of one file. A scene keeps its robots and objects; a robot or object
/// file gives one of them.
class LoadedModel
{
  public:
    /// Detects the file kind (robot, manipulation object, obstacle, scene) and loads it. Throws
    /// VirtualRobotException (`FILE:LINE: message`) when the file is missing or invalid.
    static std::unique_ptr<LoadedModel> load(const std::string& file);

    ModelKind kind() const { return kind_; }
    const std::string& file() const { return file_; }
    /// The scene of a scene file; null for a robot or object file.
    const VirtualRobot::ScenePtr& scene() const { return scene_; }
    /// The scene's name, or the robot's or object's.
    std::string name() const;

    const std::vector<VirtualRobot::RobotPtr>& robots() const { return robots_; }
    /// Obstacles that are not manipulation objects.
    const std::vector<VirtualRobot::ObstaclePtr>& obstacles() const { return obstacles_; }
    const std::vector<VirtualRobot::ManipulationObjectPtr>& manipulationObjects() const
    {
        return objects_;
    }
    /// Everything an end effector may close on: all obstacles and manipulation objects.
    std::vector<VirtualRobot::SceneObjectPtr> closingObstacles() const;

    /// Every grasp set of every manipulation object, in object order.
    std::vector<GraspSetEntry> graspSets() const;
    /// The loaded end effector a grasp set is made for (robot type and name); null when none.
    VirtualRobot::EndEffectorPtr endEffectorFor(const VirtualRobot::GraspSet& graspSet) const;

    /// Sets a joint of the first robot that has a node `nodeName`; throws VirtualRobotException
    /// naming the node (and the robots searched) when none has it.
    void setJointValue(const std::string& nodeName, float value);

    /// What the view shows for `settings`: robots, objects, the chosen grasp sets (TCP frames,
    /// and the hand at each grasp when asked and its end effector is loaded).
    simox::visualization::DrawList draw(const ViewSettings& settings) const;

  private:
    ModelKind kind_ = ModelKind::Robot;
    std::string file_;
    VirtualRobot::ScenePtr scene_;
    std::vector<VirtualRobot::RobotPtr> robots_;
    std::vector<VirtualRobot::ObstaclePtr> obstacles_;
    std::vector<VirtualRobot::ManipulationObjectPtr> objects_;
};

} // namespace simox::viewer
