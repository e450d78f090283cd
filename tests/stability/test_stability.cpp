// Stability computations (manual 3.2.9; spec/simox-algorithms.md 1.7, 1.8) on the project's biped
// (data/robots/biped/biped.xml). Expected values are computed by hand from the model's numbers:
// masses pelvis 8, torso 16, thighs 2 x 6, shanks 2 x 6 / 2, feet 2 x 1.2 kg (44.4 kg); soles
// x in [-80, 140], y in [50, 150] (left) and [-150, -50] (right), at z = 0 when standing straight.
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/IK/CoMIK.h>
#include <VirtualRobot/IK/FeetPosture.h>
#include <VirtualRobot/IK/SupportPolygon.h>
#include <VirtualRobot/MathTools.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{
using namespace VirtualRobot;

const float kTotalMass = 44.4f;
// Standing CoM: x = (8 * -20 + 2.4 * 30) / 44.4, z = (8*930 + 16*1230 + 12*700 + 6*300 + 2.4*15) / 44.4.
const Eigen::Vector3f kStandingCoM(-88.0f / 44.4f, 0.0f, 37356.0f / 44.4f);

RobotPtr loadBiped()
{
    return RobotIO::loadRobot(std::string(SIMOX_PROJECT_DATA_DIR) + "/robots/biped/biped.xml",
                              RobotIO::eCollisionModel);
}

/// Every expected corner is a hull vertex (within tol) and the hull has no others.
void expectHull(const MathTools::ConvexHull2DPtr& hull, const std::vector<Eigen::Vector2f>& corners, float tol = 1e-3f)
{
    ASSERT_TRUE(hull);
    ASSERT_EQ(hull->vertices.size(), corners.size());
    for (const Eigen::Vector2f& c : corners)
    {
        bool found = false;
        for (const Eigen::Vector2f& v : hull->vertices)
        {
            if ((v - c).norm() < tol)
            {
                found = true;
            }
        }
        EXPECT_TRUE(found) << "corner " << c.transpose() << " missing";
    }
}

const std::vector<Eigen::Vector2f> kBothFeet{{-80, -150}, {140, -150}, {140, 150}, {-80, 150}};
const std::vector<Eigen::Vector2f> kLeftFoot{{-80, 50}, {140, 50}, {140, 150}, {-80, 150}};

TEST(Stability, StandingCoMFromMasses)
{
    RobotPtr robot = loadBiped();
    EXPECT_NEAR(robot->getMass(), kTotalMass, 1e-4f);
    EXPECT_NEAR(robot->getRobotNodeSet("Bodies")->getMass(), kTotalMass, 1e-4f);
    EXPECT_TRUE(robot->getCoMGlobal().isApprox(kStandingCoM, 1e-5f)) << robot->getCoMGlobal().transpose();
    EXPECT_TRUE(robot->getRobotNodeSet("Bodies")->getCoM().isApprox(kStandingCoM, 1e-5f));
    // the sole centres
    EXPECT_TRUE(robot->getRobotNode("LeftTCP")->getGlobalPosition().isApprox(Eigen::Vector3f(30, 100, 0)));
    EXPECT_TRUE(robot->getRobotNode("RightTCP")->getGlobalPosition().isApprox(Eigen::Vector3f(30, -100, 0)));
}

