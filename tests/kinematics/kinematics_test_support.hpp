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

/// The Jacobian of `tcp` by central differences of the group's values (h = 1e-6): position
/// differences and the rotation vector of the orientation difference, the analytic Jacobians' reference.
inline Eigen::MatrixXd finiteDifferenceJacobian(const model::RobotModel& m, model::RobotData data,
                                                const kinematics::JointGroup& group, model::NodeIndex tcp)
{
    constexpr double h = 1e-6;
    data.enforceJointLimits = false;
    Eigen::VectorXd q;
    group.getValues(data, q);
    Eigen::MatrixXd J(6, group.size());
    for (Eigen::Index i = 0; i < group.size(); ++i)
    {
        Eigen::VectorXd plus = q, minus = q;
        plus[i] += h;
        minus[i] -= h;
        group.setValues(m, data, plus);
        const Pose pPlus = data.globalPose(tcp);
        group.setValues(m, data, minus);
        const Pose pMinus = data.globalPose(tcp);
        J.col(i).head<3>() = (pPlus.translation() - pMinus.translation()) / (2 * h);
        const Eigen::AngleAxisd w(Eigen::Matrix3d(pPlus.linear() * pMinus.linear().transpose()));
        J.col(i).tail<3>() = w.axis() * w.angle() / (2 * h);
    }
    return J;
}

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
