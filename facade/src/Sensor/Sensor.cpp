#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Sensor/Sensor.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/Visualization/VisualizationNode.h>
#include <simox/math/pose.hpp>
#include <sstream>

namespace VirtualRobot
{

Sensor::Sensor(Robot& robot, simox::model::SensorSpec spec)
    : SceneObject(spec.name), robot_(&robot), spec_(std::move(spec))
{
    if (spec_.visualization.hasMesh())
        setVisualization(std::make_shared<VisualizationNode>(spec_.visualization.mesh, spec_.name));
}

Sensor::~Sensor()
{
    detachGeometry();
}

RobotNodePtr Sensor::getRobotNode() const
{
    return robot_->getRobotNodeAt(spec_.node);
}

Eigen::Matrix4f Sensor::getRobotNodeToSensorTransformation() const
{
    return simox::math::toMatrix4f(spec_.localTransform);
}

Eigen::Matrix4f Sensor::getGlobalPose() const
{
    return simox::math::toMatrix4f(robot_->data().globalPose(spec_.node) * spec_.localTransform);
}

void Sensor::setGlobalPose(const Eigen::Matrix4f& /*pose*/)
{
    throw VirtualRobotException("Sensor <" + getName() + ">: the pose follows its robot node <" +
                                robot_->model().node(spec_.node).name + ">");
}

std::string Sensor::toString() const
{
    std::ostringstream s;
    s << "Sensor <" << getName() << "> (" << simox::model::toString(spec_.type) << ") on node <"
      << robot_->model().node(spec_.node).name << ">";
    return s.str();
}

} // namespace VirtualRobot
