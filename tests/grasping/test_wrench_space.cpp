// The wrench-space measures against hand-computed values: a symmetric frictionless contact set on
// a cube whose hull is known in closed form, two opposing contacts on a box (and two opposing
// finger pads), three and four contacts on a sphere, Simox's variants and their quirks, the
// object wrench space cached with the object, and bad input (quality 0 with a reason).

#include <gtest/gtest.h>

#include <simox/geometry/primitives.hpp>
#include <simox/grasping/outward_normals.hpp>
#include <simox/grasping/wrench_space.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <thread>

using namespace simox::grasping;

namespace
{

GraspContact contact(const Eigen::Vector3d& position, const Eigen::Vector3d& outwardNormal)
{
    GraspContact c;
    c.position = position;
    c.normal = outwardNormal.normalized();
    return c;
}

/// Contacts and an object description (centre at the origin, size `size` mm).
GraspQualityInput input(std::vector<GraspContact> contacts, double size)
{
    GraspQualityInput in;
    in.contacts = std::move(contacts);
    in.objectSize = size;
    return in;
}

/// A cube of half-size a = 50 mm with two frictionless contacts on each face, at +-a/2 from the
/// face centre along one tangent, chosen so that each pair of opposite faces makes wrenches in
/// one plane: x faces (fx, ty), y faces (fy, tz), z faces (fz, tx). With torques divided by a
/// (k = 2 / size), each plane holds the rectangle (+-1, +-s), s = 1/2, and the hull is the free
/// sum of three such rectangles. Its facets are a1.x1 + a2.x2 + a3.x3 = 1 with a_i a facet
/// normal of rectangle i ((+-1, 0) or (0, +-1/s)), at distance 1 / sqrt(sum |a_i|^2) from the
/// origin: the nearest at 1 / sqrt(3 / s^2) = 1 / sqrt(12). The volume of a free sum of three
/// 2-D polygons is 2! 2! 2! / 6! times the product of their areas (4 s = 2): 64 / 720.
std::vector<GraspContact> symmetricCubeContacts()
{
    const double a = 50.0, c = 25.0;
    std::vector<GraspContact> contacts;
    for (double side : {1.0, -1.0})
        for (double t : {c, -c})
        {
            contacts.push_back(contact({side * a, 0, t}, {side, 0, 0}));
            contacts.push_back(contact({t, side * a, 0}, {0, side, 0}));
            contacts.push_back(contact({0, t, side * a}, {0, 0, side}));
        }
    return contacts;
}

std::shared_ptr<const simox::geometry::TriMesh> boxMesh(double x, double y, double z)
{
    return std::make_shared<const simox::geometry::TriMesh>(
        simox::geometry::tessellate(simox::geometry::Box{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)}));
}

} // namespace

TEST(WrenchHull, SymmetricFrictionlessCubeContactsHaveTheHandComputedEpsilonAndVolume)
{
    WrenchSpaceSettings frictionless;
    frictionless.mu = 0.0;
    const std::vector<Wrench> wrenches =
        contactWrenches(symmetricCubeContacts(), Eigen::Vector3d::Zero(), 100.0, frictionless);
    ASSERT_EQ(wrenches.size(), 12u); // mu = 0: one wrench per contact, the normal force
    const WrenchHull hull = wrenchHull(wrenches);
    ASSERT_TRUE(hull.valid) << hull.reason;
    EXPECT_NEAR(hull.epsilon(), 1.0 / std::sqrt(12.0), 1e-7);
    EXPECT_NEAR(hull.volume, 64.0 / 720.0, 1e-7);
    EXPECT_EQ(hull.numberOfVertices, 12u);
    // Symmetric: the vertex centroid is the origin, so Simox's offset equals the epsilon.
    EXPECT_NEAR(hull.vertexCentroid.norm(), 0.0, 1e-9);
    EXPECT_NEAR(hull.minOffsetFromCentroid(), hull.epsilon(), 1e-9);
    EXPECT_TRUE(hull.containsOriginStrictly());
    EXPECT_TRUE(hull.containsOriginSimox());
}

