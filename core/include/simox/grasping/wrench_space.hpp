#pragma once
// Grasp and object wrench spaces: the 6-D wrenches of friction cones at contacts, their convex
// hull (qhull), and the numbers read off the hull (epsilon, volume, force closure).

#include <simox/core/export.hpp>
#include <simox/geometry/tri_mesh.hpp>
#include <simox/grasping/grasp_contact.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace simox::grasping
{

/// (force, torque): force in units of the unit force, torque about the object's centre divided by
/// half the object's size in metres (so force and torque parts have comparable ranges).
using Wrench = Eigen::Matrix<double, 6, 1>;

struct WrenchSpaceSettings
{
    /// Coulomb friction coefficient: the cone's half-angle is atan(mu).
    double mu = 0.35;
    /// Force directions sampled around each cone's rim.
    int coneSamples = 8;
    /// The magnitude of every contact force.
    double unitForce = 1.0;
    /// Simox's cone: rim radius cos(atan mu) instead of sin(atan mu), so a 45-degree cone
    /// whatever mu is (docs/grasping.md).
    bool simoxCone = false;
};

/// The wrenches of one contact's friction cone appended to `out`: one per rim direction (just
/// the normal force when mu = 0), force g pushing into the object, wrench (g, k p x g) with
/// p = position - center in metres and k = 2 / (objectSize in m) (1 for size 0). A contact with
/// force <= 0 (a finger that does not push into the object) adds nothing.
SIMOX_CORE_EXPORT void appendContactWrenches(const GraspContact& contact,
                                             const Eigen::Vector3d& center, double objectSize,
                                             const WrenchSpaceSettings& settings,
                                             std::vector<Wrench>& out);

SIMOX_CORE_EXPORT std::vector<Wrench> contactWrenches(const std::vector<GraspContact>& contacts,
                                                      const Eigen::Vector3d& center,
                                                      double objectSize,
                                                      const WrenchSpaceSettings& settings);

/// The convex hull of a set of wrenches.
struct WrenchHull
{
    struct Facet
    {
        /// Outward unit normal; a point x lies at signed distance normal.x + offset.
        Wrench normal = Wrench::Zero();
        double offset = 0.0;
    };
    /// False when there was no 6-D hull: too few or non-finite wrenches, or qhull failed.
    bool valid = false;
    /// Why there is no hull ("" when there is one).
    std::string reason;
    std::vector<Facet> facets;
    double volume = 0.0;
    /// Mean of the hull's vertices.
    Wrench vertexCentroid = Wrench::Zero();
    std::size_t numberOfVertices = 0;

    /// The Ferrari-Canny epsilon: the distance from the origin to the nearest facet when the
    /// origin is inside, 0 otherwise (and without a hull).
    SIMOX_CORE_EXPORT double epsilon() const;
    /// True when the origin is inside by more than `margin` (strict force closure).
    SIMOX_CORE_EXPORT bool containsOriginStrictly(double margin = 1e-6) const;
    /// Simox's minOffset: the distance from the vertex centroid to the nearest facet plane,
    /// facets with the centroid outside skipped; 0 without a hull.
    SIMOX_CORE_EXPORT double minOffsetFromCentroid() const;
    /// Simox's force-closure test: every facet has the origin at signed distance <= tolerance
    /// (inside or on the boundary).
    SIMOX_CORE_EXPORT bool containsOriginSimox(double tolerance = 1e-4) const;
};

/// The 6-D convex hull of `points` (qhull, joggled input "QJ", so the facets are simplices).
/// Never throws for bad points: fewer than 7, a non-finite one, or a qhull failure give
/// valid = false and the reason.
SIMOX_CORE_EXPORT WrenchHull wrenchHull(const std::vector<Wrench>& points);
/// The same without the volume (which costs a determinant per facet), for callers that only
/// read facets.
SIMOX_CORE_EXPORT WrenchHull wrenchHullFacets(const std::vector<Wrench>& points);

/// The Ferrari-Canny epsilon of conv(points) without the whole hull, for large point sets (the
/// object wrench space's hull has some 400,000 facets): the hull of a subset is grown by the
/// points beyond its nearest facets until its nearest facet has no point beyond it. That facet's
/// plane then supports every point, so it is a facet plane of the whole hull, and the subset's
/// in-ball lies in the whole hull: the epsilon is exact (up to qhull's joggle).
struct EpsilonResult
{
    bool valid = false;
    std::string reason;
    /// 0 when the origin is not strictly inside.
    double epsilon = 0.0;
    /// Points in the last subset hull, and the hulls computed.
    std::size_t subsetPoints = 0;
    int rounds = 0;
};

/// `startPoints`: the first subset's size (every k-th point); all points when there are fewer.
SIMOX_CORE_EXPORT EpsilonResult wrenchSpaceEpsilon(const std::vector<Wrench>& points,
                                                   std::size_t startPoints = 48);

/// A certificate that the origin lies outside conv(points), without a hull: a direction u with
/// u.w < 0 for every point (then a facet of the hull has the origin outside it, so the epsilon
/// is 0 and there is no force closure). Searched by Gilbert's minimum-norm iteration over the
/// points (a 6-D GJK without simplices), at most `maxIterations` steps of one pass each. False
/// means none was found: the origin may be inside, on the boundary, or outside but close to
/// the hull; the caller then asks the hull.
struct SeparationResult
{
    bool separated = false;
    /// Unit direction with max_i u.w_i = -margin < 0 when separated.
    Wrench direction = Wrench::Zero();
    double margin = 0.0;
    int iterations = 0;
};
SIMOX_CORE_EXPORT SeparationResult separateOrigin(const std::vector<Wrench>& points,
                                                  int maxIterations = 64);

/// The surface contacts of the object wrench space: the centroid and outward normal
/// (outwardFaceNormals) of up to
/// `maxFaces` distinct faces of `mesh` (all when it has fewer; otherwise chosen at random with
/// `seed`), force 1. Degenerate faces (no area) are skipped.
SIMOX_CORE_EXPORT std::vector<GraspContact> surfaceContacts(const geometry::TriMesh& mesh,
                                                            std::size_t maxFaces,
                                                            std::uint64_t seed);

} // namespace simox::grasping
