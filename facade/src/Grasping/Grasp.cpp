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
    : name_(name), robotType_(robotType), eef_(eef), transformation_(poseInTCPCoordSystem),
      creationMethod_(creationMethod), quality_(quality), preshape_(eefPreshape)
{
}

Eigen::Matrix4f Grasp::getTcpPoseGlobal(const Eigen::Matrix4f& objectPose) const
{
    // Rigid inverse: exact for poses, unlike a general 4x4 inverse.
    return simox::math::toMatrix4f(simox::math::fromMatrix4f(objectPose) *
                                   simox::math::fromMatrix4f(transformation_).inverse());
}

Eigen::Matrix4f Grasp::getObjectTargetPoseGlobal(const Eigen::Matrix4f& tcpPose) const
{
    return tcpPose * transformation_;
}

Eigen::Matrix4f Grasp::getTargetPoseGlobal(const RobotPtr& robot) const
{
    THROW_VR_EXCEPTION_IF(!robot, "Grasp <" + name_ + ">: getTargetPoseGlobal with a null robot");
    THROW_VR_EXCEPTION_IF(robot->getType() != robotType_,
                          "Grasp <" + name_ + ">: expected a robot of type <" + robotType_ +
                              ">, got <" + robot->getType() + ">");
    const EndEffectorPtr eef = robot->getEndEffector(eef_);
    THROW_VR_EXCEPTION_IF(!eef, "Grasp <" + name_ + ">: robot <" + robot->getName() +
                                    "> has no end effector <" + eef_ + ">");
    return getObjectTargetPoseGlobal(eef->getTcp()->getGlobalPose());
}

GraspPtr Grasp::clone() const
{
    auto copy = std::make_shared<Grasp>(name_, robotType_, eef_, transformation_, creationMethod_,
                                        quality_, preshape_);
    copy->setConfiguration(configuration_);
    return copy;
}

std::string Grasp::toXML(int tabs) const
{
    const std::string t(static_cast<std::size_t>(std::max(tabs, 0)), '\t');
    std::ostringstream s;
    s.precision(9);
    s << t << "<Grasp name='" << name_ << "' quality='" << quality_ << "' Creation='"
      << creationMethod_ << "'";
    if (!preshape_.empty())
        s << " Preshape='" << preshape_ << "'";
    s << ">\n";
    s << t << "\t<Transform>\n" << t << "\t\t<Matrix4x4>\n";
    for (int r = 0; r < 4; ++r)
    {
        s << t << "\t\t\t<row" << r + 1;
        for (int c = 0; c < 4; ++c)
            s << " c" << c + 1 << "='" << transformation_(r, c) << "'";
        s << "/>\n";
    }
    s << t << "\t\t</Matrix4x4>\n" << t << "\t</Transform>\n";
    if (!configuration_.empty())
        s << RobotConfig::createXMLString(configuration_, name_, "", tabs + 1);
    s << t << "</Grasp>\n";
    return s.str();
}

void Grasp::print(bool printDecoration) const
{
    if (printDecoration)
        std::cout << "**** Grasp ****\n * Robot type: " << robotType_
                  << "\n * End effector: " << eef_ << "\n * Preshape: " << preshape_ << '\n';
    std::cout << " * Name: " << name_ << "\n * Creation method: " << creationMethod_
              << "\n * Quality: " << quality_ << "\n * Pose in TCP frame:\n"
              << transformation_ << '\n';
}

} // namespace VirtualRobot
