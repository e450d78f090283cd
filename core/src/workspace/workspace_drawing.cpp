#include <simox/visualization/workspace_drawing.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>

namespace simox::visualization
{
namespace
{

void checkStyle(const WorkspaceStyle& style)
{
    SIMOX_THROW_IF(style.minEntry < 1, "workspace drawing: expected a minimum entry >= 1, got " +
                                           std::to_string(style.minEntry));
    SIMOX_THROW_IF(style.levels < 1 || style.levels > 256,
                   "workspace drawing: expected 1 to 256 colour levels, got " + std::to_string(style.levels));
    SIMOX_THROW_IF(!(style.alpha >= 0.0f && style.alpha <= 1.0f),
                   "workspace drawing: expected an alpha in [0, 1], got " + std::to_string(style.alpha));
}

/// A mesh with one material per colour level, filled quad by quad.
class HeatMesh
{
  public:
    HeatMesh(const WorkspaceStyle& style, std::uint64_t maxValue) : levels_(style.levels), max_(maxValue)
    {
        mesh_ = std::make_shared<geometry::TriMesh>();
        for (int l = 0; l < levels_; ++l)
        {
            geometry::Material m;
            m.diffuse = heatColor(levels_ == 1 ? 1.0 : double(l) / (levels_ - 1));
            m.diffuse.a = style.alpha;
            m.ambient = {m.diffuse.r * 0.3f, m.diffuse.g * 0.3f, m.diffuse.b * 0.3f, style.alpha};
            m.transparency = 1.0f - style.alpha;
            mesh_->materials.push_back(m);
        }
    }

    std::uint32_t level(std::uint64_t value) const
    {
        if (max_ == 0 || levels_ == 1)
            return static_cast<std::uint32_t>(levels_ - 1);
        return static_cast<std::uint32_t>(std::lround(double(levels_ - 1) * double(value) / double(max_)));
    }

    /// Corners counter-clockwise seen from the side `normal` points to; both sides when twoSided.
    void quad(const std::array<Eigen::Vector3d, 4>& c, const Eigen::Vector3d& normal, std::uint32_t material,
              bool twoSided)
    {
        const auto base = static_cast<std::uint32_t>(mesh_->vertices.size());
        for (const Eigen::Vector3d& p : c)
            mesh_->vertices.push_back(p.cast<float>());
        auto triangle = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d, const Eigen::Vector3d& n)
        {
            mesh_->triangles.push_back({base + a, base + b, base + d});
            mesh_->normals.push_back(n.cast<float>());
            mesh_->triangleMaterial.push_back(material);
        };
        triangle(0, 1, 2, normal);
        triangle(0, 2, 3, normal);
        if (twoSided)
        {
            triangle(0, 2, 1, -normal);
            triangle(0, 3, 2, -normal);
        }
    }

    WorkspaceDrawing finish(DrawList& list, const Pose& pose, const std::string& name, std::size_t cells)
    {
        WorkspaceDrawing d;
        d.cells = cells;
        d.maxValue = max_;
        d.triangles = mesh_->triangles.size();
        if (mesh_->triangles.empty())
            return d;
        MeshItem item;
        item.mesh = mesh_;
        item.pose = pose;
        item.name = name;
        list.meshes.push_back(std::move(item));
        return d;
    }

  private:
    int levels_;
    std::uint64_t max_;
    std::shared_ptr<geometry::TriMesh> mesh_;
};

/// Cell extent per axis ((max - min) / n, as cellCentre places cells).
Eigen::Vector3d cellSize(const workspace::WorkspaceGridSpec& s)
{
    Eigen::Vector3d size;
    for (int k = 0; k < 3; ++k)
        size[k] = (double(s.maxBounds[std::size_t(k)]) - s.minBounds[std::size_t(k)]) / s.numVoxels[std::size_t(k)];
    return size;
}

Eigen::Vector3d cellCentre(const workspace::WorkspaceGridSpec& s, int i, int j, int k)
{
    const Eigen::Vector3d size = cellSize(s);
    const std::array<int, 3> v{i, j, k};
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a)
        c[a] = s.minBounds[std::size_t(a)] + (v[std::size_t(a)] + 0.5) * size[a];
    return c;
}

