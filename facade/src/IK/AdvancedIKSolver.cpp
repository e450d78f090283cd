#include <VirtualRobot/CollisionDetection/CDManager.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/IK/AdvancedIKSolver.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/VirtualRobotException.h>

namespace VirtualRobot
{

AdvancedIKSolver::AdvancedIKSolver(RobotNodeSetPtr rns) : rns_(std::move(rns))
{
    THROW_VR_EXCEPTION_IF(!rns_, "IK solver: the RobotNodeSet is null");
    THROW_VR_EXCEPTION_IF(!rns_->getTCP(), "IK solver: the node set '" + rns_->getName() + "' has no TCP");
}

void AdvancedIKSolver::setMaximumError(float maxErrorPositionMM, float maxErrorOrientationRad)
{
    maxErrorPositionMM_ = maxErrorPositionMM;
    maxErrorOrientationRad_ = maxErrorOrientationRad;
}

void AdvancedIKSolver::setReachabilityCheck(std::function<bool(const Eigen::Matrix4f&)> isReachable)
{
    isReachable_ = std::move(isReachable);
}

void AdvancedIKSolver::collisionDetection(std::function<bool()> isValid) { isValid_ = std::move(isValid); }

void AdvancedIKSolver::collisionDetection(const CDManagerPtr& cdm)
{
    if (!cdm)
    {
        isValid_ = nullptr;
        return;
    }
    isValid_ = [cdm] { return !cdm->isInCollision(); };
}

EndEffectorPtr AdvancedIKSolver::findEndEffector() const
{
    const RobotNodePtr tcp = rns_->getTCP();
    for (const EndEffectorPtr& eef : rns_->getRobot()->getEndEffectors())
        if (eef->getTcp() && eef->getTcp()->getIndex() == tcp->getIndex())
            return eef;
    return nullptr;
}

bool AdvancedIKSolver::solve(const ManipulationObjectPtr& object, const GraspPtr& grasp,
                             CartesianSelection selection, int maxLoops)
{
    THROW_VR_EXCEPTION_IF(!object || !grasp, "IK solver: null object or grasp");
    if (!solve(grasp->getTcpPoseGlobal(object->getGlobalPose()), selection, maxLoops))
        return false;
    lastGrasp_ = grasp;
    return true;
}

bool AdvancedIKSolver::solve(const ManipulationObjectPtr& object, CartesianSelection selection, int maxLoops)
{
    THROW_VR_EXCEPTION_IF(!object, "IK solver: null object");
    const EndEffectorPtr eef = findEndEffector();
    THROW_VR_EXCEPTION_IF(!eef, "IK solver: no end effector of robot '" + rns_->getRobot()->getName() +
                                    "' has the TCP of node set '" + rns_->getName() + "'");
    const GraspSetPtr grasps = object->getGraspSet(eef);
    if (!grasps)
        return false;
    std::vector<GraspPtr> candidates = grasps->getGrasps();
    while (!candidates.empty()) // random order, each failed grasp removed
    {
        std::uniform_int_distribution<std::size_t> pick(0, candidates.size() - 1);
        const std::size_t i = pick(random_);
        if (solve(object, candidates[i], selection, maxLoops))
            return true;
        candidates.erase(candidates.begin() + static_cast<std::ptrdiff_t>(i));
    }
    return false;
}

} // namespace VirtualRobot
