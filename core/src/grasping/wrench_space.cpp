#include <simox/grasping/outward_normals.hpp>
#include <simox/grasping/wrench_space.hpp>

extern "C"
{
#include <libqhull_r/qhull_ra.h>
}

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <random>

namespace simox::grasping
{

namespace
{

/// Two unit vectors that complete `n` to a right-handed frame.
void tangents(const Eigen::Vector3d& n, Eigen::Vector3d& u, Eigen::Vector3d& v)
{
    const Eigen::Vector3d helper =
        std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    u = n.cross(helper).normalized();
    v = n.cross(u);
}

} // namespace

void appendContactWrenches(const GraspContact& contact, const Eigen::Vector3d& center,
                           double objectSize, const WrenchSpaceSettings& settings,
                           std::vector<Wrench>& out)
{
    if (!(contact.force > 0.0) || !contact.position.allFinite() || !contact.normal.allFinite() ||
        contact.normal.norm() == 0.0)
        return;
    const Eigen::Vector3d n = contact.normal.normalized();
    const Eigen::Vector3d p = (contact.position - center) / 1000.0;
    const double k = objectSize > 0.0 ? 2.0 / (objectSize / 1000.0) : 1.0;
    const double alpha = std::atan(std::max(settings.mu, 0.0));
    const double height = std::cos(alpha);
    const double radius = settings.simoxCone ? std::cos(alpha) : std::sin(alpha);
    auto add = [&](const Eigen::Vector3d& outwards)
    {
        // The finger pushes into the object: against the outward cone direction.
        const Eigen::Vector3d g = -settings.unitForce * outwards.normalized();
        Wrench w;
        w.head<3>() = g;
        w.tail<3>() = k * p.cross(g);
        out.push_back(w);
    };
    if (radius <= 0.0 || settings.coneSamples <= 0)
    {
        add(n);
        return;
    }
    Eigen::Vector3d u, v;
    tangents(n, u, v);
    for (int i = 0; i < settings.coneSamples; ++i)
    {
        const double angle = 2.0 * M_PI * i / settings.coneSamples;
        add(height * n + radius * (std::cos(angle) * u + std::sin(angle) * v));
    }
}

std::vector<Wrench> contactWrenches(const std::vector<GraspContact>& contacts,
                                    const Eigen::Vector3d& center, double objectSize,
                                    const WrenchSpaceSettings& settings)
{
    std::vector<Wrench> wrenches;
    wrenches.reserve(contacts.size() * static_cast<std::size_t>(std::max(settings.coneSamples, 1)));
    for (const GraspContact& c : contacts)
        appendContactWrenches(c, center, objectSize, settings, wrenches);
    return wrenches;
}

double WrenchHull::epsilon() const
{
    if (!valid || facets.empty())
        return 0.0;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Facet& f : facets)
    {
        if (f.offset >= 0.0)
            return 0.0; // the origin is on or outside this facet's plane
        nearest = std::min(nearest, -f.offset);
    }
    return nearest;
}

bool WrenchHull::containsOriginStrictly(double margin) const
{
    return epsilon() > margin;
}

double WrenchHull::minOffsetFromCentroid() const
{
    if (!valid)
        return 0.0;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Facet& f : facets)
    {
        const double distance = f.normal.dot(vertexCentroid) + f.offset;
        if (distance > 0.0)
            continue; // the centroid on the wrong side, skipped as Simox does
        nearest = std::min(nearest, -distance);
    }
    return std::isinf(nearest) ? 0.0 : nearest;
}

bool WrenchHull::containsOriginSimox(double tolerance) const
{
    if (!valid || facets.empty())
        return false;
    return std::all_of(facets.begin(), facets.end(),
                       [&](const Facet& f) { return f.offset <= tolerance; });
}

