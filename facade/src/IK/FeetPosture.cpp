#include <VirtualRobot/IK/FeetPosture.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <iostream>

namespace VirtualRobot
{

FeetPosture::FeetPosture(RobotNodeSetPtr leftLeg, RobotNodeSetPtr rightLeg,
                         const Eigen::Matrix4f& transformationLeftToRightFoot, RobotNodePtr baseNode,
                         RobotNodePtr leftTCP, RobotNodePtr rightTCP, RobotNodeSetPtr rnsLeft2RightFoot)
    : leftLeg_(std::move(leftLeg)), rightLeg_(std::move(rightLeg)), rnsLeft2RightFoot_(std::move(rnsLeft2RightFoot)),
      leftTCP_(std::move(leftTCP)), rightTCP_(std::move(rightTCP)), baseNode_(std::move(baseNode)),
      leftToRight_(transformationLeftToRightFoot)
{
    THROW_VR_EXCEPTION_IF(!leftLeg_ || !rightLeg_, "FeetPosture: both legs are required");
    if (!leftTCP_)
        leftTCP_ = leftLeg_->getTCP();
    if (!rightTCP_)
        rightTCP_ = rightLeg_->getTCP();
    THROW_VR_EXCEPTION_IF(!leftTCP_ || !rightTCP_, "FeetPosture: the legs have no TCP");
}

FeetPosture::FeetPosture(RobotNodeSetPtr leftLeg, RobotNodeSetPtr rightLeg, RobotNodePtr leftTCP,
                         RobotNodePtr rightTCP, RobotNodePtr baseNode, RobotNodeSetPtr rnsLeft2RightFoot)
    : FeetPosture(std::move(leftLeg), std::move(rightLeg), Eigen::Matrix4f::Identity(), std::move(baseNode),
                  std::move(leftTCP), std::move(rightTCP), std::move(rnsLeft2RightFoot))
{
    leftToRight_ = getCurrentTransformationLeftToRightFoot();
}

Eigen::Matrix4f FeetPosture::getCurrentTransformationLeftToRightFoot() const
{
    return leftTCP_->toLocalCoordinateSystem(rightTCP_->getGlobalPose());
}

void FeetPosture::setCollisionCheck(RobotNodeSetPtr leftColModel, RobotNodeSetPtr rightColModel)
{
    leftCol_ = std::move(leftColModel);
    rightCol_ = std::move(rightColModel);
}

void FeetPosture::print() const
{
    std::cout << "FeetPosture: left leg " << leftLeg_->getName() << " (TCP " << leftTCP_->getName()
              << "), right leg " << rightLeg_->getName() << " (TCP " << rightTCP_->getName() << ")";
    if (baseNode_)
        std::cout << ", base " << baseNode_->getName();
    std::cout << "\nleft to right foot:\n" << leftToRight_ << std::endl;
}

} // namespace VirtualRobot