TEST(Stability, SupportPolygonOfBothFeet)
{
    RobotPtr robot = loadBiped();
    SupportPolygon sp(robot->getRobotNodeSet("FeetColModel"));
    EXPECT_FALSE(sp.getSupportPolygon2D());
    const MathTools::ConvexHull2DPtr hull = sp.updateSupportPolygon(5.0f);
    EXPECT_EQ(sp.getContacts().size(), 8u); // the four sole corners of each foot box
    expectHull(hull, kBothFeet);
    EXPECT_TRUE(MathTools::getConvexHullCenter(hull).isApprox(Eigen::Vector2f(30, 0), 1e-5f));

    const Eigen::Vector2f com = kStandingCoM.head<2>();
    EXPECT_TRUE(sp.isStable(com));
    // nearest edge: x = -80 (78.018 mm); the centre (30, 0) is 110 mm from x = -80 and x = 140
    EXPECT_NEAR(sp.getStabilityIndex(robot->getRobotNodeSet("Bodies")), (kStandingCoM.x() + 80.0f) / 110.0f, 1e-5f);
    EXPECT_NEAR(sp.getStabilityIndex(Eigen::Vector2f(30, 0)), 1.0f, 1e-6f);
    EXPECT_EQ(sp.getStabilityIndex(Eigen::Vector2f(150, 0)), 0.0f);

    // 1 mm above the floor the soles are out of reach of maxFloorDist = 0.5 mm: no polygon
    robot->setGlobalPose(Eigen::Affine3f(Eigen::Translation3f(0, 0, 1)).matrix());
    EXPECT_FALSE(sp.updateSupportPolygon(0.5f));
    EXPECT_EQ(sp.getStabilityIndex(com), 0.0f);
    EXPECT_TRUE(sp.updateSupportPolygon(5.0f));
}

TEST(Stability, CoMJacobianMatchesFiniteDifferences)
{
    RobotPtr robot = loadBiped();
    RobotNodeSetPtr joints = robot->getRobotNodeSet("Joints");
    RobotNodeSetPtr bodies = robot->getRobotNodeSet("Bodies");
    Eigen::VectorXf q(14);
    q << 0.2f, -0.1f, 0.1f, 0.15f, -0.4f, 0.7f, -0.2f, 0.1f, -0.2f, -0.1f, -0.3f, 0.9f, 0.3f, -0.15f;
    joints->setJointValues(q);
    ASSERT_TRUE(joints->getJointValuesEigen().isApprox(q)); // within the limits
    CoMIK ik3(joints, bodies, {}, 3);
    const Eigen::MatrixXf J = ik3.getJacobianMatrix();
    ASSERT_EQ(J.rows(), 3);
    ASSERT_EQ(J.cols(), 14);
    const float h = 1e-2f;
    for (int i = 0; i < 14; ++i)
    {
        Eigen::VectorXf qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        joints->setJointValues(qp);
        const Eigen::Vector3f cp = bodies->getCoM();
        joints->setJointValues(qm);
        const Eigen::Vector3f cm = bodies->getCoM();
        const Eigen::Vector3f fd = (cp - cm) / (2 * h);
        EXPECT_LT((J.col(i) - fd).norm(), 0.5f) << "joint " << i << ": " << J.col(i).transpose() << " vs "
                                                << fd.transpose();
    }
    joints->setJointValues(q);
    CoMIK ik2(joints, bodies);
    EXPECT_TRUE(ik2.getJacobianMatrix().isApprox(J.topRows(2), 1e-6f));
    // a torso roll moves only the torso's 16 kg: dy/droll = -250 * 16 / 44.4 at roll = 0
    RobotNodeSetPtr torso = robot->getRobotNodeSet("Torso");
    robot->setJointValues(std::map<std::string, float>{{"TorsoRoll", 0.0f}, {"TorsoPitch", 0.0f}});
    CoMIK torsoIK(torso, bodies);
    const Eigen::MatrixXf Jt = torsoIK.getJacobianMatrix();
    EXPECT_NEAR(Jt(1, 0), -250.0f * 16.0f / kTotalMass, 1e-3f);
    EXPECT_NEAR(Jt(0, 0), 0.0f, 1e-4f);
    EXPECT_NEAR(Jt(0, 1), 250.0f * 16.0f / kTotalMass, 1e-3f);
}

