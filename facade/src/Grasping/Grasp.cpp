#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <iostream>
#include <simox/math/pose.hpp>
#include <sstream>

namespace VirtualRobot
{

Grasp::Grasp(const std::string& name, const std::string& robotType, const std::string& eef,
             const Eigen::Matrix4f& poseInTCPCoordSystem, const std::string& creationMethod,
             float quality, const std::string& eefPreshape)
{
    grasp_.name = name;
    grasp_.robotType = robotType;
    grasp_.endEffector = eef;
    grasp_.objectInTcp = simox::math::fromMatrix4f(poseInTCPCoordSystem);
    grasp_.creationMethod = creationMethod;
    grasp_.quality = quality;
    grasp_.preshape = eefPreshape;
}

Eigen::Matrix4f Grasp::getTransformation() const
{
    return simox::math::toMatrix4f(grasp_.objectInTcp);
}

void Grasp::setTransformation(const Eigen::Matrix4f& tcpToObject)
{
    grasp_.objectInTcp = simox::math::fromMatrix4f(tcpToObject);
}

std::map<std::string, float> Grasp::getConfiguration() const
{
    std::map<std::string, float> result;
    for (const auto& [node, value] : grasp_.configuration)
        result[node] = static_cast<float>(value);
    return result;
}

void Grasp::setConfiguration(const std::map<std::string, float>& configuration)
{
    grasp_.configuration.clear();
    for (const auto& [node, value] : configuration)
        grasp_.configuration.emplace_back(node, value);
}

Eigen::Matrix4f Grasp::getTcpPoseGlobal(const Eigen::Matrix4f& objectPose) const
{
    // Rigid inverse: exact for poses, unlike a general 4x4 inverse.
    return simox::math::toMatrix4f(grasp_.tcpPose(simox::math::fromMatrix4f(objectPose)));
}

Eigen::Matrix4f Grasp::getObjectTargetPoseGlobal(const Eigen::Matrix4f& tcpPose) const
{
    return tcpPose * getTransformation();
}

Eigen::Matrix4f Grasp::getTargetPoseGlobal(const RobotPtr& robot) const
{
    const std::string& name = grasp_.name;
    THROW_VR_EXCEPTION_IF(!robot, "Grasp <" + name + ">: getTargetPoseGlobal with a null robot");
    THROW_VR_EXCEPTION_IF(robot->getType() != grasp_.robotType,
                          "Grasp <" + name + ">: expected a robot of type <" + grasp_.robotType +
                              ">, got <" + robot->getType() + ">");
    const EndEffectorPtr eef = robot->getEndEffector(grasp_.endEffector);
    THROW_VR_EXCEPTION_IF(!eef, "Grasp <" + name + ">: robot <" + robot->getName() +
                                    "> has no end effector <" + grasp_.endEffector + ">");
    return getObjectTargetPoseGlobal(eef->getTcp()->getGlobalPose());
}

GraspPtr Grasp::clone() const
{
    return std::make_shared<Grasp>(grasp_);
}

std::string Grasp::toXML(int tabs) const
{
    const std::string t(static_cast<std::size_t>(std::max(tabs, 0)), '\t');
    std::ostringstream s;
    s.precision(9);
    const Eigen::Matrix4f transformation = getTransformation();
    s << t << "<Grasp name='" << grasp_.name << "' quality='" << getQuality() << "' Creation='"
      << grasp_.creationMethod << "'";
    if (!grasp_.preshape.empty())
        s << " Preshape='" << grasp_.preshape << "'";
    s << ">\n";
    s << t << "\t<Transform>\n" << t << "\t\t<Matrix4x4>\n";
    for (int r = 0; r < 4; ++r)
    {
        s << t << "\t\t\t<row" << r + 1;
        for (int c = 0; c < 4; ++c)
            s << " c" << c + 1 << "='" << transformation(r, c) << "'";
        s << "/>\n";
    }
    s << t << "\t\t</Matrix4x4>\n" << t << "\t</Transform>\n";
    if (!grasp_.configuration.empty())
        s << RobotConfig::createXMLString(getConfiguration(), grasp_.name, "", tabs + 1);
    s << t << "</Grasp>\n";
    return s.str();
}

void Grasp::print(bool printDecoration) const
{
    if (printDecoration)
        std::cout << "**** Grasp ****\n * Robot type: " << grasp_.robotType
                  << "\n * End effector: " << grasp_.endEffector
                  << "\n * Preshape: " << grasp_.preshape << '\n';
    std::cout << " * Name: " << grasp_.name << "\n * Creation method: " << grasp_.creationMethod
              << "\n * Quality: " << grasp_.quality << "\n * Pose in TCP frame:\n"
              << getTransformation() << '\n';
}

} // namespace VirtualRobot
