// HierarchicalIK (manual 3.2.8): a lower-priority task improves inside the null space of a
// higher one, whose error stays small.
#include "kinematics_test_support.hpp"

#include <VirtualRobot/IK/DifferentialIK.h>
#include <VirtualRobot/IK/HierarchicalIK.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>

namespace simox::test
{
namespace
{
using namespace VirtualRobot;

TEST(HierarchicalIK, OrientationImprovesWhilePositionHolds)
{
    RobotPtr robot = RobotIO::loadRobot(projectDataPath("robots/demo_arm/demo_arm.xml"), RobotIO::eStructure);
    RobotNodeSetPtr rns = robot->getRobotNodeSet("Arm");
    rns->setJointValues(std::vector<float>{0.2f, 0.6f, -0.3f, 1.1f, 0.4f, 0.7f, -0.2f});
    const RobotNodePtr tcp = rns->getTCP();
    const Eigen::Matrix4f start = tcp->getGlobalPose();
    Eigen::Matrix4f rotated = start;
    rotated.block<3, 3>(0, 0) = Eigen::AngleAxisf(0.3f, Eigen::Vector3f(0, 0.6f, 0.8f)).toRotationMatrix() *
                                start.block<3, 3>(0, 0);

    DifferentialIKPtr position(new DifferentialIK(rns));
    position->setGoal(start, tcp, IKSolver::Position);
    DifferentialIKPtr orientation(new DifferentialIK(rns));
    orientation->setGoal(rotated, tcp, IKSolver::Orientation);
    std::vector<HierarchicalIK::JacobiDefinition> tasks(2);
    tasks[0].jacProvider = position;
    tasks[1].jacProvider = orientation;

    HierarchicalIKPtr hik(new HierarchicalIK(rns));
    const float initialRotation = orientation->getErrorRotation(tcp);
    EXPECT_NEAR(initialRotation, 0.3f, 1e-4f);
    float worstPosition = 0.0f;
    for (int step = 0; step < 200; ++step)
    {
        Eigen::VectorXf delta = hik->computeStep(tasks, 0.2f);
        Eigen::VectorXf jv(delta.rows());
        rns->getJointValues(jv);
        jv += delta;
        rns->setJointValues(jv);
        worstPosition = std::max(worstPosition, position->getErrorPosition(tcp));
    }
    const float finalRotation = orientation->getErrorRotation(tcp);
    // Lower task: the rotation error shrinks to a fraction of its start.
    EXPECT_LT(finalRotation, 0.1f * initialRotation) << finalRotation;
    // Higher task: converged below 1e-3 mm at the end, and never far off on the way
    // (second-order drift of the null-space motion, corrected every step).
    EXPECT_LT(position->getErrorPosition(tcp), 1e-3f);
    EXPECT_LT(worstPosition, 1.0f);
    // Without the stack, the orientation task alone moves the TCP away.
    rns->setJointValues(std::vector<float>{0.2f, 0.6f, -0.3f, 1.1f, 0.4f, 0.7f, -0.2f});
    orientation->solveIK(0.2f, 0.0f, 50);
    EXPECT_GT(position->getErrorPosition(tcp), 1.0f);
}

} // namespace
} // namespace simox::test