TEST(WrenchSpaceMeasure, RawEpsilonOfTheSymmetricSetAndItsForceClosure)
{
    WrenchSpaceRawQuality measure;
    measure.setParam("mu", 0.0);
    const GraspQualityResult r = measure.evaluate(input(symmetricCubeContacts(), 100.0));
    EXPECT_NEAR(r.quality, 1.0 / std::sqrt(12.0), 1e-7) << r.reason;
    EXPECT_TRUE(r.forceClosure);
    // Twice the unit force: every wrench, and so the epsilon, doubles.
    measure.setParam("unit_force", 2.0);
    EXPECT_NEAR(measure.evaluate(input(symmetricCubeContacts(), 100.0)).quality,
                2.0 / std::sqrt(12.0), 1e-7);
    measure.setParam("unit_force", 1.0);
    // Dropping one contact of a pair leaves that rectangle a triangle with the origin on its
    // edge: no force closure, epsilon 0.
    std::vector<GraspContact> fewer = symmetricCubeContacts();
    fewer.erase(fewer.begin());
    const GraspQualityResult open = measure.evaluate(input(fewer, 100.0));
    EXPECT_FALSE(open.forceClosure);
}

TEST(WrenchSpaceMeasure, FrictionConeHalfAngleIsAtanMuUnlessSimoxCompatible)
{
    GraspContact c = contact({0, 0, 50}, {0, 0, 1});
    for (double mu : {0.2, 0.35, 1.0})
    {
        WrenchSpaceSettings s;
        s.mu = mu;
        s.coneSamples = 6;
        std::vector<Wrench> fixed, simox;
        appendContactWrenches(c, Eigen::Vector3d::Zero(), 100.0, s, fixed);
        s.simoxCone = true;
        appendContactWrenches(c, Eigen::Vector3d::Zero(), 100.0, s, simox);
        ASSERT_EQ(fixed.size(), 6u);
        ASSERT_EQ(simox.size(), 6u);
        for (std::size_t i = 0; i < fixed.size(); ++i)
        {
            // Unit forces pushing into the object (-z), tilted by atan(mu), or 45 degrees.
            EXPECT_NEAR(fixed[i].head<3>().norm(), 1.0, 1e-12);
            EXPECT_NEAR(std::acos(-fixed[i][2]), std::atan(mu), 1e-12);
            EXPECT_NEAR(std::acos(-simox[i][2]), M_PI / 4.0, 1e-12);
            // Torque about the centre: k (p x g) with p = (0, 0, 0.05 m), k = 2 / 0.1 m.
            const Eigen::Vector3d torque = 20.0 * Eigen::Vector3d(0, 0, 0.05).cross(
                                                      Eigen::Vector3d(fixed[i].head<3>()));
            EXPECT_NEAR((fixed[i].tail<3>() - torque).norm(), 0.0, 1e-12);
        }
    }
}

TEST(WrenchSpaceMeasure, TwoOpposingPointContactsOnABox)
{
    // A 100 x 60 x 40 box squeezed at the centres of its x faces. With friction the wrenches
    // span 5 of 6 dimensions: no point contact resists a twist about the line through both
    // contacts, so in 6-D this is no force closure for any mu (the strict test); without
    // friction the two normal forces are all there is.
    const std::vector<GraspContact> squeeze{contact({50, 0, 0}, {1, 0, 0}),
                                            contact({-50, 0, 0}, {-1, 0, 0})};
    WrenchSpaceRawQuality fixed;
    fixed.setParam("mu", 0.5);
    const GraspQualityResult withFriction = fixed.evaluate(input(squeeze, 100.0));
    EXPECT_FALSE(withFriction.forceClosure);
    EXPECT_LT(withFriction.quality, 1e-6);
    fixed.setParam("mu", 0.0);
    const GraspQualityResult frictionless = fixed.evaluate(input(squeeze, 100.0));
    EXPECT_FALSE(frictionless.forceClosure);
    EXPECT_EQ(frictionless.quality, 0.0);
    EXPECT_EQ(frictionless.reason,
              "no grasp wrench space: expected at least 7 wrenches for a 6-D hull, got 2");
    // Simox's test counts the boundary: the origin lies in the flat (5-D) wrench space, so
    // Simox calls the squeeze force closure; and its 45-degree cone ignores mu = 0.
    WrenchSpaceRawSimoxQuality simox;
    simox.setParam("mu", 0.5);
    EXPECT_TRUE(simox.evaluate(input(squeeze, 100.0)).forceClosure);
    simox.setParam("mu", 0.0);
    EXPECT_TRUE(simox.evaluate(input(squeeze, 100.0)).forceClosure);
}

