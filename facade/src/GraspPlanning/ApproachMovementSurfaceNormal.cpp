#include <GraspPlanning/ApproachMovementSurfaceNormal.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <simox/math/pose.hpp>

namespace GraspStudio
{

ApproachMovementSurfaceNormal::ApproachMovementSurfaceNormal(VirtualRobot::SceneObjectPtr object,
                                                             VirtualRobot::EndEffectorPtr eef,
                                                             const std::string& graspPreshape,
                                                             float maxRandDist,
                                                             bool usefaceAreaDistribution)
    : object_(std::move(object)), eef_(std::move(eef))
{
    THROW_VR_EXCEPTION_IF(!object_, "ApproachMovementSurfaceNormal: expected an object, got null");
    THROW_VR_EXCEPTION_IF(!eef_, "ApproachMovementSurfaceNormal: expected an end effector, got null");
    THROW_VR_EXCEPTION_IF(!object_->getCollisionModel() ||
                              !object_->getCollisionModel()->getTriMeshModel(),
                          "ApproachMovementSurfaceNormal: object <" + object_->getName() +
                              ">: expected a collision model, got none");
    settings_.preshape = graspPreshape;
    settings_.maxRetreatDistance = maxRandDist;
    settings_.useFaceAreaDistribution = usefaceAreaDistribution;
    clone_ = eef_->getRobot()->clone();
    engineApproach(); // refuses an unknown preshape now, not at the first approach
    openHand();
}

ApproachMovementSurfaceNormal::~ApproachMovementSurfaceNormal() = default;

VirtualRobot::EndEffectorPtr ApproachMovementSurfaceNormal::getEEF() const
{
    return clone_->getEndEffector(eef_->getName());
}

simox::grasping::SurfaceNormalApproach ApproachMovementSurfaceNormal::engineApproach(
    const std::vector<VirtualRobot::SceneObjectPtr>& obstacles) const
{
    // The original end effector's checker: its backend and its cache of backend models.
    const VirtualRobot::CollisionCheckerPtr checker = eef_->getCollisionChecker();
    simox::grasping::HandWorldOptions options;
    options.modelSource = [checker](const std::shared_ptr<const simox::geometry::TriMesh>& mesh)
    { return checker->getBackendModel(mesh); };
    for (const VirtualRobot::SceneObjectPtr& o : obstacles)
        if (o && o != object_ && o->getCollisionModel() && o->getCollisionModel()->getTriMeshModel())
            options.obstacles.push_back({o->getName(), o->getCollisionModel()->getTriMeshModel(),
                                         simox::math::fromMatrix4f(o->getGlobalPose())});
    auto hand = std::make_shared<const simox::grasping::HandWorld>(
        clone_->modelPtr(), eef_->getName(), checker->getBackend(),
        std::vector<simox::grasping::HandTarget>{
            {object_->getName(), object_->getCollisionModel()->getTriMeshModel(),
             simox::math::fromMatrix4f(object_->getGlobalPose())}},
        options);
    return simox::grasping::SurfaceNormalApproach(std::move(hand), settings_);
}

Eigen::Matrix4f ApproachMovementSurfaceNormal::createNewApproachPose()
{
    const simox::grasping::SurfaceNormalApproach approach = engineApproach();
    simox::model::RobotData data = clone_->data();
    simox::collision::WorldScratch scratch;
    const simox::grasping::Approach made = approach.sample(data, random_, scratch);
    if (made.found)
    {
        clone_->data() = data;
        approachDir_ = -made.normal;
    }
    return simox::math::toMatrix4f(clone_->data().globalPose(approach.tcp()));
}

void ApproachMovementSurfaceNormal::openHand()
{
    const VirtualRobot::EndEffectorPtr eef = getEEF();
    if (settings_.preshape.empty() || !eef->setPreshape(settings_.preshape))
        eef->openActors();
}

} // namespace GraspStudio
