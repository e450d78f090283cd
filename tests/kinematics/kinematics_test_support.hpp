#pragma once
// Robots, random configurations and pose helpers shared by the kinematics tests.

#include <VirtualRobot/XML/RobotIO.h>

#include <simox/kinematics/jacobian.hpp>
#include <simox/model/kinematics.hpp>

#include "shared_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

namespace simox::test
{

inline std::string projectDataPath(const std::string& relative)
{
    return std::string(SIMOX_PROJECT_DATA_DIR) + "/" + relative;
}

inline std::shared_ptr<const model::RobotModel> loadStructure(const std::string& file)
{
    VirtualRobot::RobotIO::LoadOptions options;
    options.description = VirtualRobot::RobotIO::eStructure;
    options.warnings = [](const Warning&) {};
    return VirtualRobot::RobotIO::loadRobotModel(file, options);
}

/// The project's demo arm (data/robots/demo_arm) with its "Arm" node set as a joint group and a
/// data at the initial configuration.
struct DemoArm
{
    std::shared_ptr<const model::RobotModel> model =
        loadStructure(projectDataPath("robots/demo_arm/demo_arm.xml"));
    const model::NodeSetSpec* set = model->findNodeSet("Arm");
    kinematics::JointGroup group{*model, set->nodes};
    model::RobotData data{*model};

    /// The TCP pose at q (from the initial configuration of the other joints).
    Pose forward(const Eigen::VectorXd& q) const
    {
        model::RobotData d = data;
        group.setValues(*model, d, q);
        return d.globalPose(set->tcp);
    }
};

/// Uniform values within the limits of the group's joints.
inline Eigen::VectorXd randomConfiguration(const kinematics::JointGroup& group, std::mt19937_64& random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Eigen::VectorXd q(group.size());
    for (Eigen::Index i = 0; i < group.size(); ++i)
        q[i] = group.lo[i] + (group.hi[i] - group.lo[i]) * unit(random);
    return q;
}

} // namespace simox::test