TEST(WrenchSpaceMeasure, TwoOpposingFingerPadsOnABoxAreForceClosureOnlyWithFriction)
{
    // Each finger touches its face at two points 20 mm apart: the pair resists the twist.
    const std::vector<GraspContact> pads{
        contact({50, 0, 10}, {1, 0, 0}), contact({50, 0, -10}, {1, 0, 0}),
        contact({-50, 0, 10}, {-1, 0, 0}), contact({-50, 0, -10}, {-1, 0, 0})};
    WrenchSpaceRawQuality measure;
    measure.setParam("mu", 0.5);
    const GraspQualityResult withFriction = measure.evaluate(input(pads, 100.0));
    EXPECT_TRUE(withFriction.forceClosure) << withFriction.reason;
    EXPECT_GT(withFriction.quality, 1e-3);
    measure.setParam("mu", 0.0);
    const GraspQualityResult frictionless = measure.evaluate(input(pads, 100.0));
    EXPECT_FALSE(frictionless.forceClosure);
    EXPECT_EQ(frictionless.quality, 0.0);
}

TEST(WrenchSpaceMeasure, ThreeAndFourContactsOnASphere)
{
    // Radius 50: every normal passes through the centre, so the normal forces alone make no
    // torque and only friction can hold the sphere.
    const double r = 50.0;
    std::vector<GraspContact> equator, tetrahedron, eight;
    for (int i = 0; i < 3; ++i)
    {
        const double angle = 2.0 * M_PI * i / 3.0;
        const Eigen::Vector3d n(std::cos(angle), std::sin(angle), 0.0);
        equator.push_back(contact(r * n, n));
    }
    for (const Eigen::Vector3d& v : {Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, -1, -1),
                                     Eigen::Vector3d(-1, 1, -1), Eigen::Vector3d(-1, -1, 1)})
        tetrahedron.push_back(contact(r * v.normalized(), v));
    for (int i = 0; i < 8; ++i)
    {
        const Eigen::Vector3d v(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
        eight.push_back(contact(r * v.normalized(), v));
    }
    WrenchSpaceRawQuality measure;
    measure.setParam("mu", 0.5);
    const GraspQualityResult three = measure.evaluate(input(equator, 2 * r));
    const GraspQualityResult four = measure.evaluate(input(tetrahedron, 2 * r));
    EXPECT_TRUE(three.forceClosure) << three.reason;
    EXPECT_TRUE(four.forceClosure) << four.reason;
    EXPECT_GT(three.quality, 1e-3);
    EXPECT_GT(four.quality, 1e-3);
    measure.setParam("mu", 0.0);
    // Frictionless: 3 or 4 wrenches are too few for a hull, and 8 lie in the 3-D force space.
    EXPECT_FALSE(measure.evaluate(input(equator, 2 * r)).forceClosure);
    EXPECT_FALSE(measure.evaluate(input(tetrahedron, 2 * r)).forceClosure);
    const GraspQualityResult flat = measure.evaluate(input(eight, 2 * r));
    EXPECT_FALSE(flat.forceClosure);
    EXPECT_LT(flat.quality, 1e-6);
}

TEST(WrenchSpaceMeasure, BadInputGivesZeroWithAReasonNeverAThrow)
{
    for (const std::string& name : qualityMeasureNames())
    {
        SCOPED_TRACE(name);
        const std::unique_ptr<GraspQualityMeasure> measure = makeQualityMeasure(name);
        const GraspQualityResult none = measure->evaluate(input({}, 100.0));
        EXPECT_EQ(none.quality, 0.0);
        EXPECT_FALSE(none.forceClosure);
        EXPECT_FALSE(none.reason.empty());
        std::vector<GraspContact> nan = symmetricCubeContacts();
        nan[3].position.x() = std::numeric_limits<double>::quiet_NaN();
        const GraspQualityResult bad = measure->evaluate(input(nan, 100.0));
        EXPECT_EQ(bad.quality, 0.0);
        EXPECT_EQ(bad.reason, "contact 3 is not finite (NaN or infinity)");
    }
    WrenchSpaceRawQuality raw;
    const GraspQualityResult one = raw.evaluate(input({contact({50, 0, 0}, {1, 0, 0})}, 100.0));
    EXPECT_EQ(one.reason, "expected at least 2 contacts, got 1");
    // Degenerate: the same contact three times (24 wrenches on one cone's rim) has no volume
    // worth the name; the measure rates it 0 instead of failing.
    const GraspContact same = contact({50, 0, 0}, {1, 0, 0});
    const GraspQualityResult degenerate = raw.evaluate(input({same, same, same}, 100.0));
    EXPECT_FALSE(degenerate.forceClosure);
    EXPECT_LT(degenerate.quality, 1e-6);
    // A normalised measure without the object says why.
    const GraspQualityResult noObject =
        WrenchSpaceQuality().evaluate(input(symmetricCubeContacts(), 100.0));
    EXPECT_EQ(noObject.quality, 0.0);
    EXPECT_EQ(noObject.reason, "wrench-space needs the object (its wrench space); got contacts alone");
    EXPECT_THROW(makeQualityMeasure("epsilon"), simox::Exception);
    EXPECT_THROW(GraspObject(std::make_shared<const simox::geometry::TriMesh>()), simox::Exception);
}

