#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <simox/math/pose.hpp>

namespace VirtualRobot
{

namespace
{

const std::shared_ptr<const simox::geometry::TriMesh>* meshOf(const SceneObjectPtr& object)
{
    if (!object || !object->getCollisionModel())
        return nullptr;
    const auto& mesh = object->getCollisionModel()->getTriMeshModel();
    return mesh && !mesh->empty() ? &mesh : nullptr;
}

void addFixed(simox::collision::CollisionWorldBuilder& builder, const SceneObjectPtr& object,
              const std::string& name)
{
    if (const auto* mesh = meshOf(object))
        builder.addObstacle(name, *mesh, simox::math::fromMatrix4f(object->getGlobalPose()));
}

/// Another robot's links, fixed where its joint state puts them.
void addFixedRobot(simox::collision::CollisionWorldBuilder& builder, const Robot& robot)
{
    const simox::model::RobotModel& model = robot.model();
    for (std::size_t i = 0; i < model.numberOfNodes(); ++i)
    {
        const simox::model::Node& node = model.nodes()[i];
        if (node.collision.hasMesh())
            builder.addObstacle(robot.getName() + "/" + node.name, node.collision.mesh,
                                robot.data().globalPose(static_cast<simox::model::NodeIndex>(i)));
    }
}

} // namespace

simox::collision::CollisionWorldPtr
buildCollisionWorld(const Robot& robot,
                    std::shared_ptr<const simox::collision::CollisionBackend> backend,
                    const std::vector<SceneObjectPtr>& obstacles,
                    const simox::collision::CollisionWorldOptions& options)
{
    simox::collision::CollisionWorldBuilder builder(std::move(backend), options);
    builder.setRobot(robot.modelPtr());
    for (const SceneObjectPtr& obstacle : obstacles)
        if (obstacle)
            addFixed(builder, obstacle, obstacle->getName());
    return builder.build();
}

simox::collision::CollisionWorldPtr buildCollisionWorld(
    const Scene& scene, std::shared_ptr<const simox::collision::CollisionBackend> backend,
    const std::string& robotName, const simox::collision::CollisionWorldOptions& options)
{
    simox::collision::CollisionWorldBuilder builder(std::move(backend), options);
    RobotPtr moving;
    if (!robotName.empty())
    {
        moving = scene.getRobot(robotName);
        if (!moving)
            throw VirtualRobotException("buildCollisionWorld: scene '" + scene.getName() +
                                        "' has no robot '" + robotName + "'");
    }
    else if (!scene.getRobots().empty())
        moving = scene.getRobots().front();
    if (moving)
        builder.setRobot(moving->modelPtr());
    for (const RobotPtr& robot : scene.getRobots())
        if (robot && robot != moving)
            addFixedRobot(builder, *robot);
    for (const ObstaclePtr& obstacle : scene.getObstacles())
        addFixed(builder, obstacle, obstacle->getName());
    for (const ManipulationObjectPtr& object : scene.getManipulationObjects())
        if (const auto* mesh = meshOf(object))
            builder.addObject(object->getName(), *mesh,
                              simox::math::fromMatrix4f(object->getGlobalPose()));
    return builder.build();
}

} // namespace VirtualRobot
