#include <simox/core/exception.hpp>
#include <simox/grasping/wrench_space_measures.hpp>

#include <algorithm>
#include <cmath>

namespace simox::grasping
{

namespace
{

/// Strict force closure: the origin this far inside the GWS (wrench units). Joggled flat hulls
/// (two point contacts: no torque about their line) are ~1e-11 thick and stay below it.
constexpr double kInteriorMargin = 1e-6;

GraspQualityResult zero(std::string reason)
{
    GraspQualityResult r;
    r.reason = std::move(reason);
    return r;
}

std::string checkContacts(const GraspQualityInput& input, std::size_t needed)
{
    if (input.contacts.size() < needed)
        return "expected at least " + std::to_string(needed) + " contacts, got " +
               std::to_string(input.contacts.size());
    for (std::size_t i = 0; i < input.contacts.size(); ++i)
    {
        const GraspContact& c = input.contacts[i];
        if (!c.position.allFinite() || !c.normal.allFinite() || !std::isfinite(c.force))
            return "contact " + std::to_string(i) + " is not finite (NaN or infinity)";
        if (c.normal.norm() == 0.0)
            return "contact " + std::to_string(i) + " has a zero normal";
    }
    return {};
}

} // namespace

WrenchSpaceMeasure::WrenchSpaceMeasure(Variant variant) : variant_(variant)
{
    declareParam("mu", "Coulomb friction coefficient (the Simox variants use 45-degree cones whatever it is)",
                 mu, {0.0, 100.0});
    declareParam("cone_samples", "force directions per friction cone", coneSamples, {1.0, 64.0});
    declareParam("unit_force", "magnitude of each contact force", unitForce, {1e-9, 1e9});
    declareParam("ows_faces", "faces of the object's mesh sampled for its wrench space", owsFaces,
                 {1.0, 1e6});
    declareParam("ows_seed", "seed of the face sample when the mesh has more faces", owsSeed);
}

std::string WrenchSpaceMeasure::name() const
{
    switch (variant_)
    {
    case Variant::Normalized:
        return "wrench-space";
    case Variant::Raw:
        return "wrench-space-raw";
    case Variant::SimoxNormalized:
        return "wrench-space-simox";
    case Variant::SimoxRaw:
        return "wrench-space-raw-simox";
    case Variant::Volume:
        return "wrench-space-volume";
    case Variant::ForceClosure:
        return "force-closure";
    }
    return "wrench-space";
}

bool WrenchSpaceMeasure::needsObject() const
{
    return variant_ == Variant::Normalized || variant_ == Variant::SimoxNormalized ||
           variant_ == Variant::Volume;
}

WrenchSpaceSettings WrenchSpaceMeasure::settings() const
{
    WrenchSpaceSettings s;
    s.mu = mu;
    s.coneSamples = coneSamples;
    s.unitForce = unitForce;
    s.simoxCone = simoxCompatible();
    return s;
}

WrenchHull WrenchSpaceMeasure::graspWrenchSpace(const GraspQualityInput& input) const
{
    const Eigen::Vector3d center = input.object ? input.object->center() : input.objectCenter;
    const double size = input.object ? input.object->size() : input.objectSize;
    return wrenchHull(contactWrenches(input.contacts, center, size, settings()));
}

std::shared_ptr<const ObjectPreparation> WrenchSpaceMeasure::doPrepare(const GraspObject& object) const
{
    if (!needsObject())
        return nullptr;
    auto ows = std::make_shared<ObjectWrenchSpace>();
    const std::vector<GraspContact> surface =
        surfaceContacts(object.mesh(), static_cast<std::size_t>(owsFaces),
                        static_cast<std::uint64_t>(owsSeed));
    ows->faces = surface.size();
    ows->hull = wrenchHull(contactWrenches(surface, object.center(), object.size(), settings()));
    ows->reference = simoxCompatible() ? ows->hull.minOffsetFromCentroid() : ows->hull.epsilon();
    return ows;
}

std::shared_ptr<const ObjectWrenchSpace>
WrenchSpaceMeasure::objectWrenchSpace(const GraspObject& object) const
{
    return std::dynamic_pointer_cast<const ObjectWrenchSpace>(object.preparation(*this));
}

GraspQualityResult WrenchSpaceMeasure::doEvaluate(const GraspQualityInput& input) const
{
    if (std::string bad = checkContacts(input, 2); !bad.empty())
        return zero(bad);
    const WrenchHull gws = graspWrenchSpace(input);
    if (!gws.valid)
        return zero("no grasp wrench space: " + gws.reason);
    GraspQualityResult result;
    result.forceClosure = simoxCompatible() ? gws.containsOriginSimox()
                                            : gws.containsOriginStrictly(kInteriorMargin);
    std::shared_ptr<const ObjectWrenchSpace> ows;
    if (needsObject())
    {
        if (!input.object)
            return zero(name() + " needs the object (its wrench space); got contacts alone");
        ows = objectWrenchSpace(*input.object);
        if (!ows || !ows->hull.valid)
            return zero("no object wrench space: " + (ows ? ows->hull.reason : std::string()));
    }
    switch (variant_)
    {
    case Variant::Normalized:
        if (!(ows->reference > 0.0))
            return zero("the object wrench space does not contain the origin");
        result.quality = gws.epsilon() / ows->reference;
        break;
    case Variant::Raw:
        result.quality = gws.epsilon();
        break;
    case Variant::SimoxNormalized:
        if (!(ows->reference > 0.0))
            return zero("the object wrench space has no positive offset");
        result.quality = gws.minOffsetFromCentroid() / ows->reference;
        break;
    case Variant::SimoxRaw:
        result.quality = gws.minOffsetFromCentroid();
        break;
    case Variant::Volume:
        result.quality = ows->hull.volume > 0.0 ? gws.volume / ows->hull.volume : 0.0;
        break;
    case Variant::ForceClosure:
        result.quality = result.forceClosure ? 1.0 : 0.0;
        break;
    }
    if (result.quality == 0.0 && result.reason.empty())
        result.reason = "the origin is not inside the grasp wrench space (no force closure)";
    return result;
}

BasicQuality::BasicQuality()
{
    declareParam("max_contacts", "contact count that rates 1", maxContacts, {1.0, 1000.0});
}

GraspQualityResult BasicQuality::doEvaluate(const GraspQualityInput& input) const
{
    if (std::string bad = checkContacts(input, 0); !bad.empty())
        return zero(bad);
    GraspQualityResult result;
    result.quality = std::min(1.0, static_cast<double>(input.contacts.size()) / maxContacts);
    if (result.quality == 0.0)
        result.reason = "no contacts";
    return result;
}

const std::vector<std::string>& qualityMeasureNames()
{
    static const std::vector<std::string> names{
        "wrench-space",        "wrench-space-raw", "wrench-space-simox", "wrench-space-raw-simox",
        "wrench-space-volume", "force-closure",    "basic"};
    return names;
}

std::unique_ptr<GraspQualityMeasure> makeQualityMeasure(const std::string& name)
{
    if (name == "wrench-space")
        return std::make_unique<WrenchSpaceQuality>();
    if (name == "wrench-space-raw")
        return std::make_unique<WrenchSpaceRawQuality>();
    if (name == "wrench-space-simox")
        return std::make_unique<WrenchSpaceSimoxQuality>();
    if (name == "wrench-space-raw-simox")
        return std::make_unique<WrenchSpaceRawSimoxQuality>();
    if (name == "wrench-space-volume")
        return std::make_unique<WrenchSpaceVolumeQuality>();
    if (name == "force-closure")
        return std::make_unique<ForceClosureQuality>();
    if (name == "basic")
        return std::make_unique<BasicQuality>();
    std::string known;
    for (const std::string& n : qualityMeasureNames())
        known += (known.empty() ? "" : ", ") + n;
    throw simox::Exception("grasp-quality: expected one of " + known + ", got '" + name + "'");
}

} // namespace simox::grasping