TEST(WrenchHull, FewerThanSevenOrNonFiniteWrenchesHaveNoHull)
{
    std::vector<Wrench> six(6, Wrench::Ones());
    EXPECT_EQ(wrenchHull(six).reason, "expected at least 7 wrenches for a 6-D hull, got 6");
    std::vector<Wrench> nan(8, Wrench::Ones());
    nan[2][4] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(wrenchHull(nan).valid);
    EXPECT_EQ(wrenchHull(nan).epsilon(), 0.0);
}

TEST(GraspObject, TheObjectWrenchSpaceIsMadeOncePerObjectAndSettings)
{
    const GraspObject box(boxMesh(100, 60, 40), "box");
    EXPECT_NEAR(box.size(), 100.0, 1e-9);
    EXPECT_NEAR(box.center().norm(), 0.0, 1e-9);
    WrenchSpaceQuality normalised;
    GraspQualityInput in;
    in.object = &box;
    in.contacts = {contact({50, 0, 10}, {1, 0, 0}), contact({50, 0, -10}, {1, 0, 0}),
                   contact({-50, 0, 10}, {-1, 0, 0}), contact({-50, 0, -10}, {-1, 0, 0})};
    const GraspQualityResult first = normalised.evaluate(in);
    EXPECT_EQ(box.numberOfPreparations(), 1u);
    EXPECT_EQ(normalised.evaluate(in).quality, first.quality);
    EXPECT_EQ(box.numberOfPreparations(), 1u);
    // The normalised quality is the raw epsilon over the object wrench space's.
    const auto ows = normalised.objectWrenchSpace(box);
    ASSERT_TRUE(ows && ows->valid) << (ows ? ows->reason : "");
    EXPECT_EQ(ows->faces, 12u);
    WrenchSpaceRawQuality raw;
    EXPECT_NEAR(first.quality, raw.evaluate(in).quality / ows->reference, 1e-12);
    // The epsilon from a part of the hull is the whole hull's.
    const std::vector<Wrench> surface = contactWrenches(
        surfaceContacts(box.mesh(), 300, 0), box.center(), box.size(), normalised.settings());
    EXPECT_NEAR(ows->reference, wrenchHull(surface).epsilon(), 1e-9);
    EXPECT_TRUE(first.forceClosure);
    EXPECT_GT(first.quality, 0.0);
    EXPECT_LE(first.quality, 1.0 + 1e-9); // a grasp holds no better than the whole surface
    // Other settings are another wrench space; the same measure in threads shares one.
    normalised.setParam("mu", 0.8);
    normalised.evaluate(in);
    EXPECT_EQ(box.numberOfPreparations(), 2u);
    WrenchSpaceVolumeQuality volume;
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&] { volume.evaluate(in); });
    for (std::thread& t : threads)
        t.join();
    EXPECT_EQ(box.numberOfPreparations(), 3u);
}

TEST(GraspQualityPlugins, EveryMeasureIsBuiltInAndTheDefaultIsWrenchSpace)
{
    simox::plugin::PluginRegistry registry;
    simox::plugin::registerBuiltinPlugins(registry);
    for (const std::string& name : qualityMeasureNames())
    {
        EXPECT_TRUE(registry.contains("grasp-quality", name)) << name;
        const auto made = registry.create<GraspQualityMeasure>(name);
        ASSERT_TRUE(made);
        EXPECT_EQ(made->name(), name);
    }
    EXPECT_EQ(simox::plugin::Config().backend("grasp-quality"), "wrench-space");
    WrenchSpaceQuality measure;
    EXPECT_THROW(measure.setParam("mu", -1.0), simox::Exception);
    EXPECT_THROW(measure.setParam("cone_samples", 0), simox::Exception);
    EXPECT_EQ(measure.params().size(), 5u);
}

