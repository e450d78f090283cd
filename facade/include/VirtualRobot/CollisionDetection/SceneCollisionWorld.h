#pragma once
// The engine's collision world (simox::collision::CollisionWorld) made from the manual's objects:
// a robot with its current joint state, a scene, obstacles.

#include <VirtualRobot/VirtualRobot.h>
#include <simox/collision/collision_world.hpp>
#include <VirtualRobot/export.h>

#include <memory>
#include <string>
#include <vector>

namespace VirtualRobot
{

/// `robot`'s links (queried with a RobotData of its model), and `obstacles` fixed at their
/// current poses. Objects without collision geometry are left out.
SIMOX_FACADE_EXPORT simox::collision::CollisionWorldPtr
buildCollisionWorld(const Robot& robot,
                    std::shared_ptr<const simox::collision::CollisionBackend> backend,
                    const std::vector<SceneObjectPtr>& obstacles = {},
                    const simox::collision::CollisionWorldOptions& options = {});

/// The scene's robot named `robotName` (the first robot when empty; none when the scene has
/// none) moves; every other robot's links at their current poses and the obstacles are fixed;
/// the manipulation objects are movable objects at their current poses (object slots in scene
/// order). Body names of other robots' links read "ROBOT/NODE".
SIMOX_FACADE_EXPORT simox::collision::CollisionWorldPtr buildCollisionWorld(
    const Scene& scene, std::shared_ptr<const simox::collision::CollisionBackend> backend,
    const std::string& robotName = "", const simox::collision::CollisionWorldOptions& options = {});

} // namespace VirtualRobot
