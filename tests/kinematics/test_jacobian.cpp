// Analytic Jacobians against central finite differences of forward kinematics, row selection,
// several TCPs, pseudo-inverses and the task error.
#include "kinematics_test_support.hpp"

#include <simox/kinematics/differential_ik.hpp>
#include <simox/kinematics/pseudo_inverse.hpp>

namespace simox::test
{
namespace
{
namespace kin = kinematics;

// Central differences of the TCP pose: position (mm per unit) and the rotation vector of
// R(q+h) R(q-h)^T over 2h.
void expectJacobianMatchesFiniteDifferences(const std::string& file, const std::string& setName)
{
    const auto m = loadStructure(file);
    const model::NodeSetSpec* set = m->findNodeSet(setName);
    ASSERT_NE(set, nullptr) << setName;
    const kin::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    std::mt19937_64 random(42);
    Eigen::MatrixXd J(6, group.size());
    double worst = 0.0;
    for (int trial = 0; trial < 100; ++trial)
    {
        group.setValues(*m, data, randomConfiguration(group, random));
        kin::computeJacobian(*m, data, group, set->tcp, J);
        const Eigen::MatrixXd reference = finiteDifferenceJacobian(*m, data, group, set->tcp);
        // Position columns are up to ~1000 mm/rad: compare relative to the column scale.
        const double scale = std::max(1.0, reference.cwiseAbs().maxCoeff());
        const double error = (J - reference).cwiseAbs().maxCoeff() / scale;
        worst = std::max(worst, error);
        ASSERT_LT(error, 1e-6) << file << " trial " << trial << "\nanalytic\n" << J << "\nfd\n" << reference;
    }
    ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

// The chain update (axis-aligned joints by column mixing with the inline sin/cos) against a
// plain composition parent * local * AngleAxis(q, axis), also for angles of many turns.
void expectChainUpdateMatchesReference(const std::string& file, const std::string& setName)
{
    const auto m = loadStructure(file);
    const model::NodeSetSpec* set = m->findNodeSet(setName);
    ASSERT_NE(set, nullptr) << setName;
    const kin::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    data.enforceJointLimits = false;
    std::mt19937_64 random(9);
    std::uniform_real_distribution<double> angle(-40.0, 40.0);
    for (int trial = 0; trial < 200; ++trial)
    {
        Eigen::VectorXd q = randomConfiguration(group, random);
        if (trial % 2 == 1)
            for (Eigen::Index i = 0; i < q.size(); ++i)
                q[i] = angle(random);
        group.setValues(*m, data, q);
        for (std::size_t i = 0; i < m->numberOfNodes(); ++i)
        {
            const model::Node& node = m->nodes()[i];
            const Pose& parent = node.parent == model::kNoIndex ? data.basePose : data.globalPose(node.parent);
            const double value = node.jointIndex == model::kNoIndex ? 0.0 : data.q[node.jointIndex];
            const Pose reference = parent * node.localTransform * model::jointMotion(node.joint, value);
            ASSERT_LT((data.globalPose(static_cast<model::NodeIndex>(i)).matrix() - reference.matrix()).cwiseAbs().maxCoeff(),
                      1e-9)
                << file << " node " << node.name << " trial " << trial;
        }
    }
}

TEST(ChainUpdate, MatchesPlainCompositionOnTheDemoArm)
{
    expectChainUpdateMatchesReference(projectDataPath("robots/demo_arm/demo_arm.xml"), "Arm");
}

TEST(ChainUpdate, MatchesPlainCompositionOnPandaUr5AndArmar)
{
    const std::pair<std::string, std::string> robots[] = {
        {"bench/robots/panda.xml", "Arm"}, {"bench/robots/ur5.xml", "Arm"},
        {"data/simox/robots/ArmarIII/ArmarIII.xml", "TorsoRightArm"}};
    for (const auto& [file, set] : robots)
        SIMOX_REQUIRE_SHARED(file);
    for (const auto& [file, set] : robots)
        expectChainUpdateMatchesReference(sharedPath(file).string(), set);
}

TEST(Jacobian, PandaMatchesFiniteDifferences)
{
    SIMOX_REQUIRE_SHARED("bench/robots/panda.xml");
    expectJacobianMatchesFiniteDifferences(sharedPath("bench/robots/panda.xml").string(), "Arm");
}

TEST(Jacobian, Ur5MatchesFiniteDifferences)
{
    SIMOX_REQUIRE_SHARED("bench/robots/ur5.xml");
    expectJacobianMatchesFiniteDifferences(sharedPath("bench/robots/ur5.xml").string(), "Arm");
}

TEST(Jacobian, ArmarIIITorsoRightArmMatchesFiniteDifferences)
{
    SIMOX_REQUIRE_SHARED("data/simox/robots/ArmarIII/ArmarIII.xml");
    expectJacobianMatchesFiniteDifferences(sharedPath("data/simox/robots/ArmarIII/ArmarIII.xml").string(),
                                           "TorsoRightArm");
}

TEST(Jacobian, DemoArmMatchesFiniteDifferences)
{
    expectJacobianMatchesFiniteDifferences(projectDataPath("robots/demo_arm/demo_arm.xml"), "Arm");
}

// A chain built in code with a prismatic joint, tilted axes and a non-normalised direction.
std::shared_ptr<const model::RobotModel> prismaticChain()
{
    model::RobotModelBuilder builder("Test", "Test", "Base");
    auto add = [&](const std::string& name, model::JointType type, const Eigen::Vector3d& axis,
                   const Pose& local, const std::string& child) {
        model::RobotModelBuilder::NodeEntry e;
        e.node.name = name;
        e.node.localTransform = local;
        e.node.joint.type = type;
        e.node.joint.axis = axis;
        e.node.joint.limits = {-2.0, 2.0, false};
        if (type == model::JointType::Prismatic)
            e.node.joint.limits = {-100.0, 300.0, false};
        if (!child.empty())
            e.childNames.push_back(child);
        builder.addNode(e);
    };
    add("Base", model::JointType::Fixed, Eigen::Vector3d::UnitZ(), Pose::Identity(), "R1");
    add("R1", model::JointType::Revolute, Eigen::Vector3d(1, 2, 3).normalized(), math::translation(Eigen::Vector3d(0, 0, 100)), "P1");
    add("P1", model::JointType::Prismatic, Eigen::Vector3d(0.5, 0, 2), math::translation(Eigen::Vector3d(50, 0, 0)), "R2");
    add("R2", model::JointType::Revolute, Eigen::Vector3d::UnitY(),
        math::rotation(math::rpyToRotation(0.3, -0.2, 0.5)) * math::translation(Eigen::Vector3d(0, 80, 20)), "TCP");
    add("TCP", model::JointType::Fixed, Eigen::Vector3d::UnitZ(), math::translation(Eigen::Vector3d(10, 20, 30)), "");
    builder.addNodeSet({"Chain", {"R1", "P1", "R2"}, "Base", "TCP", "", 0, {}});
    return builder.build();
}

TEST(Jacobian, PrismaticAndTiltedAxesMatchFiniteDifferences)
{
    const auto m = prismaticChain();
    const model::NodeSetSpec* set = m->findNodeSet("Chain");
    const kin::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    std::mt19937_64 random(7);
    Eigen::MatrixXd J(6, 3);
    for (int trial = 0; trial < 100; ++trial)
    {
        group.setValues(*m, data, randomConfiguration(group, random));
        kin::computeJacobian(*m, data, group, set->tcp, J);
        const Eigen::MatrixXd reference = finiteDifferenceJacobian(*m, data, group, set->tcp);
        ASSERT_LT((J - reference).cwiseAbs().maxCoeff(), 1e-5) << J << "\n\n" << reference;
    }
    // The prismatic column is the world direction of the (unnormalised) axis, no rotation.
    EXPECT_NEAR(J.col(1).tail<3>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(J.col(1).head<3>().norm(), Eigen::Vector3d(0.5, 0, 2).norm(), 1e-9);
}

TEST(Jacobian, SelectionStacksRowsInSimoxOrderAndSeveralTcps)
{
    const auto m = loadStructure(projectDataPath("robots/demo_arm/demo_arm.xml"));
    const model::NodeSetSpec* set = m->findNodeSet("Arm");
    const kin::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    std::mt19937_64 random(3);
    group.setValues(*m, data, randomConfiguration(group, random));
    Eigen::MatrixXd full(6, group.size());
    kin::computeJacobian(*m, data, group, set->tcp, full);

    const model::NodeIndex elbow = m->findNode("Joint4");
    ASSERT_NE(elbow, model::kNoIndex);
    Eigen::MatrixXd elbowFull(6, group.size());
    kin::computeJacobian(*m, data, group, elbow, elbowFull);
    // Joints after Joint4 do not move it: their columns are zero.
    for (Eigen::Index c = 4; c < group.size(); ++c)
        EXPECT_EQ(elbowFull.col(c).norm(), 0.0) << "column " << c;

    kin::JacobianWorkspace ws;
    Eigen::MatrixXd stacked;
    kin::computeJacobian(*m, data, group, {{set->tcp, kin::Z}, {elbow, kin::X | kin::Orientation}}, ws, stacked);
    ASSERT_EQ(stacked.rows(), 1 + 4);
    EXPECT_TRUE(stacked.row(0).isApprox(full.row(2)));
    EXPECT_TRUE(stacked.row(1).isApprox(elbowFull.row(0)));
    EXPECT_TRUE(stacked.bottomRows(3).isApprox(elbowFull.bottomRows(3)));
    EXPECT_EQ(kin::selectedRowCount(kin::All), 6);
    EXPECT_EQ(kin::selectedRowCount(kin::Y | kin::Z), 2);

    // In a node's frame: rows rotated by that node's orientation.
    Eigen::MatrixXd local;
    kin::computeJacobian(*m, data, group, {{set->tcp, kin::All}}, ws, local, elbow);
    const Eigen::Matrix3d R = data.globalPose(elbow).linear();
    EXPECT_TRUE((R * local.topRows(3)).isApprox(full.topRows(3), 1e-9));
    EXPECT_TRUE((R * local.bottomRows(3)).isApprox(full.bottomRows(3), 1e-9));
}

TEST(PseudoInverse, MethodsMatchTheirFormulas)
{
    std::mt19937_64 random(5);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd J(6, 7);
    for (Eigen::Index i = 0; i < J.size(); ++i)
        J.data()[i] = normal(random);
    kin::PseudoInverse inverse;
    Eigen::MatrixXd svd, damped, transpose;
    inverse.compute(J, kin::InverseMethod::SVD, 0.0, svd);
    inverse.compute(J, kin::InverseMethod::SVDDamped, 0.0, damped);
    inverse.compute(J, kin::InverseMethod::Transpose, 0.0, transpose);
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(6, 6);
    EXPECT_LT((J * svd - I).norm(), 1e-9);                             // full row rank: right inverse
    EXPECT_LT((transpose - J.transpose() * (J * J.transpose()).inverse()).norm(), 1e-9);
    EXPECT_LT((svd - transpose).norm(), 1e-8);                         // the same for full rank
    // Damped: (J^T J + l^2 I)^-1 J^T with l = 0.1.
    const Eigen::MatrixXd dls = (J.transpose() * J + 0.01 * Eigen::MatrixXd::Identity(7, 7)).inverse() * J.transpose();
    EXPECT_LT((damped - dls).norm(), 1e-9);
    EXPECT_GT((J * damped - I).norm(), 1e-6); // damping leaves a residual

    // A rank-deficient matrix: SVD drops the zero singular value instead of blowing up.
    Eigen::MatrixXd singular = J;
    singular.row(5) = singular.row(4);
    inverse.compute(singular, kin::InverseMethod::SVD, 0.0, svd);
    EXPECT_TRUE(svd.allFinite());
    EXPECT_LT((singular * svd * singular - singular).norm(), 1e-9); // Moore-Penrose condition
}

TEST(TaskError, PositionDifferenceAndWorldRotationVector)
{
    const Pose current = math::translation(Eigen::Vector3d(10, 20, 30)) * math::rotation(math::rpyToRotation(0.1, 0.2, 0.3));
    const Eigen::Matrix3d delta = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 0.6, 0.8)).toRotationMatrix();
    Pose goal = current;
    goal.linear() = delta * current.linear(); // a world-frame rotation of 0.4 rad about (0, .6, .8)
    goal.translation() += Eigen::Vector3d(1, -2, 3);
    const kin::Vector6d e = kin::poseError(current, goal);
    EXPECT_TRUE(e.head<3>().isApprox(Eigen::Vector3d(1, -2, 3)));
    EXPECT_TRUE(e.tail<3>().isApprox(0.4 * Eigen::Vector3d(0, 0.6, 0.8), 1e-12));
    EXPECT_NEAR(kin::rotationAngle(current.linear(), goal.linear()), 0.4, 1e-12);
    // Near pi the angle stays accurate.
    const Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI - 1e-7, Eigen::Vector3d::UnitX()).toRotationMatrix();
    EXPECT_NEAR(kin::rotationAngle(Eigen::Matrix3d::Identity(), flip), M_PI - 1e-7, 1e-9);
}

} // namespace
} // namespace simox::test