TEST(OutwardFaceNormals, FacesWoundTheWrongWayAreTurnedOut)
{
    // A 100 x 60 x 40 box with every other triangle's winding reversed (as ArmarIII's rice box
    // winds opposite faces alike), and the whole box inside out.
    simox::geometry::TriMesh box = *boxMesh(100, 60, 40);
    for (std::size_t f = 0; f < box.triangles.size(); f += 2)
        std::swap(box.triangles[f][1], box.triangles[f][2]);
    for (int inverted = 0; inverted < 2; ++inverted)
    {
        if (inverted)
            for (auto& t : box.triangles)
                std::swap(t[1], t[2]);
        const std::vector<Eigen::Vector3d> normals = outwardFaceNormals(box);
        ASSERT_EQ(normals.size(), 12u);
        for (std::size_t f = 0; f < normals.size(); ++f)
        {
            const auto& t = box.triangles[f];
            const Eigen::Vector3d centroid =
                (box.vertices[t[0]] + box.vertices[t[1]] + box.vertices[t[2]]).cast<double>() / 3.0;
            EXPECT_NEAR(normals[f].norm(), 1.0, 1e-12);
            // The face normal of a box centred at the origin points along its centroid's
            // largest relative coordinate.
            const Eigen::Vector3d relative = centroid.cwiseQuotient(Eigen::Vector3d(50, 30, 20));
            Eigen::Index axis = 0;
            relative.cwiseAbs().maxCoeff(&axis);
            EXPECT_NEAR(normals[f][axis], relative[axis] > 0 ? 1.0 : -1.0, 1e-9) << "face " << f;
        }
    }
    // The object wrench space of the mis-wound box holds the origin.
    const GraspObject object(std::make_shared<const simox::geometry::TriMesh>(box));
    EXPECT_GT(WrenchSpaceQuality().objectWrenchSpace(object)->reference, 0.01);
}

TEST(WrenchSpaceEpsilon, GrowingASubsetGivesTheWholeHullsEpsilon)
{
    // A sphere of 80 faces with friction cones: 640 wrenches, started from 40 of them.
    const auto sphere = std::make_shared<const simox::geometry::TriMesh>(
        simox::geometry::tessellate(simox::geometry::Sphere{50.0f}));
    const GraspObject object(sphere);
    WrenchSpaceSettings settings;
    std::vector<GraspContact> surface = surfaceContacts(*sphere, 60, 3);
    const std::vector<Wrench> wrenches =
        contactWrenches(surface, object.center(), object.size(), settings);
    const WrenchHull whole = wrenchHullFacets(wrenches);
    ASSERT_TRUE(whole.valid) << whole.reason;
    const EpsilonResult part = wrenchSpaceEpsilon(wrenches, 40);
    ASSERT_TRUE(part.valid) << part.reason;
    EXPECT_GT(part.rounds, 1);
    EXPECT_LT(part.subsetPoints, wrenches.size());
    EXPECT_NEAR(part.epsilon, whole.epsilon(), 1e-9);
    EXPECT_GT(part.epsilon, 0.0);
    // Points all on one side of the origin: epsilon 0, as the whole hull says.
    std::vector<GraspContact> top;
    for (const GraspContact& c : surface)
        if (c.normal.z() > 0.3)
            top.push_back(c);
    const std::vector<Wrench> oneSide = contactWrenches(top, object.center(), object.size(), settings);
    EXPECT_EQ(wrenchSpaceEpsilon(oneSide, 16).epsilon, 0.0);
    EXPECT_EQ(wrenchHullFacets(oneSide).epsilon(), 0.0);
}

