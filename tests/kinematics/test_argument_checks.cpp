// Forward kinematics and the Jacobians refuse arguments of the wrong size on entry, saying what
// they expected and what they got; the rotation angle's one implementation.
#include "kinematics_test_support.hpp"

#include <simox/core/exception.hpp>
#include <simox/math/pose.hpp>

#include <string>

namespace simox::test
{
namespace
{

// Runs `call`, expects a simox::Exception whose message holds every part of `parts`.
template <class Call> void expectRefused(Call call, const std::vector<std::string>& parts)
{
    try
    {
        call();
        ADD_FAILURE() << "no exception; expected one saying '" << parts.front() << "'";
    }
    catch (const Exception& e)
    {
        for (const std::string& part : parts)
            EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
}

TEST(ArgumentChecks, ForwardKinematicsChecksQAndPoses)
{
    DemoArm arm;
    const int nq = arm.model->nq();
    model::RobotData data = arm.data;
    data.q = Eigen::VectorXd::Zero(nq - 2);
    expectRefused([&] { model::forwardKinematics(*arm.model, data); },
                  {"forwardKinematics", "data.q", "expected " + std::to_string(nq),
                   "got " + std::to_string(nq - 2)});
    data = arm.data;
    data.globalPoses.pop_back();
    expectRefused([&] { model::forwardKinematics(*arm.model, data); },
                  {"forwardKinematics", "data.globalPoses",
                   "expected " + std::to_string(arm.model->numberOfNodes()),
                   "got " + std::to_string(arm.model->numberOfNodes() - 1)});
    // A new data (no poses yet) gets its poses from the first call.
    model::RobotData fresh;
    fresh.q = arm.data.q;
    model::forwardKinematics(*arm.model, fresh);
    ASSERT_EQ(fresh.globalPoses.size(), arm.model->numberOfNodes());
    EXPECT_TRUE(fresh.globalPose(arm.set->tcp).isApprox(arm.data.globalPose(arm.set->tcp), 1e-12));
}

TEST(ArgumentChecks, SettingValuesChecksTheData)
{
    DemoArm arm;
    model::RobotData data = arm.data;
    data.q.resize(3);
    const Eigen::VectorXd values = Eigen::VectorXd::Zero(arm.group.size());
    expectRefused([&] { arm.group.setValues(*arm.model, data, values); },
                  {"JointGroup::setValues", "data.q", "expected " + std::to_string(arm.model->nq()),
                   "got 3"});
    expectRefused([&] { model::setJointValue(*arm.model, data, arm.set->nodes[0], 0.1); },
                  {"setJointValue", "data.q", "got 3"});
    expectRefused([&] { model::setJointValues(*arm.model, data, arm.set->nodes, values); },
                  {"setJointValues", "data.q", "got 3"});
    expectRefused([&] { model::updateSubtree(*arm.model, data, 0); },
                  {"updateSubtree", "data.q", "got 3"});
    data = arm.data;
    expectRefused([&] { arm.group.setValues(*arm.model, data, Eigen::VectorXd::Zero(2)); },
                  {"JointGroup::setValues", "values",
                   "expected " + std::to_string(arm.group.size()), "got 2"});
}

TEST(ArgumentChecks, JacobianChecksItsOutputAndData)
{
    DemoArm arm;
    const auto n = arm.group.size();
    Eigen::MatrixXd J(5, n);
    expectRefused(
        [&] { kinematics::computeJacobian(*arm.model, arm.data, arm.group, arm.set->tcp, J); },
        {"computeJacobian", "out.rows()", "expected 6", "got 5"});
    J.resize(6, n + 1);
    expectRefused(
        [&] { kinematics::computeJacobian(*arm.model, arm.data, arm.group, arm.set->tcp, J); },
        {"computeJacobian", "out.cols()", "expected " + std::to_string(n),
         "got " + std::to_string(n + 1)});
    J.resize(6, n);
    expectRefused([&] { kinematics::computeJacobian(*arm.model, arm.data, arm.group, 100000, J); },
                  {"computeJacobian", "node index 100000 out of range"});
    model::RobotData data = arm.data;
    data.globalPoses.resize(2);
    expectRefused([&]
                  { kinematics::computeJacobian(*arm.model, data, arm.group, arm.set->tcp, J); },
                  {"computeJacobian", "data.globalPoses", "got 2"});
    Eigen::MatrixXd P(6, n);
    expectRefused(
        [&]
        {
            kinematics::computePointJacobian(*arm.model, arm.data, arm.group, arm.set->tcp,
                                             Eigen::Vector3d::Zero(), P);
        },
        {"computePointJacobian", "out.rows()", "expected 3", "got 6"});
    kinematics::JacobianWorkspace workspace;
    Eigen::MatrixXd stacked;
    expectRefused(
        [&]
        {
            kinematics::computeJacobian(*arm.model, arm.data, arm.group,
                                        {{arm.set->tcp, kinematics::All}}, workspace, stacked,
                                        100000);
        },
        {"computeJacobian", "frame node index 100000"});
    // The right sizes pass.
    kinematics::computeJacobian(*arm.model, arm.data, arm.group, arm.set->tcp, J);
    EXPECT_GT(J.norm(), 0.0);
}

TEST(RotationAngle, OneImplementationAccurateAtBothEnds)
{
    const Eigen::Matrix3d a = math::rpyToRotation(0.3, -0.2, 1.1);
    for (double angle : {0.0, 1e-9, 1e-4, 0.4, 2.0, M_PI - 1e-7, M_PI})
    {
        const Eigen::Matrix3d b =
            a * Eigen::AngleAxisd(angle, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
        EXPECT_NEAR(math::rotationAngleBetween(a, b), angle, 1e-12) << angle;
        EXPECT_EQ(kinematics::rotationAngle(a, b), math::rotationAngleBetween(a, b));
        EXPECT_NEAR(math::rotationVector(a.transpose() * b).norm(), angle, 1e-9) << angle;
    }
    const Eigen::Vector3d w =
        math::rotationVector(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix());
    EXPECT_TRUE(w.isApprox(Eigen::Vector3d(0, 0.7, 0), 1e-12));
}

} // namespace
} // namespace simox::test