TEST(Stability, CoMIKShiftsTheCoMTowardTheLeftFoot)
{
    RobotPtr robot = loadBiped();
    RobotNodeSetPtr torso = robot->getRobotNodeSet("Torso");
    RobotNodeSetPtr bodies = robot->getRobotNodeSet("Bodies");
    SupportPolygon sp(robot->getRobotNodeSet("FeetColModel"));
    sp.updateSupportPolygon();

    const Eigen::Vector2f goal(kStandingCoM.x(), 40.0f);
    CoMIK comIK(torso, bodies);
    comIK.setGoal(goal, 0.5f);
    EXPECT_FALSE(comIK.checkTolerances());
    EXPECT_TRUE(comIK.solveIK(0.3f, 0, 50));
    const Eigen::Vector3f com = robot->getCoMGlobal();
    EXPECT_LT((com.head<2>() - goal).norm(), 1.0f) << com.transpose();
    // only the torso moves: 16 * 250 * sin(-roll) = 40 * 44.4, pitch 0
    EXPECT_NEAR(robot->getRobotNode("TorsoRoll")->getJointValue(), std::asin(-40.0f * kTotalMass / (16.0f * 250.0f)),
                0.015f);
    EXPECT_NEAR(robot->getRobotNode("TorsoPitch")->getJointValue(), 0.0f, 0.015f);
    // the feet did not move: same polygon, CoM inside
    expectHull(sp.updateSupportPolygon(), kBothFeet);
    EXPECT_TRUE(sp.isStable(com.head<2>()));
    EXPECT_GT(sp.getStabilityIndex(bodies, false), 0.7f);
}

TEST(Stability, LiftingTheRightFootWithoutShiftingIsUnstable)
{
    RobotPtr robot = loadBiped();
    const float phi = -15.0f / 180.0f * static_cast<float>(M_PI);
    robot->getRobotNode("RHipRoll")->setJointValue(phi); // the right leg swings out, its sole lifts >= 17 mm
    SupportPolygon sp(robot->getRobotNodeSet("FeetColModel"));
    const MathTools::ConvexHull2DPtr hull = sp.updateSupportPolygon(5.0f);
    EXPECT_EQ(sp.getContacts().size(), 4u);
    expectHull(hull, kLeftFoot);
    // the right leg's bodies move sideways by d * sin(phi), d below the hip: thigh 180, shank 580,
    // foot 865 mm
    const float dy = (6.0f * 180.0f + 3.0f * 580.0f + 1.2f * 865.0f) * std::sin(phi) / kTotalMass;
    const Eigen::Vector3f com = robot->getCoMGlobal();
    EXPECT_NEAR(com.y(), dy, 1e-3f);
    EXPECT_NEAR(dy, -22.4885f, 1e-3f);
    EXPECT_NEAR(com.x(), kStandingCoM.x(), 1e-4f);
    EXPECT_FALSE(sp.isStable(com.head<2>()));
    EXPECT_EQ(sp.getStabilityIndex(robot->getRobotNodeSet("Bodies")), 0.0f);
}

