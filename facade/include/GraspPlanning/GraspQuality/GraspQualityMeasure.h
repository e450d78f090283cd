#pragma once

#include <GraspPlanning/GraspQuality/BasicGraspQualityMeasure.h>

namespace GraspStudio
{

/// A quality measure over friction cones (Simox's GraspQualityMeasure): unit force, friction
/// coefficient and cone samples are the engine measure's declared parameters.
class SIMOX_FACADE_EXPORT GraspQualityMeasure : public BasicGraspQualityMeasure
{
  public:
    GraspQualityMeasure(VirtualRobot::SceneObjectPtr object, float unitForce = 1.0f,
                        float frictionConeCoeff = 0.35f, int frictionConeSamples = 8);

    /// Whether the last rated contacts hold the object against every wrench.
    virtual bool isGraspForceClosure();
    /// The object's properties the measure normalises by (the object wrench space), computed
    /// once per object and kept; rating calls it when needed.
    virtual bool calculateObjectProperties();

    float getUnitForce() const;
    float getFrictionConeCoeff() const;
    int getFrictionConeSamples() const;

  protected:
    GraspQualityMeasure(VirtualRobot::SceneObjectPtr object,
                        std::shared_ptr<simox::grasping::GraspQualityMeasure> measure,
                        float unitForce, float frictionConeCoeff, int frictionConeSamples);
};

} // namespace GraspStudio