namespace
{

WrenchHull computeHull(const std::vector<Wrench>& points, bool withVolume)
{
    WrenchHull hull;
    if (points.size() < 7)
    {
        hull.reason = "expected at least 7 wrenches for a 6-D hull, got " +
                      std::to_string(points.size());
        return hull;
    }
    std::vector<coordT> coordinates;
    coordinates.reserve(points.size() * 6);
    for (const Wrench& w : points)
    {
        if (!w.allFinite())
        {
            hull.reason = "a wrench is not finite (NaN or infinite contact)";
            return hull;
        }
        coordinates.insert(coordinates.end(), w.data(), w.data() + 6);
    }
    // qhull's messages go to a memory stream, so that a failure becomes the reason.
    char* messages = nullptr;
    std::size_t messagesSize = 0;
    FILE* errors = open_memstream(&messages, &messagesSize);
    qhT qhStorage;
    qhT* qh = &qhStorage;
    qh_zero(qh, errors);
    char flags[] = "qhull QJ Pp";
    const int exitCode = qh_new_qhull(qh, 6, static_cast<int>(points.size()), coordinates.data(),
                                      False, flags, nullptr, errors);
    if (exitCode == 0)
    {
        if (withVolume)
        {
            qh_getarea(qh, qh->facet_list);
            hull.volume = qh->totvol;
        }
        facetT* facet = nullptr;
        FORALLfacets
        {
            WrenchHull::Facet f;
            for (int k = 0; k < 6; ++k)
                f.normal[k] = facet->normal[k];
            f.offset = facet->offset;
            hull.facets.push_back(f);
        }
        vertexT* vertex = nullptr;
        FORALLvertices
        {
            for (int k = 0; k < 6; ++k)
                hull.vertexCentroid[k] += vertex->point[k];
            ++hull.numberOfVertices;
        }
        if (hull.numberOfVertices > 0)
            hull.vertexCentroid /= static_cast<double>(hull.numberOfVertices);
        hull.valid = !hull.facets.empty() && (!withVolume || hull.volume > 0.0);
        if (!hull.valid)
            hull.reason = "the wrench space has no volume";
    }
    qh_freeqhull(qh, !qh_ALL);
    int currentLong = 0, totalLong = 0;
    qh_memfreeshort(qh, &currentLong, &totalLong);
    std::fclose(errors);
    if (exitCode != 0)
    {
        std::string text(messages ? messages : "", messagesSize);
        const std::size_t end = text.find('\n', text.find_first_not_of("\n "));
        text = text.substr(0, end);
        hull.reason = "qhull failed (code " + std::to_string(exitCode) + ")" +
                      (text.empty() ? std::string() : ": " + text);
    }
    std::free(messages);
    return hull;
}

} // namespace

WrenchHull wrenchHull(const std::vector<Wrench>& points)
{
    return computeHull(points, true);
}

WrenchHull wrenchHullFacets(const std::vector<Wrench>& points)
{
    return computeHull(points, false);
}

EpsilonResult wrenchSpaceEpsilon(const std::vector<Wrench>& points, std::size_t startPoints)
{
    EpsilonResult result;
    for (const Wrench& w : points)
        if (!w.allFinite())
        {
            result.reason = "a wrench is not finite (NaN or infinite contact)";
            return result;
        }
    std::vector<std::uint8_t> inSubset(points.size(), 0);
    std::vector<Wrench> subset;
    auto take = [&](std::size_t i)
    {
        if (!inSubset[i])
        {
            inSubset[i] = 1;
            subset.push_back(points[i]);
        }
    };
    const std::size_t stride = std::max<std::size_t>(1, points.size() / std::max<std::size_t>(startPoints, 7));
    for (std::size_t i = 0; i < points.size(); i += stride)
        take(i);
    // The extreme points along each axis, so the first hull already spans every direction.
    for (int k = 0; k < 6 && !points.empty(); ++k)
    {
        std::size_t lo = 0, hi = 0;
        for (std::size_t i = 1; i < points.size(); ++i)
        {
            if (points[i][k] < points[lo][k])
                lo = i;
            if (points[i][k] > points[hi][k])
                hi = i;
        }
        take(lo);
        take(hi);
    }
    constexpr std::size_t kFacetsPerRound = 24;
    constexpr double kBeyond = 1e-9;
    std::vector<std::pair<double, std::size_t>> nearest;
    for (;;)
    {
        ++result.rounds;
        const WrenchHull hull = wrenchHullFacets(subset);
        result.subsetPoints = subset.size();
        if (!hull.valid)
        {
            if (subset.size() == points.size())
            {
                result.reason = hull.reason;
                return result;
            }
            for (std::size_t i = 0; i < points.size(); ++i)
                take(i); // a degenerate subset: fall back to every point
            continue;
        }
        nearest.clear();
        for (std::size_t f = 0; f < hull.facets.size(); ++f)
            nearest.emplace_back(-hull.facets[f].offset, f);
        const std::size_t count = std::min(kFacetsPerRound, nearest.size());
        std::partial_sort(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(count),
                          nearest.end());
        bool nearestSupported = true;
        std::size_t added = 0;
        for (std::size_t r = 0; r < count; ++r)
        {
            const WrenchHull::Facet& facet = hull.facets[nearest[r].second];
            double farthest = kBeyond;
            std::size_t pick = points.size();
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                if (inSubset[i])
                    continue;
                const double beyond = facet.normal.dot(points[i]) + facet.offset;
                if (beyond > farthest)
                {
                    farthest = beyond;
                    pick = i;
                }
            }
            if (pick == points.size())
            {
                if (r == 0)
                    break; // the nearest facet supports every point: done
                continue;
            }
            if (r == 0)
                nearestSupported = false;
            if (!inSubset[pick])
            {
                take(pick);
                ++added;
            }
        }
        if (nearestSupported || added == 0)
        {
            result.valid = true;
            result.epsilon = std::max(0.0, nearest.front().first);
            return result;
        }
    }
}

