#include <VirtualRobot/Nodes/RobotNodePrismatic.h>

namespace VirtualRobot
{

Eigen::Vector3f
RobotNodePrismatic::getJointTranslationDirection(const SceneObjectPtr& coordSystem) const
{
    // A translation does not rotate the frame: the node frame holds the direction unchanged.
    const Eigen::Vector3f global =
        getGlobalPose().block<3, 3>(0, 0) * getJointTranslationDirectionJointCoordSystem();
    if (!coordSystem)
        return global;
    return coordSystem->getGlobalPose().block<3, 3>(0, 0).transpose() * global;
}

Eigen::Vector3f RobotNodePrismatic::getJointTranslationDirectionJointCoordSystem() const
{
    return getModelNode().joint.axis.cast<float>();
}

} // namespace VirtualRobot