/// The square of half-extents h on the axes other than `axis`, centred at c, normal +axis.
std::array<Eigen::Vector3d, 4> square(const Eigen::Vector3d& c, int axis, const Eigen::Vector3d& h)
{
    const int b = (axis + 1) % 3, d = (axis + 2) % 3; // e_b x e_d = e_axis
    const Eigen::Vector3d eb = Eigen::Vector3d::Unit(b) * h[b], ed = Eigen::Vector3d::Unit(d) * h[d];
    return {c - eb - ed, c + eb - ed, c + eb + ed, c - eb + ed};
}

} // namespace

geometry::Color heatColor(double t)
{
    t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
    // blue -> cyan -> green -> yellow -> red, in four equal steps.
    static const std::array<std::array<float, 3>, 5> stops{
        {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}}};
    const double x = t * 4.0;
    const int i = std::min(3, static_cast<int>(x));
    const auto f = static_cast<float>(x - i);
    const auto& a = stops[std::size_t(i)];
    const auto& b = stops[std::size_t(i + 1)];
    return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), 1.0f};
}

std::vector<std::uint64_t> positionValues(const workspace::WorkspaceMap& map, int minEntry)
{
    const workspace::WorkspaceGridSpec& s = map.spec();
    const std::uint64_t cells = s.numberOfXyzCells();
    const std::uint64_t n = s.orientationBlockSize();
    std::vector<std::uint64_t> values(cells, 0);
    for (std::uint64_t i = 0; i < cells; ++i)
        if (const std::uint8_t* b = map.block(i))
        {
            std::uint64_t sum = 0;
            for (std::uint64_t j = 0; j < n; ++j)
                sum += b[j] >= minEntry ? b[j] : 0;
            values[i] = sum;
        }
    return values;
}

WorkspaceDrawing addReachabilityVoxels(DrawList& list, const workspace::WorkspaceMap& map, const Pose& baseGlobal,
                                       const WorkspaceStyle& style)
{
    checkStyle(style);
    const workspace::WorkspaceGridSpec& s = map.spec();
    const std::vector<std::uint64_t> values = positionValues(map, style.minEntry);
    const std::uint64_t maxValue = values.empty() ? 0 : *std::max_element(values.begin(), values.end());
    HeatMesh mesh(style, maxValue);
    const Eigen::Vector3d half = cellSize(s) / 2;
    const std::array<int, 3> n{s.numVoxels[0], s.numVoxels[1], s.numVoxels[2]};
    auto filled = [&](int i, int j, int k)
    {
        if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2])
            return false;
        return values[s.xyzIndex({i, j, k, 0, 0, 0})] > 0;
    };
    std::size_t drawn = 0;
    for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
            for (int k = 0; k < n[2]; ++k)
            {
                const std::uint64_t value = values[s.xyzIndex({i, j, k, 0, 0, 0})];
                if (value == 0)
                    continue;
                ++drawn;
                const Eigen::Vector3d c = cellCentre(s, i, j, k);
                const std::uint32_t level = mesh.level(value);
                for (int axis = 0; axis < 3; ++axis)
                    for (int side : {-1, 1})
                    {
                        std::array<int, 3> v{i, j, k};
                        v[std::size_t(axis)] += side;
                        if (filled(v[0], v[1], v[2]))
                            continue;
                        const Eigen::Vector3d normal = Eigen::Vector3d::Unit(axis) * side;
                        std::array<Eigen::Vector3d, 4> q = square(c + normal.cwiseProduct(half), axis, half);
                        if (side < 0)
                            std::reverse(q.begin(), q.end());
                        mesh.quad(q, normal, level, false);
                    }
            }
    return mesh.finish(list, baseGlobal, style.name, drawn);
}

