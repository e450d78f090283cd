#pragma once

#include <GraspPlanning/GraspQuality/GraspQualityMeasure.h>

namespace GraspStudio
{

/// The wrench-space quality (Simox's GraspQualityMeasureWrenchSpace, the manual's 5.2): the
/// grasp wrench space's epsilon over the object wrench space's. By default the engine's
/// `wrench-space` measure (cones of half-angle atan mu, distances from the origin;
/// docs/grasping.md); setSimoxCompatible(true) switches to `wrench-space-simox`, which repeats
/// Simox's numbers (45-degree cones, vertex-centroid offsets).
class SIMOX_FACADE_EXPORT GraspQualityMeasureWrenchSpace : public GraspQualityMeasure
{
  public:
    GraspQualityMeasureWrenchSpace(VirtualRobot::SceneObjectPtr object, float unitForce = 1.0f,
                                   float frictionConeCoeff = 0.35f, int frictionConeSamples = 8);

    /// Simox's numbers (true) or the fixed measure (false, the default).
    void setSimoxCompatible(bool simox);
    bool isSimoxCompatible() const;
    /// vol(GWS) / vol(OWS) of the contacts set last.
    float getVolumeGraspMeasure();
    /// The object wrench space's epsilon (or Simox's centroid offset); computes the object
    /// wrench space when calculateObjectProperties() has not yet.
    float getOWSMinOffset();

    std::string getName() override { return "GraspWrenchSpace"; }

  protected:
    GraspQualityMeasureWrenchSpace(VirtualRobot::SceneObjectPtr object,
                                   simox::grasping::WrenchSpaceMeasure::Variant variant,
                                   float unitForce, float frictionConeCoeff, int frictionConeSamples);
    void switchVariant(simox::grasping::WrenchSpaceMeasure::Variant variant);
};

/// The raw grasp wrench space epsilon (Simox's GraspQualityMeasureWrenchSpaceNotNormalized).
class SIMOX_FACADE_EXPORT GraspQualityMeasureWrenchSpaceNotNormalized
    : public GraspQualityMeasureWrenchSpace
{
  public:
    GraspQualityMeasureWrenchSpaceNotNormalized(VirtualRobot::SceneObjectPtr object,
                                                float unitForce = 1.0f,
                                                float frictionConeCoeff = 0.35f,
                                                int frictionConeSamples = 8);
    void setSimoxCompatible(bool simox);
    std::string getName() override { return "GraspWrenchSpaceNotNormalized"; }
};

} // namespace GraspStudio
