#include <VirtualRobot/Nodes/RobotNodeRevolute.h>

namespace VirtualRobot
{

Eigen::Vector3f RobotNodeRevolute::getJointRotationAxis(const SceneObjectPtr& coordSystem) const
{
    // The rotation leaves its axis fixed, so the node frame (after the motion) holds it unchanged.
    const Eigen::Vector3f global =
        getGlobalPose().block<3, 3>(0, 0) * getJointRotationAxisInJointCoordSystem();
    if (!coordSystem)
        return global;
    return coordSystem->getGlobalPose().block<3, 3>(0, 0).transpose() * global;
}

Eigen::Vector3f RobotNodeRevolute::getJointRotationAxisInJointCoordSystem() const
{
    return getModelNode().joint.axis.cast<float>();
}

} // namespace VirtualRobot