WorkspaceDrawing addReachabilityCut(DrawList& list, const workspace::WorkspaceMap& map, const Pose& baseGlobal,
                                    int axis, double coordinate, const WorkspaceStyle& style)
{
    checkStyle(style);
    SIMOX_THROW_IF(axis < 0 || axis > 2, "workspace cut: expected axis 0 (x), 1 (y) or 2 (z), got " +
                                             std::to_string(axis));
    const workspace::WorkspaceGridSpec& s = map.spec();
    const auto a = std::size_t(axis);
    const double lo = s.minBounds[a], hi = s.maxBounds[a];
    if (!(coordinate >= lo && coordinate <= hi))
    {
        std::ostringstream m;
        m << "workspace cut: " << "xyz"[a] << " = " << coordinate << " mm is outside the map's bounds [" << lo << ", "
          << hi << "] mm";
        throw Exception(m.str());
    }
    const int layer = std::min(s.numVoxels[a] - 1, static_cast<int>((coordinate - lo) / (hi - lo) * s.numVoxels[a]));
    const std::vector<std::uint64_t> values = positionValues(map, style.minEntry);
    std::uint64_t maxValue = 0;
    const std::array<int, 3> n{s.numVoxels[0], s.numVoxels[1], s.numVoxels[2]};
    auto forLayer = [&](auto&& f)
    {
        std::array<int, 3> v{};
        v[a] = layer;
        const int b = (axis + 1) % 3, d = (axis + 2) % 3;
        for (v[std::size_t(b)] = 0; v[std::size_t(b)] < n[std::size_t(b)]; ++v[std::size_t(b)])
            for (v[std::size_t(d)] = 0; v[std::size_t(d)] < n[std::size_t(d)]; ++v[std::size_t(d)])
                f(v, values[s.xyzIndex({v[0], v[1], v[2], 0, 0, 0})]);
    };
    forLayer([&](const std::array<int, 3>&, std::uint64_t value) { maxValue = std::max(maxValue, value); });
    HeatMesh mesh(style, maxValue);
    const Eigen::Vector3d half = cellSize(s) / 2;
    std::size_t drawn = 0;
    forLayer(
        [&](const std::array<int, 3>& v, std::uint64_t value)
        {
            if (value == 0)
                return;
            ++drawn;
            Eigen::Vector3d c = cellCentre(s, v[0], v[1], v[2]);
            c[axis] = coordinate;
            mesh.quad(square(c, axis, half), Eigen::Vector3d::Unit(axis), mesh.level(value), true);
        });
    return mesh.finish(list, baseGlobal, style.name + " cut", drawn);
}

WorkspaceDrawing addWorkspaceGridHeatMap(DrawList& list, const workspace::WorkspaceGrid& grid, double z,
                                         const WorkspaceStyle& style)
{
    checkStyle(style);
    const auto maxValue = static_cast<std::uint64_t>(std::max(0, grid.maxEntry()));
    HeatMesh mesh(style, maxValue);
    const Eigen::Vector3d half(grid.cellSize() / 2, grid.cellSize() / 2, 0);
    std::size_t drawn = 0;
    for (int i = 0; i < grid.cellsX(); ++i)
        for (int j = 0; j < grid.cellsY(); ++j)
        {
            const int e = grid.cellEntry(i, j);
            if (e < style.minEntry)
                continue;
            ++drawn;
            const Eigen::Vector2d c = grid.cellCentre(i, j);
            mesh.quad(square(Eigen::Vector3d(c.x(), c.y(), z), 2, half), Eigen::Vector3d::UnitZ(),
                      mesh.level(static_cast<std::uint64_t>(e)), true);
        }
    return mesh.finish(list, Pose::Identity(), style.name + " base placement", drawn);
}

} // namespace simox::visualization
