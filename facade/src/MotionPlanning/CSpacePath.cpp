#include <MotionPlanning/CSpace/CSpace.h>
#include <MotionPlanning/CSpace/CSpacePath.h>

#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <algorithm>

namespace Saba
{

CSpacePath::CSpacePath(CSpacePtr cspace, const std::string& name)
    : cspace_(std::move(cspace)), name_(name)
{
    THROW_VR_EXCEPTION_IF(!cspace_, "CSpacePath: expected a CSpace, got null");
}

void CSpacePath::addPoint(const Eigen::VectorXf& config)
{
    THROW_VR_EXCEPTION_IF(config.size() != static_cast<Eigen::Index>(cspace_->getDimension()),
                          "CSpacePath::addPoint: expected " +
                              std::to_string(cspace_->getDimension()) + " values, got " +
                              std::to_string(config.size()));
    points_.push_back(config);
    states_.push_back(cspace_->toState(config));
}

const Eigen::VectorXf& CSpacePath::getPoint(unsigned int index) const
{
    THROW_VR_EXCEPTION_IF(index >= points_.size(),
                          "CSpacePath::getPoint: index " + std::to_string(index) + " of " +
                              std::to_string(points_.size()) + " points");
    return points_[index];
}

void CSpacePath::reverse()
{
    std::reverse(points_.begin(), points_.end());
    std::reverse(states_.begin(), states_.end());
}

CSpacePathPtr CSpacePath::clone() const { return std::make_shared<CSpacePath>(*this); }

simox::planning::Path CSpacePath::toEnginePath() const { return states_; }

CSpacePathPtr CSpacePath::fromEnginePath(CSpacePtr cspace, const simox::planning::Path& path,
                                         const std::string& name)
{
    auto result = std::make_shared<CSpacePath>(std::move(cspace), name);
    for (const simox::planning::State& state : path)
    {
        result->addPoint(state.cast<float>());
        result->states_.back() = state;
    }
    return result;
}

float CSpacePath::getLength(bool useWeights) const
{
    return static_cast<float>(simox::planning::pathLength(cspace_->spaceInformation()->space(),
                                                          toEnginePath(), useWeights));
}

Eigen::VectorXf CSpacePath::interpolate(float t) const
{
    THROW_VR_EXCEPTION_IF(points_.empty(), "CSpacePath::interpolate: the path is empty");
    return simox::planning::pathStateAt(cspace_->spaceInformation()->space(), toEnginePath(), t)
        .cast<float>();
}

VirtualRobot::TrajectoryPtr CSpacePath::createTrajectory(const std::string& name) const
{
    auto trajectory = std::make_shared<VirtualRobot::Trajectory>(cspace_->getRobotNodeSet(), name);
    for (const Eigen::VectorXf& point : points_)
        trajectory->addPoint(point);
    return trajectory;
}

} // namespace Saba
