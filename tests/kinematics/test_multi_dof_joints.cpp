// Planar, spherical and free joints (issue 16): their configuration layout (nq) and degrees of
// freedom (nv), FK against hand-computed poses, the Jacobian of their chart against central
// differences, IK through them, and refused values.
#include "kinematics_test_support.hpp"

#include <simox/core/exception.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/math/pose.hpp>
#include <simox/model/joint_configuration.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/model/random_configuration.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using namespace simox;
namespace kin = simox::kinematics;

// world -> Float (free) -> Slide (planar, normal x) -> Arm (revolute z) -> Wrist (spherical) -> TCP.
std::shared_ptr<const model::RobotModel> multiDofChain()
{
    model::RobotModelBuilder builder("MultiDof", "MultiDof", "World");
    auto add = [&](const std::string& name, model::JointType type, const Eigen::Vector3d& axis, const Pose& local,
                   const std::string& child) {
        model::RobotModelBuilder::NodeEntry e;
        e.node.name = name;
        e.node.localTransform = local;
        e.node.joint.type = type;
        e.node.joint.axis = axis;
        e.node.joint.limits = model::isMultiDof(type) ? model::JointLimits{0, 0, false} : model::JointLimits{-2.5, 2.5, false};
        if (!child.empty())
            e.childNames.push_back(child);
        builder.addNode(e);
    };
    add("World", model::JointType::Fixed, Eigen::Vector3d::UnitZ(), Pose::Identity(), "Float");
    add("Float", model::JointType::Free, Eigen::Vector3d::UnitZ(), math::translation(Eigen::Vector3d(0, 0, 500)), "Slide");
    add("Slide", model::JointType::Planar, Eigen::Vector3d::UnitX(),
        math::translation(Eigen::Vector3d(100, 0, 0)) * math::rotation(math::rpyToRotation(0.2, 0.1, -0.3)), "Arm");
    add("Arm", model::JointType::Revolute, Eigen::Vector3d::UnitZ(), math::translation(Eigen::Vector3d(0, 200, 0)), "Wrist");
    add("Wrist", model::JointType::Spherical, Eigen::Vector3d::UnitZ(), math::translation(Eigen::Vector3d(300, 0, 0)), "TCP");
    add("TCP", model::JointType::Fixed, Eigen::Vector3d::UnitZ(), math::translation(Eigen::Vector3d(0, 0, 80)), "");
    builder.addNodeSet({"All", {"Float", "Slide", "Arm", "Wrist"}, "World", "TCP", "", 0, {}});
    return builder.build();
}

Eigen::Quaterniond randomRotation(std::mt19937_64& random)
{
    std::normal_distribution<double> n(0.0, 1.0);
    return Eigen::Quaterniond(n(random), n(random), n(random), n(random)).normalized();
}

TEST(MultiDofJoints, SizesAndIndices)
{
    const auto m = multiDofChain();
    EXPECT_EQ(m->numberOfJoints(), 4);
    EXPECT_EQ(m->nq(), 7 + 3 + 1 + 4);
    EXPECT_EQ(m->nv(), 6 + 3 + 1 + 3);
    EXPECT_TRUE(m->hasMultiDofJoints());
    EXPECT_EQ(m->node(m->findNode("Float")).jointIndex, 0);
    EXPECT_EQ(m->node(m->findNode("Slide")).jointIndex, 7);
    EXPECT_EQ(m->node(m->findNode("Arm")).jointIndex, 10);
    EXPECT_EQ(m->node(m->findNode("Wrist")).jointIndex, 11);
    EXPECT_EQ(m->node(m->findNode("Wrist")).velocityIndex, 10);
    // At rest: identity quaternions (w first), zero translations and angles.
    const model::RobotData data(*m);
    Eigen::VectorXd rest = Eigen::VectorXd::Zero(15);
    rest[3] = 1.0, rest[11] = 1.0;
    EXPECT_EQ(data.q, rest);
    const kin::JointGroup group(*m, m->findNodeSet("All")->nodes);
    EXPECT_EQ(group.size(), m->nv());
    EXPECT_EQ(group.column, (std::vector<Eigen::Index>{0, 6, 9, 10}));
}

