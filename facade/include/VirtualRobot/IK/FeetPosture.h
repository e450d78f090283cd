#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <memory>
#include <VirtualRobot/export.h>

namespace VirtualRobot
{

/// A biped's two legs, their foot TCPs and the pose of the right foot in the left foot's frame
/// (manual 3.2.9): the description stance and CoM computations work with.
class SIMOX_FACADE_EXPORT FeetPosture
{
  public:
    /// Simox's form: the left-to-right transform is given. The TCPs default to the legs' TCPs.
    FeetPosture(RobotNodeSetPtr leftLeg, RobotNodeSetPtr rightLeg, const Eigen::Matrix4f& transformationLeftToRightFoot,
                RobotNodePtr baseNode, RobotNodePtr leftTCP = {}, RobotNodePtr rightTCP = {},
                RobotNodeSetPtr rnsLeft2RightFoot = {});
    /// The left-to-right transform is measured from the robot's current pose.
    FeetPosture(RobotNodeSetPtr leftLeg, RobotNodeSetPtr rightLeg, RobotNodePtr leftTCP, RobotNodePtr rightTCP,
                RobotNodePtr baseNode, RobotNodeSetPtr rnsLeft2RightFoot = {});

    RobotNodeSetPtr getLeftLeg() const { return leftLeg_; }
    RobotNodeSetPtr getRightLeg() const { return rightLeg_; }
    RobotNodePtr getLeftTCP() const { return leftTCP_; }
    RobotNodePtr getRightTCP() const { return rightTCP_; }
    RobotNodePtr getBaseNode() const { return baseNode_; }
    /// A chain from the left to the right foot (null unless given).
    RobotNodeSetPtr getRNSLeft2RightFoot() const { return rnsLeft2RightFoot_; }

    /// The right TCP's pose in the left TCP's frame (the stored one).
    Eigen::Matrix4f getTransformationLeftToRightFoot() const { return leftToRight_; }
    void setTransformationLeftToRightFoot(const Eigen::Matrix4f& t) { leftToRight_ = t; }
    /// The same transform measured in the robot's current pose.
    Eigen::Matrix4f getCurrentTransformationLeftToRightFoot() const;

    /// Collision models of the feet (for a SupportPolygon), optional.
    void setCollisionCheck(RobotNodeSetPtr leftColModel, RobotNodeSetPtr rightColModel);
    RobotNodeSetPtr getLeftLegCol() const { return leftCol_; }
    RobotNodeSetPtr getRightLegCol() const { return rightCol_; }

    void print() const;

  protected:
    RobotNodeSetPtr leftLeg_, rightLeg_, rnsLeft2RightFoot_, leftCol_, rightCol_;
    RobotNodePtr leftTCP_, rightTCP_, baseNode_;
    Eigen::Matrix4f leftToRight_ = Eigen::Matrix4f::Identity();
};

using FeetPosturePtr = std::shared_ptr<FeetPosture>;

} // namespace VirtualRobot
