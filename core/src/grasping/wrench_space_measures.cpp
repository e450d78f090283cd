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

std::vector<Wrench> WrenchSpaceMeasure::graspWrenches(const GraspQualityInput& input) const
{
    const Eigen::Vector3d center = input.object ? input.object->center() : input.objectCenter;
    const double size = input.object ? input.object->size() : input.objectSize;
    return contactWrenches(input.contacts, center, size, settings());
}

WrenchHull WrenchSpaceMeasure::graspWrenchSpace(const GraspQualityInput& input) const
{
    return wrenchHull(graspWrenches(input));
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
    const std::vector<Wrench> wrenches =
        contactWrenches(surface, object.center(), object.size(), settings());
    if (variant_ == Variant::Normalized)
    {
        const EpsilonResult epsilon = wrenchSpaceEpsilon(wrenches);
        ows->valid = epsilon.valid;
        ows->reason = epsilon.reason;
        ows->reference = epsilon.epsilon;
        return ows;
    }
    ows->hull = wrenchHull(wrenches);
    ows->valid = ows->hull.valid;
    ows->reason = ows->hull.reason;
    ows->reference = variant_ == Variant::Volume ? ows->hull.volume : ows->hull.minOffsetFromCentroid();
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
    std::shared_ptr<const ObjectWrenchSpace> ows;
    if (needsObject())
    {
        if (!input.object)
            return zero(name() + " needs the object (its wrench space); got contacts alone");
        ows = objectWrenchSpace(*input.object);
        if (!ows || !ows->valid)
            return zero("no object wrench space: " + (ows ? ows->reason : std::string()));
        if (!(ows->reference > 0.0))
            return zero("the object wrench space does not contain the origin");
    }
    GraspQualityResult result;
    const std::vector<Wrench> wrenches = graspWrenches(input);
    if (simoxCompatible() || variant_ == Variant::Volume)
    {
        const WrenchHull gws = wrenchHull(wrenches);
        if (!gws.valid)
            return zero("no grasp wrench space: " + gws.reason);
        result.forceClosure = simoxCompatible() ? gws.containsOriginSimox()
                                                : gws.containsOriginStrictly(kInteriorMargin);
        if (variant_ == Variant::SimoxNormalized)
            result.quality = gws.minOffsetFromCentroid() / ows->reference;
        else if (variant_ == Variant::SimoxRaw)
            result.quality = gws.minOffsetFromCentroid();
        else
            result.quality = gws.volume / ows->reference;
    }
    else
    {
        // Most candidate grasps are no force closure: a plane through the origin with every
        // wrench on one side (separateOrigin) proves an epsilon of 0 without a hull, in some
        // microseconds. Seven wrenches at least, as the hull needs, so that too few still say so.
        if (wrenches.size() >= 7 && separateOrigin(wrenches).separated)
        {
            result.reason = "the origin is not inside the grasp wrench space (no force closure)";
            return result;
        }
        // From 12 wrenches (plus the axis extremes) up: 2-3 times faster than the whole hull of
        // a grasp's 30-60 wrenches, with the same epsilon.
        const EpsilonResult epsilon = wrenchSpaceEpsilon(wrenches, 12);
        if (!epsilon.valid)
            return zero("no grasp wrench space: " + epsilon.reason);
        result.forceClosure = epsilon.epsilon > kInteriorMargin;
        if (variant_ == Variant::Normalized)
            result.quality = epsilon.epsilon / ows->reference;
        else if (variant_ == Variant::Raw)
            result.quality = epsilon.epsilon;
        else
            result.quality = result.forceClosure ? 1.0 : 0.0;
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
