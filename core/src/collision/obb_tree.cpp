#include "obb_tree.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

namespace simox::collision::pqp
{

namespace
{

struct Builder
{
    const std::vector<ObbTree::Triangle>& triangles;
    std::vector<Eigen::Vector3d> centroids;
    std::vector<std::int32_t> order; // triangle indices, partitioned in place while building
    std::vector<ObbNode>& nodes;

    /// Second moments of the triangles' surfaces about their area-weighted centroid: a
    /// triangle (p, q, r) of area A and centroid m contributes A / 12 (9 m m^T + p p^T + q q^T
    /// + r r^T) about the origin.
    Eigen::Matrix3d surfaceCovariance(std::size_t begin, std::size_t end) const
    {
        double area = 0.0;
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
        // Relative to one vertex, so that far-off meshes do not lose precision.
        const Eigen::Vector3d origin = triangles[order[begin]][0];
        for (std::size_t i = begin; i < end; ++i)
        {
            const ObbTree::Triangle& t = triangles[order[i]];
            const Eigen::Vector3d p = t[0] - origin, q = t[1] - origin, r = t[2] - origin;
            const double a = 0.5 * (q - p).cross(r - p).norm();
            const Eigen::Vector3d m = (p + q + r) / 3.0;
            area += a;
            moment += a * m;
            second.noalias() += (a / 12.0) * (9.0 * m * m.transpose() + p * p.transpose() +
                                              q * q.transpose() + r * r.transpose());
        }
        if (!(area > 0.0))
            return Eigen::Matrix3d::Zero();
        const Eigen::Vector3d mean = moment / area;
        return second / area - mean * mean.transpose();
    }

    /// The covariance of the vertex list (for zero-area input).
    Eigen::Matrix3d vertexCovariance(std::size_t begin, std::size_t end) const
    {
        const double count = 3.0 * static_cast<double>(end - begin);
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (std::size_t i = begin; i < end; ++i)
            for (const Eigen::Vector3d& v : triangles[order[i]])
                mean += v;
        mean /= count;
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (std::size_t i = begin; i < end; ++i)
            for (const Eigen::Vector3d& v : triangles[order[i]])
            {
                const Eigen::Vector3d d = v - mean;
                covariance.noalias() += d * d.transpose();
            }
        return covariance / count;
    }

