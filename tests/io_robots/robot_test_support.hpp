#pragma once
// Helpers shared by the robot I/O tests: loading quietly, setting joints by name, comparing poses.

#include <VirtualRobot/XML/RobotIO.h>

#include <simox/model/kinematics.hpp>
#include <simox/model/robot_data.hpp>

#include <simox/core/exception.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <string>
#include <vector>

namespace simox::test
{

/// Loads a robot model, collecting warnings instead of printing them.
inline std::shared_ptr<const model::RobotModel> loadQuietly(const std::string& file,
                                                             std::vector<Warning>* warnings = nullptr,
                                                             VirtualRobot::RobotIO::RobotDescription mode =
                                                                 VirtualRobot::RobotIO::eFull)
{
    static thread_local std::vector<Warning> ignored;
    VirtualRobot::RobotIO::LoadOptions options;
    options.description = mode;
    options.warnings = collectingWarningSink(warnings ? *warnings : ignored);
    return VirtualRobot::RobotIO::loadRobotModel(file, options);
}

inline model::NodeIndex nodeOrFail(const model::RobotModel& m, const std::string& name)
{
    const model::NodeIndex i = m.findNode(name);
    EXPECT_NE(i, model::kNoIndex) << "no node " << name << " in " << m.filename();
    return i;
}

/// Largest difference of translation (mm) and rotation (rad) between two poses.
struct PoseDifference
{
    double translation;
    double rotation;
};

inline PoseDifference difference(const Pose& a, const Pose& b)
{
    return {(a.translation() - b.translation()).norm(), math::rotationAngleBetween(a.linear(), b.linear())};
}

} // namespace simox::test
