#include <simox/geometry/convex_hull.hpp>
#include <simox/geometry/mesh_operations.hpp>

#include <simox/core/exception.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace simox::geometry
{
namespace
{

using Vec = Eigen::Vector3d;

struct Face
{
    std::array<std::uint32_t, 3> v;
    Vec normal;
    double offset = 0.0; // normal · x = offset on the plane
    bool alive = true;
    std::vector<std::uint32_t> outside;
    std::uint64_t visitedMark = 0;
};

std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
{
    return (static_cast<std::uint64_t>(a) << 32) | b;
}

/// Quickhull (Barber, Dobkin, Huhdanpaa 1996) over double copies of the input.
class QuickHull
{
public:
    QuickHull(const std::vector<Eigen::Vector3f>& input) : points_(input.size())
    {
        for (std::size_t i = 0; i < input.size(); ++i)
        {
            if (!input[i].allFinite())
                throw simox::Exception(
                    "convex hull: point " + std::to_string(i) + " is not finite");
            points_[i] = input[i].cast<double>();
        }
    }

    ConvexHull run()
    {
        if (points_.size() < 4)
            throw simox::Exception(
                "convex hull: expected at least 4 points, got " + std::to_string(points_.size()));
        double scale = 0.0;
        for (const Vec& p : points_)
            scale = std::max(scale, p.cwiseAbs().maxCoeff());
        epsilon_ = 3.0 * std::max(scale, 1e-30) * 1e-12 * 1e3; // ~1e-9 relative
        buildInitialSimplex();
        std::size_t faceIndex = 0;
        while (faceIndex < faces_.size())
        {
            if (!faces_[faceIndex].alive || faces_[faceIndex].outside.empty())
            {
                ++faceIndex;
                continue;
            }
            addPoint(faceIndex);
        }
        return collect();
    }

private:
    double distance(const Face& f, const Vec& p) const { return f.normal.dot(p) - f.offset; }

    std::uint32_t makeFace(std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
        Face f;
        f.v = {a, b, c};
        const Vec n = (points_[b] - points_[a]).cross(points_[c] - points_[a]);
        const double length = n.norm();
        f.normal = length > 0.0 ? Vec(n / length) : Vec::Zero();
        // Offset from the centroid is more accurate than from one vertex.
        f.offset = f.normal.dot((points_[a] + points_[b] + points_[c]) / 3.0);
        const auto index = static_cast<std::uint32_t>(faces_.size());
        faces_.push_back(std::move(f));
        edges_[edgeKey(a, b)] = index;
        edges_[edgeKey(b, c)] = index;
        edges_[edgeKey(c, a)] = index;
        return index;
    }

    void buildInitialSimplex()
    {
        const std::size_t n = points_.size();
        // Extreme points along the axes, then the farthest from their line and plane.
        std::size_t i0 = 0, i1 = 0;
        double best = -1.0;
        for (int axis = 0; axis < 3; ++axis)
        {
            std::size_t lo = 0, hi = 0;
            for (std::size_t i = 1; i < n; ++i)
            {
                if (points_[i][axis] < points_[lo][axis])
                    lo = i;
                if (points_[i][axis] > points_[hi][axis])
                    hi = i;
            }
            const double d = (points_[hi] - points_[lo]).squaredNorm();
            if (d > best)
            {
                best = d;
                i0 = lo;
                i1 = hi;
            }
        }
        if (best <= epsilon_ * epsilon_)
            throw simox::Exception(
                "convex hull: the points span no volume (all coincide)");
        const Vec lineDir = (points_[i1] - points_[i0]).normalized();
        std::size_t i2 = 0;
        best = -1.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double d = (points_[i] - points_[i0]).cross(lineDir).squaredNorm();
            if (d > best)
            {
                best = d;
                i2 = i;
            }
        }
        if (best <= epsilon_ * epsilon_)
            throw simox::Exception(
                "convex hull: the points span no volume (all on one line)");
        const Vec planeNormal =
            (points_[i1] - points_[i0]).cross(points_[i2] - points_[i0]).normalized();
        std::size_t i3 = 0;
        best = -1.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double d = std::abs(planeNormal.dot(points_[i] - points_[i0]));
            if (d > best)
            {
                best = d;
                i3 = i;
            }
        }
        if (best <= epsilon_)
            throw simox::Exception(
                "convex hull: the points span no volume (all on one plane)");

        auto a = static_cast<std::uint32_t>(i0), b = static_cast<std::uint32_t>(i1),
             c = static_cast<std::uint32_t>(i2), d = static_cast<std::uint32_t>(i3);
        if (planeNormal.dot(points_[d] - points_[a]) > 0.0)
            std::swap(b, c); // make (a, b, c) face away from d
        makeFace(a, b, c);
        makeFace(a, d, b);
        makeFace(b, d, c);
        makeFace(c, d, a);

        for (std::size_t i = 0; i < n; ++i)
        {
            if (i == a || i == b || i == c || i == d)
                continue;
            assign(static_cast<std::uint32_t>(i), {0, 1, 2, 3});
        }
    }

    void assign(std::uint32_t point, const std::vector<std::uint32_t>& candidates)
    {
        double bestDistance = epsilon_;
        std::int64_t bestFace = -1;
        for (std::uint32_t f : candidates)
        {
            if (!faces_[f].alive)
                continue;
            const double d = distance(faces_[f], points_[point]);
            if (d > bestDistance)
            {
                bestDistance = d;
                bestFace = f;
            }
        }
        if (bestFace >= 0)
            faces_[static_cast<std::size_t>(bestFace)].outside.push_back(point);
    }

    void addPoint(std::size_t startFace)
    {
        Face& start = faces_[startFace];
        // The farthest outside point of this face is a hull vertex.
        std::uint32_t eye = start.outside.front();
        double far = distance(start, points_[eye]);
        for (std::uint32_t p : start.outside)
        {
            const double d = distance(start, points_[p]);
            if (d > far)
            {
                far = d;
                eye = p;
            }
        }
        const Vec& eyePoint = points_[eye];

        // Faces the eye sees, found by flooding from the start face over shared edges.
        ++mark_;
        std::vector<std::uint32_t> visible{static_cast<std::uint32_t>(startFace)};
        faces_[startFace].visitedMark = mark_;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> horizon;
        for (std::size_t k = 0; k < visible.size(); ++k)
        {
            const std::array<std::uint32_t, 3> v = faces_[visible[k]].v;
            for (int e = 0; e < 3; ++e)
            {
                const std::uint32_t from = v[static_cast<std::size_t>(e)];
                const std::uint32_t to = v[static_cast<std::size_t>((e + 1) % 3)];
                const std::uint32_t neighbour = edges_.at(edgeKey(to, from));
                Face& nf = faces_[neighbour];
                if (nf.visitedMark == mark_)
                    continue;
                if (distance(nf, eyePoint) > epsilon_)
                {
                    nf.visitedMark = mark_;
                    visible.push_back(neighbour);
                }
            }
        }
        // Horizon: edges of visible faces whose neighbour is not visible, kept in order.
        for (std::uint32_t f : visible)
        {
            const std::array<std::uint32_t, 3> v = faces_[f].v;
            for (int e = 0; e < 3; ++e)
            {
                const std::uint32_t from = v[static_cast<std::size_t>(e)];
                const std::uint32_t to = v[static_cast<std::size_t>((e + 1) % 3)];
                if (faces_[edges_.at(edgeKey(to, from))].visitedMark != mark_)
                    horizon.emplace_back(from, to);
            }
        }

        std::vector<std::uint32_t> orphans;
        for (std::uint32_t f : visible)
        {
            Face& vf = faces_[f];
            vf.alive = false;
            for (std::uint32_t p : vf.outside)
                if (p != eye)
                    orphans.push_back(p);
            vf.outside.clear();
            vf.outside.shrink_to_fit();
            for (int e = 0; e < 3; ++e)
            {
                const std::uint64_t key = edgeKey(vf.v[static_cast<std::size_t>(e)],
                                                  vf.v[static_cast<std::size_t>((e + 1) % 3)]);
                auto it = edges_.find(key);
                if (it != edges_.end() && it->second == f)
                    edges_.erase(it);
            }
        }
        std::vector<std::uint32_t> created;
        created.reserve(horizon.size());
        for (const auto& [from, to] : horizon)
            created.push_back(makeFace(from, to, eye));
        for (std::uint32_t p : orphans)
            assign(p, created);
    }

    ConvexHull collect() const
    {
        ConvexHull hull;
        std::unordered_map<std::uint32_t, std::uint32_t> vertexOf;
        for (const Face& f : faces_)
        {
            if (!f.alive)
                continue;
            TriMesh::Triangle t{};
            for (std::size_t k = 0; k < 3; ++k)
            {
                auto [it, inserted] =
                    vertexOf.emplace(f.v[k], static_cast<std::uint32_t>(hull.inputIndices.size()));
                if (inserted)
                {
                    hull.inputIndices.push_back(f.v[k]);
                    hull.mesh.vertices.push_back(points_[f.v[k]].cast<float>());
                }
                t[k] = it->second;
            }
            hull.mesh.triangles.push_back(t);
            hull.mesh.normals.push_back(f.normal.cast<float>());
        }
        return hull;
    }

    std::vector<Vec> points_;
    std::vector<Face> faces_;
    std::unordered_map<std::uint64_t, std::uint32_t> edges_;
    double epsilon_ = 0.0;
    std::uint64_t mark_ = 0;
};

} // namespace

ConvexHull computeConvexHull(const std::vector<Eigen::Vector3f>& points)
{
    return QuickHull(points).run();
}

ConvexHull computeConvexHull(const TriMesh& mesh)
{
    return computeConvexHull(mesh.vertices);
}

} // namespace simox::geometry
