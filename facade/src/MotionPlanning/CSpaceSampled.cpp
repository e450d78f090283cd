#include <MotionPlanning/CSpace/CSpacePath.h>
#include <MotionPlanning/CSpace/CSpaceSampled.h>

#include <VirtualRobot/VirtualRobotException.h>

#include <simox/planning/path.hpp>

#include <cmath>

namespace Saba
{

CSpaceSampled::CSpaceSampled(VirtualRobot::RobotPtr robot,
                             VirtualRobot::CDManagerPtr collisionManager,
                             VirtualRobot::RobotNodeSetPtr robotNodes, unsigned int maxConfigs,
                             unsigned int randomSeed)
    : CSpace(std::move(robot), std::move(collisionManager), std::move(robotNodes), maxConfigs,
             randomSeed)
{
}

void CSpaceSampled::setSamplingSize(float size)
{
    THROW_VR_EXCEPTION_IF(!(size > 0.0f) || !std::isfinite(size),
                          "CSpaceSampled::setSamplingSize: expected a size > 0, got " +
                              std::to_string(size));
    samplingSize_ = size;
}

void CSpaceSampled::setSamplingSizeDCD(float size)
{
    THROW_VR_EXCEPTION_IF(!(size > 0.0f) || !std::isfinite(size),
                          "CSpaceSampled::setSamplingSizeDCD: expected a size > 0, got " +
                              std::to_string(size));
    samplingSizeDcd_ = size;
    invalidate();
}

bool CSpaceSampled::isPathValid(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2) const
{
    const auto information = spaceInformation();
    if (q1.size() != q2.size() || q1.size() != information->space().dimension())
        return false;
    return information->checkMotion(toState(q1), toState(q2));
}

CSpacePathPtr CSpaceSampled::createPath(const Eigen::VectorXf& q1, const Eigen::VectorXf& q2)
{
    const auto information = spaceInformation();
    information->space().checkSize(toState(q1), "CSpaceSampled::createPath");
    information->space().checkSize(toState(q2), "CSpaceSampled::createPath");
    return CSpacePath::fromEnginePath(
        shared_from_this(),
        simox::planning::densifyPath(information->space(), {toState(q1), toState(q2)},
                                     samplingSize_));
}

CSpacePathPtr CSpaceSampled::createPathUntilInvalid(const Eigen::VectorXf& q1,
                                                    const Eigen::VectorXf& q2,
                                                    float& storeAddedLength)
{
    const auto information = spaceInformation();
    information->space().checkSize(toState(q1), "CSpaceSampled::createPathUntilInvalid");
    information->space().checkSize(toState(q2), "CSpaceSampled::createPathUntilInvalid");
    const simox::planning::MotionProgress progress =
        information->walkMotion(toState(q1), toState(q2));
    storeAddedLength = static_cast<float>(progress.fraction);
    return CSpacePath::fromEnginePath(
        shared_from_this(),
        simox::planning::densifyPath(information->space(), {toState(q1), progress.lastValid},
                                     samplingSize_));
}

} // namespace Saba
