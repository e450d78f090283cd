#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/Planner/GraspIkRrt.h>

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/IK/AdvancedIKSolver.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/math/pose.hpp>
#include <simox/planning/planners/birrt.hpp>

namespace Saba
{

GraspIkRrt::GraspIkRrt(CSpaceSampledPtr cspace, VirtualRobot::ManipulationObjectPtr object,
                       VirtualRobot::AdvancedIKSolverPtr ikSolver,
                       VirtualRobot::GraspSetPtr graspSet, float probabSampleGoal)
    : BiRrt(cspace, std::make_shared<simox::planning::IkRrt>()), object_(std::move(object)),
      ikSolver_(std::move(ikSolver)), graspSet_(std::move(graspSet))
{
    THROW_VR_EXCEPTION_IF(!object_ || !ikSolver_ || !graspSet_,
                          "GraspIkRrt: expected an object, an IK solver and a grasp set, got null");
    THROW_VR_EXCEPTION_IF(graspSet_->getSize() == 0,
                          "GraspIkRrt: the grasp set '" + graspSet_->getName() + "' is empty");
    THROW_VR_EXCEPTION_IF(ikSolver_->getRobotNodeSet() != cspace->getRobotNodeSet(),
                          "GraspIkRrt: the IK solver's node set must be the CSpace's ('" +
                              cspace->getRobotNodeSet()->getName() + "')");
    THROW_VR_EXCEPTION_IF(!ikSolver_->getRobotNodeSet()->getTCP(),
                          "GraspIkRrt: the node set '" + cspace->getRobotNodeSet()->getName() +
                              "' has no TCP");
    if (probabSampleGoal <= 0.0f || probabSampleGoal >= 1.0f)
        probabSampleGoal = 0.1f;
    planner_->setParam("goal_probability", static_cast<double>(probabSampleGoal));
}

bool GraspIkRrt::setGoal(const Eigen::VectorXf&) { return false; }

simox::planning::ProblemDefinition GraspIkRrt::problem() const
{
    std::vector<simox::planning::IkGoalTarget> targets;
    const Eigen::Matrix4f objectPose = object_->getGlobalPose();
    for (const VirtualRobot::GraspPtr& grasp : graspSet_->getGrasps())
        targets.push_back({grasp->getName(),
                           simox::math::fromMatrix4f(grasp->getTcpPoseGlobal(objectPose))});
    simox::planning::IkGoalSamplerOptions options;
    options.positionTolerance = ikSolver_->getMaxErrorPosition();
    options.orientationTolerance = ikSolver_->getMaxErrorOrientation();
    const auto information = cspace_->spaceInformation();
    auto isValid = std::make_shared<simox::planning::FunctionValidityChecker>(
        [information](const simox::planning::State& s) { return information->isValid(s); });
    const VirtualRobot::RobotPtr robot = cspace_->getRobot();
    sampler_ = std::make_shared<simox::planning::IkGoalSampler>(
        std::make_shared<simox::ik::JacobianIkSolver>(), robot->modelPtr(), robot->data(),
        cspace_->jointNodes(), ikSolver_->getRobotNodeSet()->getTCP()->getIndex(),
        std::move(targets), isValid, options);
    return simox::planning::ProblemDefinition(cspace_->toState(start_), sampler_);
}

bool GraspIkRrt::plan(bool quiet)
{
    solutionGrasp_.reset();
    if (!MotionPlanner::plan(quiet))
        return false;
    const simox::planning::State& end = result_.path.back();
    const auto& goals = sampler_->sampledGoals();
    for (std::size_t i = 0; i < goals.size(); ++i)
        if (goals[i] == end)
            solutionGrasp_ = graspSet_->getGrasp(
                static_cast<unsigned int>(sampler_->sampledTargets()[i]));
    return true;
}

} // namespace Saba
