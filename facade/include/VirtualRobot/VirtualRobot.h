#pragma once
// The manual's API (namespace VirtualRobot): forward declarations and the `XxxPtr` aliases.
// Include the class headers (VirtualRobot/Robot.h, ...) for the definitions.

#include <memory>
#include <simox/core/export.hpp>

namespace VirtualRobot
{

class Robot;
class RobotNode;
class RobotNodeRevolute;
class RobotNodePrismatic;
class RobotNodeFixed;
class RobotNodeSet;
class RobotConfig;
class EndEffector;
class EndEffectorActor;
class SceneObject;
class SceneObjectSet;
class Obstacle;
class ManipulationObject;
class Grasp;
class GraspSet;
class Scene;
class Sensor;
class PositionSensor;
class CameraSensor;
class ForceTorqueSensor;
class ContactSensor;
class Trajectory;
class CollisionModel;
class CollisionChecker;
class CDManager;
class VisualizationNode;
class Visualization;
class RuntimeEnvironment;
struct Physics;

using RobotPtr = std::shared_ptr<Robot>;
using RobotWeakPtr = std::weak_ptr<Robot>;
using RobotNodePtr = std::shared_ptr<RobotNode>;
using RobotNodeWeakPtr = std::weak_ptr<RobotNode>;
using RobotNodeRevolutePtr = std::shared_ptr<RobotNodeRevolute>;
using RobotNodePrismaticPtr = std::shared_ptr<RobotNodePrismatic>;
using RobotNodeFixedPtr = std::shared_ptr<RobotNodeFixed>;
using RobotNodeSetPtr = std::shared_ptr<RobotNodeSet>;
using RobotConfigPtr = std::shared_ptr<RobotConfig>;
using EndEffectorPtr = std::shared_ptr<EndEffector>;
using EndEffectorActorPtr = std::shared_ptr<EndEffectorActor>;
using SceneObjectPtr = std::shared_ptr<SceneObject>;
using SceneObjectWeakPtr = std::weak_ptr<SceneObject>;
using SceneObjectSetPtr = std::shared_ptr<SceneObjectSet>;
using ObstaclePtr = std::shared_ptr<Obstacle>;
using ManipulationObjectPtr = std::shared_ptr<ManipulationObject>;
using GraspPtr = std::shared_ptr<Grasp>;
using GraspSetPtr = std::shared_ptr<GraspSet>;
using ScenePtr = std::shared_ptr<Scene>;
using SensorPtr = std::shared_ptr<Sensor>;
using PositionSensorPtr = std::shared_ptr<PositionSensor>;
using CameraSensorPtr = std::shared_ptr<CameraSensor>;
using ForceTorqueSensorPtr = std::shared_ptr<ForceTorqueSensor>;
using ContactSensorPtr = std::shared_ptr<ContactSensor>;
using TrajectoryPtr = std::shared_ptr<Trajectory>;
using CollisionModelPtr = std::shared_ptr<CollisionModel>;
using CollisionCheckerPtr = std::shared_ptr<CollisionChecker>;
using CDManagerPtr = std::shared_ptr<CDManager>;
using VisualizationNodePtr = std::shared_ptr<VisualizationNode>;
using VisualizationPtr = std::shared_ptr<Visualization>;

} // namespace VirtualRobot
