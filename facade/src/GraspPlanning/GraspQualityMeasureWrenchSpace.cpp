#include <GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h>

namespace GraspStudio
{

using Variant = simox::grasping::WrenchSpaceMeasure::Variant;

GraspQualityMeasureWrenchSpace::GraspQualityMeasureWrenchSpace(VirtualRobot::SceneObjectPtr object,
                                                               float unitForce,
                                                               float frictionConeCoeff,
                                                               int frictionConeSamples)
    : GraspQualityMeasureWrenchSpace(std::move(object), Variant::Normalized, unitForce,
                                     frictionConeCoeff, frictionConeSamples)
{
}

GraspQualityMeasureWrenchSpace::GraspQualityMeasureWrenchSpace(VirtualRobot::SceneObjectPtr object,
                                                               Variant variant, float unitForce,
                                                               float frictionConeCoeff,
                                                               int frictionConeSamples)
    : GraspQualityMeasure(std::move(object),
                          std::make_shared<simox::grasping::WrenchSpaceMeasure>(variant), unitForce,
                          frictionConeCoeff, frictionConeSamples)
{
}

void GraspQualityMeasureWrenchSpace::switchVariant(Variant variant)
{
    auto next = std::make_shared<simox::grasping::WrenchSpaceMeasure>(variant);
    for (const simox::plugin::ParameterInfo& p : measure_->params())
        next->setParam(p.name, p.value);
    measure_ = std::move(next);
    rated_ = false;
}

void GraspQualityMeasureWrenchSpace::setSimoxCompatible(bool simox)
{
    switchVariant(simox ? Variant::SimoxNormalized : Variant::Normalized);
}

bool GraspQualityMeasureWrenchSpace::isSimoxCompatible() const
{
    return static_cast<const simox::grasping::WrenchSpaceMeasure&>(*measure_).simoxCompatible();
}

float GraspQualityMeasureWrenchSpace::getVolumeGraspMeasure()
{
    const auto& measure = static_cast<const simox::grasping::WrenchSpaceMeasure&>(*measure_);
    simox::grasping::GraspQualityInput input;
    input.contacts = contacts_;
    input.object = graspObject_.get();
    const simox::grasping::WrenchHull gws = measure.graspWrenchSpace(input);
    const auto ows = measure.objectWrenchSpace(*graspObject_);
    if (!gws.valid || !ows || !(ows->hull.volume > 0.0))
        return 0.0f;
    return static_cast<float>(gws.volume / ows->hull.volume);
}

float GraspQualityMeasureWrenchSpace::getOWSMinOffset()
{
    const auto& measure = static_cast<const simox::grasping::WrenchSpaceMeasure&>(*measure_);
    const auto ows = measure.objectWrenchSpace(*graspObject_);
    return ows ? static_cast<float>(ows->reference) : 0.0f;
}

GraspQualityMeasureWrenchSpaceNotNormalized::GraspQualityMeasureWrenchSpaceNotNormalized(
    VirtualRobot::SceneObjectPtr object, float unitForce, float frictionConeCoeff,
    int frictionConeSamples)
    : GraspQualityMeasureWrenchSpace(std::move(object), Variant::Raw, unitForce, frictionConeCoeff,
                                     frictionConeSamples)
{
}

void GraspQualityMeasureWrenchSpaceNotNormalized::setSimoxCompatible(bool simox)
{
    switchVariant(simox ? Variant::SimoxRaw : Variant::Raw);
}

} // namespace GraspStudio