TEST(SeparateOrigin, HandMadePointSets)
{
    // Every point has x >= 1: -x separates them from the origin by at least 1 / |x|-ish.
    std::vector<Wrench> right;
    for (int i = 0; i < 12; ++i)
    {
        Wrench w = Wrench::Zero();
        w[0] = 1.0 + 0.1 * i;
        w[1 + i % 5] = (i % 2 ? 1.0 : -1.0) * (1 + i);
        right.push_back(w);
    }
    const SeparationResult s = separateOrigin(right);
    ASSERT_TRUE(s.separated);
    EXPECT_NEAR(s.direction.norm(), 1.0, 1e-12);
    double highest = -std::numeric_limits<double>::infinity();
    for (const Wrench& w : right)
        highest = std::max(highest, s.direction.dot(w));
    EXPECT_LT(highest, 0.0);
    EXPECT_NEAR(highest, -s.margin, 1e-12);
    // The cross polytope (+-e_i) holds the origin: nothing separates it.
    std::vector<Wrench> cross;
    for (int k = 0; k < 6; ++k)
        for (double sign : {1.0, -1.0})
        {
            Wrench w = Wrench::Zero();
            w[k] = sign;
            cross.push_back(w);
        }
    EXPECT_FALSE(separateOrigin(cross, 1000).separated);
    // The origin on the boundary (a face of the cross polytope shifted to touch it) is not
    // "separated" either: the hull then says epsilon 0.
    std::vector<Wrench> touching = cross;
    for (Wrench& w : touching)
        w[0] += 1.0;
    EXPECT_FALSE(separateOrigin(touching, 1000).separated);
    EXPECT_FALSE(separateOrigin({}).separated);
    Wrench nan = Wrench::Constant(std::numeric_limits<double>::quiet_NaN());
    EXPECT_FALSE(separateOrigin({nan, nan}).separated);
}

TEST(WrenchSpaceMeasure, TheFastPathEqualsTheWholeHullOverRandomContactSets)
{
    // 120 random contact sets of 2-6 contacts on a sphere of radius 50 mm (normals tilted up to
    // 30 degrees; half the sets on one hemisphere, so many are no force closure), rated by the
    // measures (separateOrigin, then the grown subset hull) and by the whole hull of their
    // wrenches: the same quality to 1e-9 and the same force closure.
    const auto sphere = std::make_shared<const simox::geometry::TriMesh>(
        simox::geometry::tessellate(simox::geometry::Sphere{50.0f}));
    const GraspObject object(sphere);
    const WrenchSpaceQuality normalized;
    const WrenchSpaceRawQuality raw;
    const ForceClosureQuality closure;
    const double reference = normalized.objectWrenchSpace(object)->reference;
    ASSERT_GT(reference, 0.0);
    std::mt19937_64 random(5);
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    int closed = 0, open = 0, separated = 0;
    for (int set = 0; set < 120; ++set)
    {
        const int count = 2 + static_cast<int>(uniform(random) * 5);
        const bool hemisphere = set % 2 == 0;
        GraspQualityInput in;
        in.object = &object;
        for (int c = 0; c < count; ++c)
        {
            Eigen::Vector3d p(gauss(random), gauss(random), gauss(random));
            p.normalize();
            if (hemisphere)
                p.z() = std::abs(p.z()) + 0.2;
            p.normalize();
            Eigen::Vector3d tilt(gauss(random), gauss(random), gauss(random));
            tilt -= tilt.dot(p) * p;
            const Eigen::Vector3d n = (p + std::tan(0.5 * uniform(random)) * tilt.normalized()).normalized();
            in.contacts.push_back(contact(object.center() + 50.0 * p, n));
        }
        const std::vector<Wrench> wrenches = normalized.graspWrenches(in);
        const WrenchHull hull = wrenchHullFacets(wrenches); // the epsilon needs no volume
        const double epsilon = hull.valid ? hull.epsilon() : 0.0;
        const bool forceClosure = epsilon > 1e-6;
        const GraspQualityResult n = normalized.evaluate(in);
        const GraspQualityResult r = raw.evaluate(in);
        const GraspQualityResult f = closure.evaluate(in);
        EXPECT_NEAR(n.quality, epsilon / reference, 1e-9) << "set " << set;
        EXPECT_NEAR(r.quality, epsilon, 1e-9) << "set " << set;
        EXPECT_EQ(n.forceClosure, forceClosure) << "set " << set;
        EXPECT_EQ(r.forceClosure, forceClosure) << "set " << set;
        EXPECT_EQ(f.quality, forceClosure ? 1.0 : 0.0) << "set " << set;
        if (n.quality == 0.0)
        {
            EXPECT_FALSE(n.reason.empty()) << "set " << set;
        }
        (forceClosure ? closed : open) += 1;
        if (wrenches.size() >= 7 && separateOrigin(wrenches).separated)
        {
            ++separated;
            EXPECT_EQ(epsilon, 0.0) << "set " << set << ": separated, yet the hull holds the origin";
        }
    }
    // Both kinds occur, and the fast refusal answered most of the open ones.
    EXPECT_GT(closed, 15);
    EXPECT_GT(open, 15);
    EXPECT_GT(separated, open / 2);
}
