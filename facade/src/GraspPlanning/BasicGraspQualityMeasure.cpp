#include <GraspPlanning/GraspQuality/BasicGraspQualityMeasure.h>
#include <GraspPlanning/GraspQuality/GraspQualityMeasure.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <simox/math/pose.hpp>

namespace GraspStudio
{

namespace
{

simox::grasping::GraspObjectPtr graspObjectOf(const VirtualRobot::SceneObjectPtr& object)
{
    THROW_VR_EXCEPTION_IF(!object, "grasp quality measure: expected an object, got null");
    const VirtualRobot::CollisionModelPtr model = object->getCollisionModel();
    THROW_VR_EXCEPTION_IF(!model || !model->getTriMeshModel(),
                          "grasp quality measure: object <" + object->getName() +
                              ">: expected a collision model, got none");
    return std::make_shared<const simox::grasping::GraspObject>(model->getTriMeshModel(),
                                                                object->getName());
}

} // namespace

BasicGraspQualityMeasure::BasicGraspQualityMeasure(VirtualRobot::SceneObjectPtr object)
    : BasicGraspQualityMeasure(std::move(object), std::make_shared<simox::grasping::BasicQuality>())
{
}

BasicGraspQualityMeasure::BasicGraspQualityMeasure(
    VirtualRobot::SceneObjectPtr object, std::shared_ptr<simox::grasping::GraspQualityMeasure> measure)
    : object_(std::move(object)), graspObject_(graspObjectOf(object_)), measure_(std::move(measure))
{
}

BasicGraspQualityMeasure::~BasicGraspQualityMeasure() = default;

void BasicGraspQualityMeasure::setContactPoints(
    const std::vector<VirtualRobot::EndEffector::ContactInfo>& contacts)
{
    const simox::Pose objectPose = simox::math::fromMatrix4f(object_->getGlobalPose());
    contacts_.clear();
    for (const VirtualRobot::EndEffector::ContactInfo& c : contacts)
    {
        if (c.obstacle && c.obstacle != object_)
            continue; // a contact with another object
        simox::grasping::ContactInfo engine;
        engine.contactPointFingerLocal = c.contactPointFingerLocal.cast<double>();
        engine.contactPointObstacleLocal = c.contactPointObstacleLocal.cast<double>();
        engine.contactPointFingerGlobal = c.contactPointFingerGlobal.cast<double>();
        engine.contactPointObstacleGlobal = c.contactPointObstacleGlobal.cast<double>();
        engine.approachDirectionGlobal = c.approachDirectionGlobal.cast<double>();
        contacts_.push_back(simox::grasping::toGraspContact(engine, objectPose));
    }
    rated_ = false;
}

void BasicGraspQualityMeasure::setContactPoints(
    const std::vector<VirtualRobot::MathTools::ContactPoint>& contacts)
{
    const simox::Pose toObject =
        simox::math::fromMatrix4f(object_->getGlobalPose()).inverse(Eigen::Isometry);
    contacts_.clear();
    for (const VirtualRobot::MathTools::ContactPoint& c : contacts)
    {
        simox::grasping::GraspContact contact;
        contact.position = toObject * c.p.cast<double>();
        contact.normal = toObject.linear() * c.n.cast<double>();
        contact.force = c.force == 0.0f ? 1.0 : c.force;
        contacts_.push_back(contact);
    }
    rated_ = false;
}

void BasicGraspQualityMeasure::rate(const std::vector<simox::grasping::GraspContact>& contacts)
{
    contacts_ = contacts;
    evaluate();
}

simox::grasping::GraspQualityResult BasicGraspQualityMeasure::evaluate()
{
    simox::grasping::GraspQualityInput input;
    input.contacts = contacts_;
    input.object = graspObject_.get();
    last_ = measure_->evaluate(input);
    rated_ = true;
    return last_;
}

float BasicGraspQualityMeasure::calculateGraspQuality()
{
    return static_cast<float>(evaluate().quality);
}

float BasicGraspQualityMeasure::getGraspQuality()
{
    if (!rated_)
        evaluate();
    return static_cast<float>(last_.quality);
}

bool BasicGraspQualityMeasure::isValid()
{
    return contacts_.size() >= 2;
}

std::string BasicGraspQualityMeasure::getName()
{
    return "BasicGraspQualityMeasure";
}

GraspQualityMeasure::GraspQualityMeasure(VirtualRobot::SceneObjectPtr object, float unitForce,
                                         float frictionConeCoeff, int frictionConeSamples)
    : GraspQualityMeasure(std::move(object), std::make_shared<simox::grasping::ForceClosureQuality>(),
                          unitForce, frictionConeCoeff, frictionConeSamples)
{
}

GraspQualityMeasure::GraspQualityMeasure(VirtualRobot::SceneObjectPtr object,
                                         std::shared_ptr<simox::grasping::GraspQualityMeasure> measure,
                                         float unitForce, float frictionConeCoeff,
                                         int frictionConeSamples)
    : BasicGraspQualityMeasure(std::move(object), std::move(measure))
{
    measure_->setParam("unit_force", static_cast<double>(unitForce));
    measure_->setParam("mu", static_cast<double>(frictionConeCoeff));
    measure_->setParam("cone_samples", static_cast<std::int64_t>(frictionConeSamples));
}

bool GraspQualityMeasure::isGraspForceClosure()
{
    if (!rated_)
        evaluate();
    return last_.forceClosure;
}

bool GraspQualityMeasure::calculateObjectProperties()
{
    graspObject_->preparation(*measure_);
    return true;
}

float GraspQualityMeasure::getUnitForce() const
{
    return static_cast<float>(std::get<double>(measure_->param("unit_force")));
}

float GraspQualityMeasure::getFrictionConeCoeff() const
{
    return static_cast<float>(std::get<double>(measure_->param("mu")));
}

int GraspQualityMeasure::getFrictionConeSamples() const
{
    return static_cast<int>(std::get<std::int64_t>(measure_->param("cone_samples")));
}

} // namespace GraspStudio