TEST(MultiDofJoints, ForwardKinematicsByHand)
{
    const auto m = multiDofChain();
    model::RobotData data(*m);
    const Eigen::Quaterniond body(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
    const Eigen::Quaterniond wrist(Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.3, 0.4, -1).normalized()));
    Eigen::VectorXd q(15);
    q << 10, -20, 30, body.w(), body.x(), body.y(), body.z(), // free: translation, quaternion w x y z
        40, -50, 0.6,                                         // planar (normal x): y, z, angle about x
        0.9,                                                  // revolute
        wrist.w(), wrist.x(), wrist.y(), wrist.z();
    model::setJointValues(*m, data, m->findNodeSet("All")->nodes, q);
    // By hand. Planar with normal x: the plane's basis is e1 = y, e2 = z.
    const Eigen::Isometry3d floatPose = Eigen::Translation3d(0, 0, 500) * Eigen::Translation3d(10, -20, 30) * body;
    const Eigen::Isometry3d slidePose = floatPose * Eigen::Translation3d(100, 0, 0) *
                                        Eigen::Isometry3d(math::rpyToRotation(0.2, 0.1, -0.3)) *
                                        Eigen::Translation3d(0, 40, -50) * Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX());
    const Eigen::Isometry3d armPose = slidePose * Eigen::Translation3d(0, 200, 0) * Eigen::AngleAxisd(0.9, Eigen::Vector3d::UnitZ());
    const Eigen::Isometry3d wristPose = armPose * Eigen::Translation3d(300, 0, 0) * wrist;
    const Eigen::Isometry3d tcp = wristPose * Eigen::Translation3d(0, 0, 80);
    EXPECT_TRUE(data.globalPose(m->findNode("Float")).matrix().isApprox(floatPose.matrix(), 1e-12));
    EXPECT_TRUE(data.globalPose(m->findNode("Slide")).matrix().isApprox(slidePose.matrix(), 1e-12));
    EXPECT_TRUE(data.globalPose(m->findNode("TCP")).matrix().isApprox(tcp.matrix(), 1e-12))
        << data.globalPose(m->findNode("TCP")).matrix() << "\n\n" << tcp.matrix();
    // A full FK pass from q gives the same poses as the incremental update.
    model::RobotData again = data;
    model::forwardKinematics(*m, again);
    for (std::size_t i = 0; i < m->numberOfNodes(); ++i)
        EXPECT_TRUE(again.globalPoses[i].matrix().isApprox(data.globalPoses[i].matrix(), 1e-14));
}

TEST(MultiDofJoints, PlanarBasisIsRightHanded)
{
    Eigen::Vector3d e1, e2;
    model::planarBasis(Eigen::Vector3d::UnitZ(), e1, e2);
    EXPECT_EQ(e1, Eigen::Vector3d::UnitX());
    EXPECT_EQ(e2, Eigen::Vector3d::UnitY());
    const Eigen::Vector3d tilted = Eigen::Vector3d(0.3, -0.8, 0.5).normalized();
    model::planarBasis(tilted, e1, e2);
    EXPECT_NEAR(e1.dot(tilted), 0.0, 1e-15);
    EXPECT_NEAR(e1.norm(), 1.0, 1e-15);
    EXPECT_TRUE(e1.cross(e2).isApprox(tilted, 1e-15));
}

TEST(MultiDofJoints, ChartRoundTrip)
{
    std::mt19937_64 random(3);
    const model::JointType free = model::JointType::Free;
    for (int trial = 0; trial < 200; ++trial)
    {
        const Eigen::Quaterniond r = randomRotation(random);
        const double q[7] = {1.5, -2.0, 3.0, r.w(), r.x(), r.y(), r.z()};
        double chart[6], back[7];
        model::configurationToChart(free, q, chart);
        EXPECT_LE(Eigen::Map<const Eigen::Vector3d>(chart + 3).norm(), M_PI + 1e-12);
        model::chartToConfiguration(free, chart, back);
        EXPECT_EQ(back[0], 1.5);
        EXPECT_NEAR(std::abs(model::quaternionOf(back + 3).dot(r)), 1.0, 1e-12); // q and -q are one rotation
    }
}