    void fitBox(ObbNode& node, std::size_t begin, std::size_t end) const
    {
        // The covariance of the triangles' surface (area weighted), not of their vertex list:
        // vertices shared by many triangles would pull the axes off a box's edges.
        Eigen::Matrix3d covariance = surfaceCovariance(begin, end);
        if (!(covariance.allFinite() && covariance.trace() > 0.0))
            covariance = vertexCovariance(begin, end);
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
        solver.computeDirect(covariance);
        Eigen::Matrix3d axes;
        if (solver.info() == Eigen::Success && solver.eigenvectors().allFinite())
        {
            // Ascending eigenvalues: the last eigenvector is the direction of largest spread.
            axes.col(0) = solver.eigenvectors().col(2).normalized();
            axes.col(1) = solver.eigenvectors().col(1);
            axes.col(1) = (axes.col(1) - axes.col(0).dot(axes.col(1)) * axes.col(0)).normalized();
            axes.col(2) = axes.col(0).cross(axes.col(1));
            if (!axes.allFinite())
                axes.setIdentity();
        }
        else
        {
            axes.setIdentity();
        }
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d hi = -lo;
        for (std::size_t i = begin; i < end; ++i)
            for (const Eigen::Vector3d& v : triangles[order[i]])
            {
                const Eigen::Vector3d p = axes.transpose() * v;
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
        // Sort the axes by extent so that col(0) is the longest (the split axis).
        Eigen::Vector3d extent = hi - lo;
        std::array<int, 3> byExtent{0, 1, 2};
        std::sort(byExtent.begin(), byExtent.end(),
                  [&](int x, int y) { return extent[x] > extent[y]; });
        Eigen::Matrix3d sortedAxes;
        Eigen::Vector3d sortedLo, sortedHi;
        for (int k = 0; k < 3; ++k)
        {
            sortedAxes.col(k) = axes.col(byExtent[k]);
            sortedLo[k] = lo[byExtent[k]];
            sortedHi[k] = hi[byExtent[k]];
        }
        if (sortedAxes.determinant() < 0.0)
        {
            sortedAxes.col(2) = -sortedAxes.col(2);
            std::swap(sortedLo[2], sortedHi[2]);
            sortedLo[2] = -sortedLo[2];
            sortedHi[2] = -sortedHi[2];
        }
        node.axes = sortedAxes;
        node.halfExtents = 0.5 * (sortedHi - sortedLo);
        node.center = sortedAxes * (0.5 * (sortedHi + sortedLo));
        fitRss(node, begin, end, sortedLo, sortedHi);
    }

    /// The RSS around the box's mid plane: radius the half thickness; the rectangle shrunk
    /// along axis 0, then axis 1, as far as the sphere still reaches every vertex.
    void fitRss(ObbNode& node, std::size_t begin, std::size_t end, const Eigen::Vector3d& lo,
                const Eigen::Vector3d& hi) const
    {
        const double midZ = 0.5 * (lo[2] + hi[2]);
        // A little slack so that rounding never leaves a vertex outside.
        const double radius =
            0.5 * (hi[2] - lo[2]) * (1.0 + 1e-12) + 1e-12 * hi.cwiseAbs().maxCoeff();
        auto shrink = [&](int axis, double fromLo, double fromHi, auto&& reachAt)
        {
            double newLo = std::numeric_limits<double>::infinity();
            double newHi = -newLo;
            for (std::size_t i = begin; i < end; ++i)
                for (const Eigen::Vector3d& v : triangles[order[i]])
                {
                    const Eigen::Vector3d p = node.axes.transpose() * v;
                    const double reach = reachAt(p);
                    newLo = std::min(newLo, p[axis] + reach);
                    newHi = std::max(newHi, p[axis] - reach);
                }
            newLo = std::max(newLo, fromLo);
            newHi = std::min(newHi, fromHi);
            if (newLo > newHi)
                newLo = newHi = 0.5 * (newLo + newHi);
            return std::pair<double, double>(newLo, newHi);
        };
        const std::pair<double, double> range0 =
            shrink(0, lo[0], hi[0],
                   [&](const Eigen::Vector3d& p)
                   {
                       const double dz = p[2] - midZ;
                       return std::sqrt(std::max(0.0, radius * radius - dz * dz));
                   });
        const double lo0 = range0.first, hi0 = range0.second;
        const std::pair<double, double> range1 =
            shrink(1, lo[1], hi[1],
                   [&](const Eigen::Vector3d& p)
                   {
                       const double dz = p[2] - midZ;
                       const double dx = std::max({0.0, lo0 - p[0], p[0] - hi0});
                       return std::sqrt(std::max(0.0, radius * radius - dz * dz - dx * dx));
                   });
        const double lo1 = range1.first, hi1 = range1.second;
        node.rssRadius = radius;
        node.rssHalf = {0.5 * (hi0 - lo0), 0.5 * (hi1 - lo1)};
        node.rssCenter = node.axes * Eigen::Vector3d(0.5 * (lo0 + hi0), 0.5 * (lo1 + hi1), midZ);
    }

    void build(std::size_t nodeIndex, std::size_t begin, std::size_t end)
    {
        fitBox(nodes[nodeIndex], begin, end);
        if (end - begin == 1)
        {
            nodes[nodeIndex].triangle = order[begin];
            return;
        }
        const Eigen::Vector3d axis = nodes[nodeIndex].axes.col(0);
        double mean = 0.0;
        for (std::size_t i = begin; i < end; ++i)
            mean += axis.dot(centroids[order[i]]);
        mean /= static_cast<double>(end - begin);
        auto first = order.begin() + static_cast<std::ptrdiff_t>(begin);
        auto last = order.begin() + static_cast<std::ptrdiff_t>(end);
        auto middle = std::partition(first, last,
                                     [&](std::int32_t t) { return axis.dot(centroids[t]) < mean; });
        if (middle == first || middle == last)
        {
            middle = first + (last - first) / 2;
            std::nth_element(first, middle, last,
                             [&](std::int32_t x, std::int32_t y)
                             { return axis.dot(centroids[x]) < axis.dot(centroids[y]); });
        }
        const std::size_t split = static_cast<std::size_t>(middle - order.begin());
        const std::size_t children = nodes.size();
        nodes.resize(children + 2);
        nodes[nodeIndex].firstChild = static_cast<std::int32_t>(children);
        build(children, begin, split);
        build(children + 1, split, end);
    }
};

} // namespace

ObbTree buildObbTree(const geometry::TriMesh& mesh)
{
    ObbTree tree;
    std::vector<ObbTree::Triangle> input;
    input.reserve(mesh.triangles.size());
    for (const geometry::TriMesh::Triangle& t : mesh.triangles)
        input.push_back({mesh.vertices[t[0]].cast<double>(), mesh.vertices[t[1]].cast<double>(),
                         mesh.vertices[t[2]].cast<double>()});
    if (input.empty())
        return tree;

    Builder builder{input, {}, {}, tree.nodes};
    builder.centroids.reserve(input.size());
    for (const ObbTree::Triangle& t : input)
        builder.centroids.push_back((t[0] + t[1] + t[2]) / 3.0);
    builder.order.resize(input.size());
    std::iota(builder.order.begin(), builder.order.end(), 0);
    tree.nodes.reserve(2 * input.size());
    tree.nodes.resize(1);
    builder.build(0, 0, input.size());

    // Store triangles in leaf order so that neighbouring leaves touch neighbouring memory.
    tree.triangles.reserve(input.size());
    for (ObbNode& node : tree.nodes)
        if (node.isLeaf())
        {
            tree.triangles.push_back(input[static_cast<std::size_t>(node.triangle)]);
            node.triangle = static_cast<std::int32_t>(tree.triangles.size() - 1);
        }
    return tree;
}

} // namespace simox::collision::pqp