TEST(Stability, FeetPostureLeftToRight)
{
    RobotPtr robot = loadBiped();
    RobotNodeSetPtr left = robot->getRobotNodeSet("LeftLeg");
    RobotNodeSetPtr right = robot->getRobotNodeSet("RightLeg");
    FeetPosture fp(left, right, robot->getRobotNode("LeftTCP"), robot->getRobotNode("RightTCP"),
                   robot->getRobotNode("Pelvis"));
    EXPECT_EQ(fp.getLeftLeg(), left);
    EXPECT_EQ(fp.getRightLeg(), right);
    EXPECT_EQ(fp.getLeftTCP()->getName(), "LeftTCP");
    EXPECT_EQ(fp.getRightTCP()->getName(), "RightTCP");
    EXPECT_EQ(fp.getBaseNode()->getName(), "Pelvis");
    Eigen::Matrix4f expected = Eigen::Matrix4f::Identity();
    expected(1, 3) = -200.0f; // soles at (30, +-100, 0)
    EXPECT_TRUE(fp.getTransformationLeftToRightFoot().isApprox(expected, 1e-6f))
        << fp.getTransformationLeftToRightFoot();

    // left hip yaw 30 deg: the left sole centre turns about the hip axis (0, 100) to
    // (30 cos 30, 100 + 30 sin 30); right - left = (30 - 25.981, -215) seen in Rz(30)
    robot->getRobotNode("LHipYaw")->setJointValue(static_cast<float>(M_PI / 6));
    const float c = std::cos(static_cast<float>(M_PI / 6)), s = std::sin(static_cast<float>(M_PI / 6));
    const Eigen::Vector2f d(30.0f - 30.0f * c, -100.0f - (100.0f + 30.0f * s));
    Eigen::Matrix4f turned = Eigen::Matrix4f::Identity();
    turned.block<2, 2>(0, 0) << c, s, -s, c; // Rz(-30)
    turned(0, 3) = c * d.x() + s * d.y();
    turned(1, 3) = -s * d.x() + c * d.y();
    EXPECT_NEAR(turned(0, 3), -104.019f, 1e-2f);
    EXPECT_NEAR(turned(1, 3), -188.205f, 1e-2f);
    EXPECT_TRUE(fp.getCurrentTransformationLeftToRightFoot().isApprox(turned, 1e-5f))
        << fp.getCurrentTransformationLeftToRightFoot();
    EXPECT_TRUE(fp.getTransformationLeftToRightFoot().isApprox(expected, 1e-6f)); // the stored one

    // Simox's form: transform given, TCPs from the legs
    FeetPosture given(left, right, expected, robot->getRobotNode("Pelvis"));
    EXPECT_EQ(given.getLeftTCP()->getName(), "LeftTCP");
    EXPECT_EQ(given.getRightTCP()->getName(), "RightTCP");
    EXPECT_TRUE(given.getTransformationLeftToRightFoot().isApprox(expected));
}

// The manual's 3.2.9 snippets, as printed (iterator loop over all collision models).
TEST(Manual329, StabilitySnippets)
{
    RobotPtr robot = loadBiped();
    // get com of robot
    Eigen::Vector3f com = robot->getCoMGlobal();
    EXPECT_TRUE(com.isApprox(kStandingCoM, 1e-5f));

    // Support polygon
    MathTools::Plane floor = MathTools::getFloorPlane();
    std::vector<CollisionModelPtr> colModels = robot->getCollisionModels();
    CollisionCheckerPtr colChecker = CollisionChecker::getGlobalCollisionChecker();
    std::vector<CollisionModelPtr>::iterator i = colModels.begin();
    std::vector<MathTools::ContactPoint> points;
    for (; i != colModels.end(); i++)
    {
        colChecker->getContacts(floor, *i, points, 5.0f);
    }
    std::vector<Eigen::Vector2f> points2D;
    for (size_t u = 0; u < points.size(); u++)
    {
        Eigen::Vector2f pt2d = MathTools::projectPointToPlane2D(points[u].p, floor);
        points2D.push_back(pt2d);
    }
    MathTools::ConvexHull2DPtr cv = MathTools::createConvexHull2D(points2D);
    EXPECT_EQ(points.size(), 8u); // only the soles are within 5 mm of the floor
    expectHull(cv, kBothFeet);
    EXPECT_TRUE(MathTools::isInside(com.head<2>(), cv));

    // comIK
    RobotNodeSetPtr rnsJoints = robot->getRobotNodeSet("Torso");
    RobotNodeSetPtr rnsBodies = robot->getRobotNodeSet("Bodies");
    Eigen::Vector2f CoMTarget(com.x() + 20.0f, 30.0f);
    CoMIK comIK(rnsJoints, rnsBodies);
    comIK.setGoal(CoMTarget);
    EXPECT_TRUE(comIK.solveIK(0.3f, 0, 20));
    EXPECT_LT((robot->getCoMGlobal().head<2>() - CoMTarget).norm(), 5.0f);
}

} // namespace