// Position and rotation-vector differences of the TCP pose against the analytic Jacobian.
TEST(MultiDofJoints, JacobianMatchesCentralDifferences)
{
    const auto m = multiDofChain();
    const model::NodeSetSpec* set = m->findNodeSet("All");
    const kin::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    std::mt19937_64 random(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Eigen::MatrixXd J(6, group.size());
    for (int trial = 0; trial < 50; ++trial)
    {
        Eigen::VectorXd values(group.size());
        for (Eigen::Index i = 0; i < values.size(); ++i)
            values[i] = (i < 3 ? 200.0 : 1.5) * u(random); // rotation vectors up to ~2.6 rad
        group.setValues(*m, data, values);
        kin::computeJacobian(*m, data, group, set->tcp, J);
        const Eigen::MatrixXd numeric = simox::test::finiteDifferenceJacobian(*m, data, group, set->tcp);
        EXPECT_LT((J - numeric).cwiseAbs().maxCoeff(), 1e-5) << "trial " << trial << "\n" << J << "\n\n" << numeric;
    }
    // Columns of a joint that does not move the frame are zero: the Float node's own pose.
    Eigen::MatrixXd atFloat(6, group.size());
    kin::computeJacobian(*m, data, group, m->findNode("Float"), atFloat);
    EXPECT_EQ(atFloat.rightCols(group.size() - 6).cwiseAbs().maxCoeff(), 0.0);
}

TEST(MultiDofJoints, GroupValuesRoundTripAndWrap)
{
    const auto m = multiDofChain();
    const kin::JointGroup group(*m, m->findNodeSet("All")->nodes);
    model::RobotData data(*m);
    std::mt19937_64 random(5);
    Eigen::VectorXd q;
    model::randomConfiguration(*m, random, q);
    model::setJointValues(*m, data, m->findNodeSet("All")->nodes,
                          Eigen::VectorXd(q.segment(0, 15))); // node order is q order here
    Eigen::VectorXd values;
    group.getValues(data, values);
    model::RobotData again(*m);
    group.setValues(*m, again, values);
    for (std::size_t i = 0; i < m->numberOfNodes(); ++i)
        EXPECT_TRUE(again.globalPoses[i].matrix().isApprox(data.globalPoses[i].matrix(), 1e-12));
    // A rotation vector beyond pi is wrapped to the same rotation (angle 2 pi - 4 = 2.28 the other way).
    Eigen::VectorXd long_ = values;
    long_.segment<3>(3) = Eigen::Vector3d(0, 0, 4.0);
    group.clampToLimits(long_);
    EXPECT_TRUE(long_.segment<3>(3).isApprox(Eigen::Vector3d(0, 0, 4.0 - 2 * M_PI), 1e-12));
    EXPECT_TRUE(group.withinLimits(long_));
    // Translations of the free joint have no bounds.
    long_[0] = 1e7;
    group.clampToLimits(long_);
    EXPECT_EQ(long_[0], 1e7);
}

TEST(MultiDofJoints, RandomQuaternionsAreUnit)
{
    const auto m = multiDofChain();
    std::mt19937_64 random(9);
    for (int trial = 0; trial < 100; ++trial)
    {
        Eigen::VectorXd q;
        model::randomConfiguration(*m, random, q);
        EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-12);
        EXPECT_NEAR(q.segment<4>(11).norm(), 1.0, 1e-12);
        EXPECT_EQ(q.head<3>(), Eigen::Vector3d::Zero()); // no bounds to sample translations in
    }
}

