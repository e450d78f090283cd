#include <GraspPlanning/GraspPlanner/GenericGraspPlanner.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <iostream>
#include <sstream>

namespace GraspStudio
{

std::string GraspPlannerEvaluation::toString() const
{
    std::ostringstream s;
    s << "grasps generated " << nrGraspsGenerated << ", valid " << nrGraspsValid
      << ", invalid: collision " << nrGraspsInvalidCollision << ", contacts "
      << nrGraspsInvalidContacts << ", force closure " << nrGraspsInvalidFC << ", quality "
      << nrGraspsInvalidQuality << "; " << timeMs << " ms (" << timePerGraspMs << " ms per grasp)";
    return s.str();
}

void GraspPlannerEvaluation::print() const
{
    std::cout << toString() << '\n';
}

GenericGraspPlanner::GenericGraspPlanner(VirtualRobot::GraspSetPtr graspSet,
                                         GraspQualityMeasurePtr graspQuality,
                                         ApproachMovementSurfaceNormalPtr approach,
                                         float minQuality, bool forceClosure)
    : graspSet_(std::move(graspSet)), quality_(std::move(graspQuality)), approach_(std::move(approach))
{
    THROW_VR_EXCEPTION_IF(!graspSet_, "GenericGraspPlanner: expected a grasp set, got null");
    THROW_VR_EXCEPTION_IF(!quality_, "GenericGraspPlanner: expected a quality measure, got null");
    THROW_VR_EXCEPTION_IF(!approach_, "GenericGraspPlanner: expected an approach generator, got null");
    const VirtualRobot::EndEffectorPtr eef = approach_->getEEFOriginal();
    THROW_VR_EXCEPTION_IF(graspSet_->getRobotType() != eef->getRobotType() ||
                              graspSet_->getEndEffector() != eef->getName(),
                          "GenericGraspPlanner: expected a grasp set for robot type <" +
                              eef->getRobotType() + "> and end effector <" + eef->getName() +
                              ">, got <" + graspSet_->getRobotType() + "> and <" +
                              graspSet_->getEndEffector() + ">");
    settings_.minQuality = minQuality;
    settings_.forceClosure = forceClosure;
}

GenericGraspPlanner::~GenericGraspPlanner() = default;

void GenericGraspPlanner::setSeed(std::uint64_t seed)
{
    seed_ = seed;
    nextAttempt_ = 0;
}

int GenericGraspPlanner::plan(int nrGrasps, int timeOutMS, VirtualRobot::SceneObjectSetPtr obstacles)
{
    THROW_VR_EXCEPTION_IF(nrGrasps < 0, "GenericGraspPlanner::plan: expected a grasp count >= 0, got " +
                                            std::to_string(nrGrasps));
    THROW_VR_EXCEPTION_IF(timeOutMS < 0, "GenericGraspPlanner::plan: expected a timeout >= 0 ms, got " +
                                             std::to_string(timeOutMS));
    planned_.clear();
    simox::grasping::GraspPlannerSettings settings = settings_;
    settings.creationMethod = "Simox - GraspStudio - " + quality_->getName();
    const simox::grasping::GraspPlanner planner(
        approach_->engineApproach(obstacles ? obstacles->getSceneObjects()
                                            : std::vector<VirtualRobot::SceneObjectPtr>{}),
        quality_->graspObject(), quality_->measure(), settings);
    simox::grasping::GraspPlanRequest request;
    request.grasps = static_cast<std::size_t>(nrGrasps);
    request.timeoutSeconds = timeOutMS / 1000.0;
    request.seed = seed_;
    request.firstAttempt = nextAttempt_;
    request.threads = threads_;
    const VirtualRobot::RobotPtr clone = approach_->getEEFRobotClone();
    simox::grasping::GraspPlanResult result = planner.plan(request, clone->data());
    nextAttempt_ = result.nextAttempt;

    for (simox::grasping::Grasp& g : result.grasps)
    {
        g.name = "Grasp " + std::to_string(graspSet_->getSize());
        auto grasp = std::make_shared<VirtualRobot::Grasp>(g);
        graspSet_->addGrasp(grasp);
        planned_.push_back(grasp);
    }
    // The manual reads "the last computed quality" from the measure after planning.
    if (!result.grasps.empty())
        quality_->rate(result.grasps.back().contacts);
    approach_->openHand();

    const simox::grasping::GraspPlannerStatistics& s = result.stats;
    evaluation_.nrGraspsGenerated = static_cast<int>(s.generated);
    evaluation_.nrGraspsValid = static_cast<int>(s.valid);
    evaluation_.nrGraspsInvalidCollision = static_cast<int>(s.rejectedCollision + s.rejectedNoApproach);
    evaluation_.nrGraspsInvalidContacts = static_cast<int>(s.rejectedContacts);
    evaluation_.nrGraspsInvalidFC = static_cast<int>(s.rejectedForceClosure);
    evaluation_.nrGraspsInvalidQuality = static_cast<int>(s.rejectedQuality);
    evaluation_.timeMs = static_cast<float>(s.wallMs);
    evaluation_.timePerGraspMs = static_cast<float>(s.msPerAttempt());
    if (verbose_)
        evaluation_.print();
    return static_cast<int>(result.grasps.size());
}

} // namespace GraspStudio
