#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <map>
#include <VirtualRobot/export.h>
#include <string>

namespace VirtualRobot
{

/// A grasp of an object by one end effector of one robot type: the object's pose in the TCP
/// frame, T = G_tcp⁻¹ · G_object (spec §7), plus how it was made and how good it is.
class SIMOX_FACADE_EXPORT Grasp
{
  public:
    Grasp(const std::string& name, const std::string& robotType, const std::string& eef,
          const Eigen::Matrix4f& poseInTCPCoordSystem, const std::string& creationMethod = "",
          float quality = 0.0f, const std::string& eefPreshape = "");

    const std::string& getName() const { return name_; }
    void setName(const std::string& name) { name_ = name; }
    const std::string& getRobotType() const { return robotType_; }
    const std::string& getEefName() const { return eef_; }
    const std::string& getCreationMethod() const { return creationMethod_; }
    float getQuality() const { return quality_; }
    void setQuality(float quality) { quality_ = quality; }
    const std::string& getPreshapeName() const { return preshape_; }
    void setPreshape(const std::string& preshapeName) { preshape_ = preshapeName; }

    /// T: the object's pose in the TCP frame.
    const Eigen::Matrix4f& getTransformation() const { return transformation_; }
    void setTransformation(const Eigen::Matrix4f& tcpToObject) { transformation_ = tcpToObject; }

    /// The TCP pose that realises the grasp for an object at `objectPose`: objectPose · T⁻¹.
    Eigen::Matrix4f getTcpPoseGlobal(const Eigen::Matrix4f& objectPose) const;
    /// The object pose reached from a TCP pose: tcpPose · T.
    Eigen::Matrix4f getObjectTargetPoseGlobal(const Eigen::Matrix4f& tcpPose) const;
    /// The object pose for the robot's current configuration: G_tcp(robot's eef) · T.
    /// Throws VirtualRobotException for a robot of another type or without the end effector.
    Eigen::Matrix4f getTargetPoseGlobal(const RobotPtr& robot) const;

    /// Hand joint values for this grasp (node name -> rad).
    const std::map<std::string, float>& getConfiguration() const { return configuration_; }
    void setConfiguration(const std::map<std::string, float>& configuration)
    {
        configuration_ = configuration;
    }

    GraspPtr clone() const;
    /// <Grasp name quality Creation [Preshape]> with <Transform><Matrix4x4> (rows c1..c4) and an
    /// optional <Configuration> in radians (spec §7).
    std::string toXML(int tabs = 0) const;
    void print(bool printDecoration = true) const;

  private:
    std::string name_;
    std::string robotType_;
    std::string eef_;
    Eigen::Matrix4f transformation_;
    std::string creationMethod_;
    float quality_;
    std::string preshape_;
    std::map<std::string, float> configuration_;
};

} // namespace VirtualRobot
