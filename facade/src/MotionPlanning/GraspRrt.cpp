#include "../EndEffector/facade_contact.hpp"

#include <MotionPlanning/CSpace/CSpaceSampled.h>
#include <MotionPlanning/CSpace/CSpaceTree.h>
#include <MotionPlanning/Planner/GraspRrt.h>

#include <GraspPlanning/GraspQuality/BasicGraspQualityMeasure.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/math/pose.hpp>
#include <simox/planning/planners/grasp_rrt.hpp>
#include <simox/planning/robot_grasp_evaluator.hpp>

#include <algorithm>

namespace Saba
{

namespace
{

bool hasMesh(const VirtualRobot::SceneObjectPtr& object)
{
    return object && object->getCollisionModel() && object->getCollisionModel()->getTriMeshModel();
}

} // namespace

GraspRrt::GraspRrt(CSpaceSampledPtr cspace, VirtualRobot::EndEffectorPtr eef,
                   VirtualRobot::SceneObjectPtr object,
                   GraspStudio::BasicGraspQualityMeasurePtr measure,
                   VirtualRobot::SceneObjectSetPtr graspCollisionObjects,
                   float probabGraspHypothesis, float graspQualityMinScore)
    : MotionPlanner(cspace, std::make_shared<simox::planning::GraspRrt>()), eef_(std::move(eef)),
      object_(std::move(object)), measure_(std::move(measure)), minScore_(graspQualityMinScore)
{
    THROW_VR_EXCEPTION_IF(!cspace || !eef_ || !object_ || !measure_,
                          "GraspRrt: expected a CSpace, an end effector, an object and a quality "
                          "measure, got null");
    THROW_VR_EXCEPTION_IF(eef_->getRobot() != cspace->getRobot(),
                          "GraspRrt: the end effector '" + eef_->getName() +
                              "' is not of the CSpace's robot");
    THROW_VR_EXCEPTION_IF(!hasMesh(object_), "GraspRrt: the object '" + object_->getName() +
                                                 "' has no collision model");
    THROW_VR_EXCEPTION_IF(measure_->getObject() != object_,
                          "GraspRrt: the quality measure rates another object than '" +
                              object_->getName() + "'");
    closeAgainst_.push_back(object_);
    if (graspCollisionObjects)
        for (const VirtualRobot::SceneObjectPtr& o : graspCollisionObjects->getSceneObjects())
            if (o != object_ && hasMesh(o))
                closeAgainst_.push_back(o);
    if (probabGraspHypothesis <= 0.0f || probabGraspHypothesis >= 1.0f)
        probabGraspHypothesis = 0.1f;
    planner_->setParam("grasp_probability", static_cast<double>(probabGraspHypothesis));
    planner_->setParam("step_size", static_cast<double>(cspace->getSamplingSize()));
}

GraspRrt::~GraspRrt() = default;

bool GraspRrt::setGoal(const Eigen::VectorXf&)
{
    return false;
}

void GraspRrt::setMinGraspContacts(int nr)
{
    minContacts_ = std::max(0, nr);
}

void GraspRrt::reset()
{
    MotionPlanner::reset();
    grasps_.clear();
    solutionGrasp_ = -1;
}

simox::planning::ProblemDefinition GraspRrt::problem() const
{
    // The hand world of this query: the object and the further objects where they are now.
    const VirtualRobot::CollisionCheckerPtr checker = eef_->getCollisionChecker();
    std::vector<simox::grasping::HandTarget> targets;
    for (const VirtualRobot::SceneObjectPtr& o : closeAgainst_)
        targets.push_back({o->getName(), o->getCollisionModel()->getTriMeshModel(),
                           simox::math::fromMatrix4f(o->getGlobalPose())});
    simox::grasping::HandWorldOptions options;
    options.modelSource = [checker](const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
    { return checker->getBackendModel(mesh); };
    auto hand = std::make_shared<const simox::grasping::HandWorld>(
        cspace_->getRobot()->modelPtr(), eef_->getName(), checker->getBackend(), std::move(targets),
        options);
    simox::planning::RobotGraspEvaluatorOptions evaluatorOptions;
    evaluatorOptions.minContacts = static_cast<std::size_t>(minContacts_);
    evaluator_ = std::make_shared<simox::planning::RobotGraspEvaluator>(
        cspace_->validityChecker(), std::move(hand), 0, measure_->measure(),
        measure_->graspObject(), evaluatorOptions);
    goal_ = std::make_shared<simox::planning::GraspGoal>(evaluator_, minScore_);
    return simox::planning::ProblemDefinition(cspace_->toState(start_), goal_);
}

bool GraspRrt::plan(bool quiet)
{
    const bool solved = MotionPlanner::plan(quiet);
    grasps_.clear();
    solutionGrasp_ = -1;
    if (!goal_)
        return solved;
    const VirtualRobot::RobotPtr robot = cspace_->getRobot();
    const std::vector<VirtualRobot::EndEffectorActorPtr> actors = eef_->getActors();
    for (const simox::planning::FoundGrasp& found : goal_->grasps())
    {
        const simox::planning::RobotGraspRecord& record = evaluator_->records()[found.record];
        GraspInfo info;
        info.handToObjectTransform = simox::math::toMatrix4f(record.objectInTcp);
        info.rrtNodeId = static_cast<int>(found.node);
        info.graspScore = static_cast<float>(found.score);
        info.distanceToObject = static_cast<float>(found.distance);
        for (const simox::grasping::ContactInfo& c : record.contacts)
            info.contacts.push_back(VirtualRobot::facadeContact(
                c, eef_, c.actor < actors.size() ? actors[c.actor] : nullptr,
                robot->getRobotNodeAt(c.link), object_));
        if (solved && solutionGrasp_ < 0 && goal_->accepts(found) &&
            (found.state - result_.path.back()).norm() <= 1e-9)
            solutionGrasp_ = static_cast<int>(grasps_.size());
        grasps_.push_back(std::move(info));
    }
    return solved;
}

void GraspRrt::getGraspInfoResult(GraspInfoVector& storeGraspInfo) const
{
    storeGraspInfo = grasps_;
}

bool GraspRrt::getGraspInfoResult(int index, GraspInfo& storeGraspInfo) const
{
    if (index < 0 || index >= static_cast<int>(grasps_.size()))
        return false;
    storeGraspInfo = grasps_[static_cast<std::size_t>(index)];
    return true;
}

bool GraspRrt::getSolutionGrasp(GraspInfo& storeGraspInfo) const
{
    return getGraspInfoResult(solutionGrasp_, storeGraspInfo);
}

CSpaceTreePtr GraspRrt::getTree() const
{
    return CSpaceTree::fromPlannerData(cspace_, planner_->plannerData(), 0);
}

unsigned int GraspRrt::getNrOfGraspHypotheses() const
{
    return static_cast<unsigned int>(
        static_cast<const simox::planning::GraspRrt&>(*planner_).hypotheses());
}

} // namespace Saba
