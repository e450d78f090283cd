#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <algorithm>
#include <sstream>

namespace VirtualRobot
{

Trajectory::Trajectory(const RobotNodeSetPtr& rns, const std::string& name)
    : rns_(rns), name_(name), dimension_(rns ? rns->getSize() : 0)
{
    THROW_VR_EXCEPTION_IF(!rns, "Trajectory <" + name + ">: the node set is null");
}

std::string Trajectory::getRobotName() const
{
    return rns_->getRobot()->getName();
}

void Trajectory::addPoint(const Eigen::VectorXf& point)
{
    THROW_VR_EXCEPTION_IF(point.size() != static_cast<Eigen::Index>(dimension_),
                          "Trajectory <" + name_ + ">: addPoint expected " +
                              std::to_string(dimension_) + " values, got " +
                              std::to_string(point.size()));
    points_.push_back(point);
}

const Eigen::VectorXf& Trajectory::getPoint(unsigned int i) const
{
    THROW_VR_EXCEPTION_IF(i >= points_.size(), "Trajectory <" + name_ + ">: point " +
                                                   std::to_string(i) + " out of range (" +
                                                   std::to_string(points_.size()) + " points)");
    return points_[i];
}

Eigen::MatrixXf Trajectory::getAllPoints() const
{
    Eigen::MatrixXf result(dimension_, static_cast<Eigen::Index>(points_.size()));
    for (std::size_t i = 0; i < points_.size(); ++i)
        result.col(static_cast<Eigen::Index>(i)) = points_[i];
    return result;
}

float Trajectory::getLength() const
{
    float length = 0.0f;
    for (std::size_t i = 1; i < points_.size(); ++i)
        length += (points_[i] - points_[i - 1]).norm();
    return length;
}

void Trajectory::apply(unsigned int i) const
{
    rns_->setJointValues(getPoint(i));
}

TrajectoryPtr Trajectory::clone() const
{
    auto copy = std::make_shared<Trajectory>(rns_, name_);
    copy->points_ = points_;
    return copy;
}

std::string Trajectory::toXML(int tabs) const
{
    const std::string t(static_cast<std::size_t>(std::max(tabs, 0)), '\t');
    std::ostringstream s;
    s.precision(9);
    s << t << "<Trajectory Robot='" << rns_->getRobot()->getType() << "' RobotNodeSet='"
      << rns_->getName() << "' name='" << name_ << "' dim='" << dimension_ << "'>\n";
    for (std::size_t i = 0; i < points_.size(); ++i)
    {
        s << t << "\t<Point id='" << i << "'>\n";
        for (Eigen::Index k = 0; k < points_[i].size(); ++k)
            s << t << "\t\t<c value='" << points_[i][k] << "'/>\n";
        s << t << "\t</Point>\n";
    }
    s << t << "</Trajectory>\n";
    return s.str();
}

} // namespace VirtualRobot
