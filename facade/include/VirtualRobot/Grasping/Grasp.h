#pragma once

#include <Eigen/Core>
#include <VirtualRobot/VirtualRobot.h>
#include <map>
#include <VirtualRobot/export.h>
#include <simox/grasping/grasp.hpp>
#include <string>
#include <utility>

namespace VirtualRobot
{

/// A grasp of an object by one end effector of one robot type: the object's pose in the TCP
/// frame, T = G_tcp⁻¹ · G_object (spec §7), plus how it was made and how good it is. A thin
/// wrapper of the engine's simox::grasping::Grasp (which also keeps the contacts).
class SIMOX_FACADE_EXPORT Grasp
{
  public:
    Grasp(const std::string& name, const std::string& robotType, const std::string& eef,
          const Eigen::Matrix4f& poseInTCPCoordSystem, const std::string& creationMethod = "",
          float quality = 0.0f, const std::string& eefPreshape = "");
    explicit Grasp(simox::grasping::Grasp grasp) : grasp_(std::move(grasp)) {}

    const std::string& getName() const { return grasp_.name; }
    void setName(const std::string& name) { grasp_.name = name; }
    const std::string& getRobotType() const { return grasp_.robotType; }
    const std::string& getEefName() const { return grasp_.endEffector; }
    const std::string& getCreationMethod() const { return grasp_.creationMethod; }
    float getQuality() const { return static_cast<float>(grasp_.quality); }
    void setQuality(float quality) { grasp_.quality = quality; }
    const std::string& getPreshapeName() const { return grasp_.preshape; }
    void setPreshape(const std::string& preshapeName) { grasp_.preshape = preshapeName; }

    /// T: the object's pose in the TCP frame.
    Eigen::Matrix4f getTransformation() const;
    void setTransformation(const Eigen::Matrix4f& tcpToObject);

    /// The engine's grasp (double precision, contacts, force closure).
    const simox::grasping::Grasp& grasp() const { return grasp_; }
    simox::grasping::Grasp& grasp() { return grasp_; }

    /// The TCP pose that realises the grasp for an object at `objectPose`: objectPose · T⁻¹.
    Eigen::Matrix4f getTcpPoseGlobal(const Eigen::Matrix4f& objectPose) const;
    /// The object pose reached from a TCP pose: tcpPose · T.
    Eigen::Matrix4f getObjectTargetPoseGlobal(const Eigen::Matrix4f& tcpPose) const;
    /// The object pose for the robot's current configuration: G_tcp(robot's eef) · T.
    /// Throws VirtualRobotException for a robot of another type or without the end effector.
    Eigen::Matrix4f getTargetPoseGlobal(const RobotPtr& robot) const;

    /// Hand joint values for this grasp (node name -> rad).
    std::map<std::string, float> getConfiguration() const;
    void setConfiguration(const std::map<std::string, float>& configuration);

    GraspPtr clone() const;
    /// <Grasp name quality Creation [Preshape]> with <Transform><Matrix4x4> (rows c1..c4) and an
    /// optional <Configuration> in radians (spec §7).
    std::string toXML(int tabs = 0) const;
    void print(bool printDecoration = true) const;

  private:
    simox::grasping::Grasp grasp_;
};

} // namespace VirtualRobot
