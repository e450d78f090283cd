#pragma once
// A grasp of an object by one end effector, as the engine keeps it; the facade's
// VirtualRobot::Grasp wraps one.

#include <simox/grasping/grasp_contact.hpp>
#include <simox/math/pose.hpp>

#include <string>
#include <utility>
#include <vector>

namespace simox::grasping
{

struct Grasp
{
    std::string name;
    std::string robotType;
    std::string endEffector;
    /// The object's pose in the TCP frame: inverse(G_tcp) * G_object.
    Pose objectInTcp = Pose::Identity();
    /// The preshape the hand started from ("" for none).
    std::string preshape;
    /// How the grasp was made, e.g. "Simox - GraspStudio - GraspWrenchSpace".
    std::string creationMethod;
    double quality = 0.0;
    bool forceClosure = false;
    /// Hand joint values of the closed grasp (node name, rad or mm).
    std::vector<std::pair<std::string, double>> configuration;
    /// The contacts of the closed hand, in the object's frame.
    std::vector<GraspContact> contacts;

    /// The TCP pose that realises the grasp for an object at `objectPose`.
    Pose tcpPose(const Pose& objectPose) const { return objectPose * objectInTcp.inverse(Eigen::Isometry); }
    /// The object pose reached from a TCP pose.
    Pose objectPose(const Pose& tcpPose) const { return tcpPose * objectInTcp; }
};

} // namespace simox::grasping
