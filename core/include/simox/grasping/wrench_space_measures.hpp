#pragma once
// The built-in grasp-quality measures (docs/grasping.md says which Simox quirk each keeps):
//   wrench-space            Ferrari-Canny epsilon of the grasp wrench space (GWS) divided by the
//                           object wrench space's (OWS), both from the origin, cone atan(mu)
//   wrench-space-raw        the GWS epsilon alone
//   wrench-space-simox      Simox's GraspQualityMeasureWrenchSpace: 45-degree cones, offsets from
//                           the hulls' vertex centroids, force closure with the boundary included
//   wrench-space-raw-simox  Simox's GraspQualityMeasureWrenchSpaceNotNormalized
//   wrench-space-volume     vol(GWS) / vol(OWS)
//   force-closure           1 for a force-closure grasp, else 0
//   basic                   Simox's BasicGraspQualityMeasure: min(1, contacts / 5)

#include <simox/core/export.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/grasping/wrench_space.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace simox::plugin
{
class PluginRegistry;
}

namespace simox::grasping
{

/// The object wrench space as the wrench-space measures prepare it (once per object).
class ObjectWrenchSpace final : public ObjectPreparation
{
  public:
    /// False when the wrench space could not be made (reason says why).
    bool valid = false;
    std::string reason;
    /// The faces its contacts came from.
    std::size_t faces = 0;
    /// What the measure that made it normalises by: the epsilon (wrench-space), Simox's
    /// centroid offset (wrench-space-simox) or the volume (wrench-space-volume).
    double reference = 0.0;
    /// The whole hull, made only by the measures that need it (the Simox and volume variants:
    /// some 400,000 facets and seconds for 300 faces); the epsilon needs only a part of it.
    WrenchHull hull;
};

/// The wrench-space family; each built-in name is one Variant.
class SIMOX_CORE_EXPORT WrenchSpaceMeasure : public GraspQualityMeasure
{
  public:
    enum class Variant
    {
        Normalized,      ///< wrench-space
        Raw,             ///< wrench-space-raw
        SimoxNormalized, ///< wrench-space-simox
        SimoxRaw,        ///< wrench-space-raw-simox
        Volume,          ///< wrench-space-volume
        ForceClosure     ///< force-closure
    };

    explicit WrenchSpaceMeasure(Variant variant);

    std::string name() const override;
    Variant variant() const { return variant_; }
    bool simoxCompatible() const { return variant_ == Variant::SimoxNormalized || variant_ == Variant::SimoxRaw; }

    /// Declared parameters: mu, cone_samples, unit_force, ows_faces, ows_seed.
    double mu = 0.35;
    int coneSamples = 8;
    double unitForce = 1.0;
    int owsFaces = 300;
    std::int64_t owsSeed = 0;

    WrenchSpaceSettings settings() const;
    /// The contacts' wrenches, and their hull (with its volume).
    std::vector<Wrench> graspWrenches(const GraspQualityInput& input) const;
    WrenchHull graspWrenchSpace(const GraspQualityInput& input) const;
    /// The object's wrench space for this measure's settings, cached in the object.
    std::shared_ptr<const ObjectWrenchSpace> objectWrenchSpace(const GraspObject& object) const;

  protected:
    GraspQualityResult doEvaluate(const GraspQualityInput& input) const override;
    std::shared_ptr<const ObjectPreparation> doPrepare(const GraspObject& object) const override;

  private:
    bool needsObject() const;
    Variant variant_;
};

class SIMOX_CORE_EXPORT WrenchSpaceQuality final : public WrenchSpaceMeasure
{
  public:
    WrenchSpaceQuality() : WrenchSpaceMeasure(Variant::Normalized) {}
};
class SIMOX_CORE_EXPORT WrenchSpaceRawQuality final : public WrenchSpaceMeasure
{
  public:
    WrenchSpaceRawQuality() : WrenchSpaceMeasure(Variant::Raw) {}
};
class SIMOX_CORE_EXPORT WrenchSpaceSimoxQuality final : public WrenchSpaceMeasure
{
  public:
    WrenchSpaceSimoxQuality() : WrenchSpaceMeasure(Variant::SimoxNormalized) {}
};
class SIMOX_CORE_EXPORT WrenchSpaceRawSimoxQuality final : public WrenchSpaceMeasure
{
  public:
    WrenchSpaceRawSimoxQuality() : WrenchSpaceMeasure(Variant::SimoxRaw) {}
};
class SIMOX_CORE_EXPORT WrenchSpaceVolumeQuality final : public WrenchSpaceMeasure
{
  public:
    WrenchSpaceVolumeQuality() : WrenchSpaceMeasure(Variant::Volume) {}
};
class SIMOX_CORE_EXPORT ForceClosureQuality final : public WrenchSpaceMeasure
{
  public:
    ForceClosureQuality() : WrenchSpaceMeasure(Variant::ForceClosure) {}
};

/// Simox's BasicGraspQualityMeasure: quality min(1, contacts / max_contacts); it does not test
/// force closure (forceClosure is always false).
class SIMOX_CORE_EXPORT BasicQuality final : public GraspQualityMeasure
{
  public:
    BasicQuality();
    std::string name() const override { return "basic"; }
    int maxContacts = 5;

  protected:
    GraspQualityResult doEvaluate(const GraspQualityInput& input) const override;
};

/// A built-in measure by name (the names above); throws simox::Exception listing them otherwise.
SIMOX_CORE_EXPORT std::unique_ptr<GraspQualityMeasure> makeQualityMeasure(const std::string& name);
/// The built-in measures' names.
SIMOX_CORE_EXPORT const std::vector<std::string>& qualityMeasureNames();

/// Adds every built-in measure to `registry` (plugin::registerBuiltinPlugins calls it).
SIMOX_CORE_EXPORT void registerBuiltinQualityMeasures(plugin::PluginRegistry& registry);

} // namespace simox::grasping