SeparationResult separateOrigin(const std::vector<Wrench>& points, int maxIterations)
{
    SeparationResult result;
    if (points.empty())
        return result;
    for (const Wrench& w : points)
        if (!w.allFinite())
            return result;
    // Gilbert: x moves towards the point of conv(points) nearest the origin. Whenever every
    // point lies beyond the plane through the origin normal to x, -x separates.
    std::size_t start = 0;
    double scale = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        scale = std::max(scale, points[i].squaredNorm());
        if (points[i].squaredNorm() < points[start].squaredNorm())
            start = i;
    }
    Wrench x = points[start];
    // Below this |x|^2 the origin is inside or too close to the boundary to tell here.
    const double tiny = 1e-18 * scale;
    for (int it = 0; it < maxIterations; ++it)
    {
        ++result.iterations;
        const double xx = x.squaredNorm();
        if (!(xx > tiny))
            return result;
        std::size_t best = 0;
        double lowest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            const double s = x.dot(points[i]);
            if (s < lowest)
            {
                lowest = s;
                best = i;
            }
        }
        // A margin above rounding (relative 1e-12; qhull's joggle is some 7e-12).
        if (lowest > 1e-12 * std::sqrt(xx * scale))
        {
            const double norm = std::sqrt(xx);
            result.separated = true;
            result.direction = -x / norm;
            result.margin = lowest / norm;
            return result;
        }
        // The segment from x to the point least along x: its point nearest the origin.
        const Wrench d = points[best] - x;
        const double dd = d.squaredNorm();
        if (!(dd > 0.0))
            return result;
        const double t = std::clamp(-x.dot(d) / dd, 0.0, 1.0);
        if (t == 0.0)
            return result; // x is the nearest point: the origin is on conv(points)'s boundary
        x += t * d;
    }
    return result;
}

std::vector<GraspContact> surfaceContacts(const geometry::TriMesh& mesh, std::size_t maxFaces,
                                          std::uint64_t seed)
{
    std::vector<std::size_t> faces(mesh.triangles.size());
    std::iota(faces.begin(), faces.end(), std::size_t{0});
    if (faces.size() > maxFaces)
    {
        std::mt19937_64 generator(seed);
        std::shuffle(faces.begin(), faces.end(), generator);
        faces.resize(maxFaces);
        std::sort(faces.begin(), faces.end());
    }
    const std::vector<Eigen::Vector3d> normals = outwardFaceNormals(mesh);
    std::vector<GraspContact> contacts;
    contacts.reserve(faces.size());
    for (std::size_t f : faces)
    {
        if (normals[f].isZero())
            continue;
        const geometry::TriMesh::Triangle& t = mesh.triangles[f];
        GraspContact contact;
        contact.position = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]).cast<double>() / 3.0;
        contact.normal = normals[f];
        contacts.push_back(contact);
    }
    return contacts;
}

} // namespace simox::grasping