TEST(MultiDofJoints, IkMovesTheFloatingBase)
{
    const auto m = multiDofChain();
    const model::NodeSetSpec* set = m->findNodeSet("All");
    const kin::JointGroup group(*m, set->nodes);
    model::RobotData data(*m);
    std::mt19937_64 random(21);
    ik::JacobianIkSolver solver;
    // Undamped: turning the base while its translation keeps the TCP in place moves the TCP's
    // orientation 1 rad per ~lever (mm) of chart, a singular value of about 1/500 that the default
    // damping of 0.1 would all but cancel (the orientation error would stall).
    solver.method = kin::InverseMethod::SVD;
    int solved = 0;
    for (int trial = 0; trial < 20; ++trial)
    {
        // A reachable target: the TCP at a random configuration of the chain whose base moved up to
        // 100 mm and turned up to 0.6 rad (farther, the unweighted least-norm steps of this solver
        // turn the base rather than move it, mm against rad, and run into the arm's limits).
        model::RobotData target(*m);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        Eigen::VectorXd values(group.size());
        for (Eigen::Index i = 0; i < values.size(); ++i)
            values[i] = i < 3 ? 100.0 * u(random) : i < 6 ? 0.35 * u(random) : 2.0 * u(random);
        group.setValues(*m, target, values);
        ik::IkProblem problem = ik::makeIkProblem(*m, data, *set, target.globalPose(set->tcp));
        EXPECT_EQ(problem.dof, static_cast<std::size_t>(m->nv()));
        problem.positionTolerance = 0.1;
        problem.orientationTolerance = 1e-3;
        problem.maxIterations = 4000;
        problem.maxRestarts = 10; // a step into the revolute joint's limit ends an attempt early
        const ik::IkResult result = solver.solve(problem);
        if (!result.success)
        {
            ADD_FAILURE() << "trial " << trial << ": " << result.positionError << " mm, " << result.orientationError
                          << " rad after " << result.iterations << " iterations: " << result.message;
            continue;
        }
        ++solved;
        model::RobotData check(*m);
        group.setValues(*m, check, result.q);
        EXPECT_LT((check.globalPose(set->tcp).translation() - target.globalPose(set->tcp).translation()).norm(), 0.1);
        EXPECT_LT(kin::rotationAngle(check.globalPose(set->tcp).linear(), target.globalPose(set->tcp).linear()), 1e-3);
    }
    EXPECT_EQ(solved, 20); // the free joint alone reaches every pose
}

TEST(MultiDofJoints, RefusedValuesChangeNothing)
{
    const auto m = multiDofChain();
    model::RobotData data(*m);
    const model::NodeIndex wrist = m->findNode("Wrist");
    EXPECT_THROW(model::setJointValue(*m, data, wrist, 0.5), simox::Exception); // four values, not one
    const model::RobotData before = data;
    try
    {
        model::setJointConfiguration(*m, data, wrist, Eigen::Vector4d::Zero());
        FAIL() << "a zero quaternion was accepted";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("Wrist"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("zero"), std::string::npos) << e.what();
    }
    EXPECT_THROW(model::setJointConfiguration(*m, data, wrist, Eigen::Vector4d(1, NAN, 0, 0)), simox::Exception);
    EXPECT_THROW(model::setJointConfiguration(*m, data, wrist, Eigen::Vector3d(1, 0, 0)), simox::Exception); // size
    // setJointValues checks every value before it writes: a bad quaternion at the end leaves the free joint alone.
    Eigen::VectorXd q = Eigen::VectorXd::Zero(15);
    q[3] = 1.0, q[0] = 55.0;
    EXPECT_THROW(model::setJointValues(*m, data, m->findNodeSet("All")->nodes, q), simox::Exception);
    EXPECT_EQ(data.q, before.q);
    // A non-unit quaternion is normalised.
    model::setJointConfiguration(*m, data, wrist, Eigen::Vector4d(2, 0, 0, 0));
    EXPECT_EQ(data.q.segment<4>(11), Eigen::Vector4d(1, 0, 0, 0));
}

TEST(MultiDofJoints, PropagationsBetweenMultiDofJointsAreRefused)
{
    model::RobotModelBuilder builder("P", "P", "A");
    model::RobotModelBuilder::NodeEntry a, b;
    a.node.name = "A";
    a.node.joint.type = model::JointType::Spherical;
    a.node.joint.propagations.push_back({"B", model::kNoIndex, 1.0});
    a.childNames.push_back("B");
    b.node.name = "B";
    b.node.joint.type = model::JointType::Revolute;
    builder.addNode(a);
    builder.addNode(b);
    try
    {
        builder.build();
        FAIL() << "a propagation from a spherical joint was accepted";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot propagate"), std::string::npos) << e.what();
    }
}

} // namespace
