#include <simox/workspace/workspace_queries.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace simox::workspace
{
namespace
{

/// The number and the sum of the non-zero entries among the 12 face neighbours of v inside the grid.
std::pair<int, int> nonZeroNeighbours(const WorkspaceMap& map, const Voxel& v)
{
    const Voxel& n = map.spec().numVoxels;
    int count = 0, sum = 0;
    for (std::size_t k = 0; k < 6; ++k)
        for (int d : {-1, 1})
        {
            Voxel w = v;
            w[k] += d;
            if (w[k] < 0 || w[k] >= n[k])
                continue;
            if (const std::uint8_t e = map.get(w))
            {
                ++count;
                sum += e;
            }
        }
    return {count, sum};
}

template <class F> void forAllVoxels(const WorkspaceGridSpec& s, F&& f)
{
    Voxel v;
    for (v[0] = 0; v[0] < s.numVoxels[0]; ++v[0])
        for (v[1] = 0; v[1] < s.numVoxels[1]; ++v[1])
            for (v[2] = 0; v[2] < s.numVoxels[2]; ++v[2])
                for (v[3] = 0; v[3] < s.numVoxels[3]; ++v[3])
                    for (v[4] = 0; v[4] < s.numVoxels[4]; ++v[4])
                        for (v[5] = 0; v[5] < s.numVoxels[5]; ++v[5])
                            f(v);
}

} // namespace

std::optional<Pose> sampleReachablePose(const WorkspaceMap& map, std::mt19937_64& random, int maxTries)
{
    const WorkspaceGridSpec& s = map.spec();
    for (int t = 0; t < maxTries; ++t)
    {
        Voxel v;
        for (std::size_t k = 0; k < 6; ++k)
            v[k] = static_cast<int>(random() % static_cast<std::uint64_t>(s.numVoxels[k]));
        if (map.get(v) > 0)
            return vectorToPose(s.cellCentre(v), s.orientation);
    }
    return std::nullopt;
}

WorkspaceCut2D createCut(const WorkspaceMap& map, const Pose& referenceInBase, double cellSize, bool sumAngles)
{
    SIMOX_THROW_IF(!(cellSize > 0), "createCut: expected a cell size > 0 mm, got " + std::to_string(cellSize));
    const WorkspaceGridSpec& s = map.spec();
    WorkspaceCut2D cut;
    cut.reference = referenceInBase;
    cut.cellSize = cellSize;
    cut.minX = s.minBounds[0];
    cut.maxX = s.maxBounds[0];
    cut.minY = s.minBounds[1];
    cut.maxY = s.maxBounds[1];
    const int nx = std::max(1, static_cast<int>(std::ceil((cut.maxX - cut.minX) / cellSize)));
    const int ny = std::max(1, static_cast<int>(std::ceil((cut.maxY - cut.minY) / cellSize)));
    cut.entries = Eigen::MatrixXi::Zero(nx, ny);
    Vector6f x = poseToVector(referenceInBase, s.orientation);
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
        {
            const Eigen::Vector2d c = cut.cellCentre(i, j);
            x[0] = static_cast<float>(c.x());
            x[1] = static_cast<float>(c.y());
            Voxel v;
            if (!s.voxelOf(x, v))
                continue;
            if (!sumAngles)
            {
                cut.entries(i, j) = map.get(v);
                continue;
            }
            const std::uint8_t* b = map.block(s.xyzIndex(v));
            int sum = 0;
            if (b)
                for (std::uint64_t o = 0; o < s.orientationBlockSize(); ++o)
                    sum += b[o];
            cut.entries(i, j) = sum;
        }
    return cut;
}

std::vector<CutTransformation> cutTransformations(const WorkspaceCut2D& cut)
{
    std::vector<CutTransformation> out;
    for (int i = 0; i < cut.entries.rows(); ++i)
        for (int j = 0; j < cut.entries.cols(); ++j)
            if (cut.entries(i, j) > 0)
            {
                CutTransformation t;
                t.transformation = cut.reference;
                const Eigen::Vector2d c = cut.cellCentre(i, j);
                t.transformation.translation().x() = c.x();
                t.transformation.translation().y() = c.y();
                t.value = cut.entries(i, j);
                out.push_back(t);
            }
    return out;
}

std::uint64_t fillHoles(WorkspaceMap& map, int minNeighbors)
{
    SIMOX_THROW_IF(minNeighbors < 1, "fillHoles: expected minNeighbors >= 1, got " + std::to_string(minNeighbors));
    const WorkspaceMap before = map;
    std::uint64_t filled = 0;
    forAllVoxels(map.spec(),
                 [&](const Voxel& v)
                 {
                     if (before.get(v) != 0)
                         return;
                     const auto [count, sum] = nonZeroNeighbours(before, v);
                     if (count >= minNeighbors)
                     {
                         map.set(v, static_cast<std::uint8_t>(std::max(1L, std::lround(double(sum) / count))));
                         ++filled;
                     }
                 });
    return filled;
}

void smooth(WorkspaceMap& map, int minNeighbors)
{
    SIMOX_THROW_IF(minNeighbors < 1, "smooth: expected minNeighbors >= 1, got " + std::to_string(minNeighbors));
    const WorkspaceMap before = map;
    forAllVoxels(map.spec(),
                 [&](const Voxel& v)
                 {
                     const std::uint8_t self = before.get(v);
                     auto [count, sum] = nonZeroNeighbours(before, v);
                     if (count < minNeighbors)
                         return;
                     if (self)
                     {
                         ++count;
                         sum += self;
                     }
                     map.set(v, static_cast<std::uint8_t>(std::clamp(std::lround(double(sum) / count), 1L, 255L)));
                 });
}

VolumeInformation computeVolumeInformation(const WorkspaceMap& map)
{
    const WorkspaceGridSpec& s = map.spec();
    const std::uint64_t nb = s.orientationBlockSize();
    auto filled = [&](int x, int y, int z)
    {
        if (x < 0 || y < 0 || z < 0 || x >= s.numVoxels[0] || y >= s.numVoxels[1] || z >= s.numVoxels[2])
            return false;
        const std::uint8_t* b = map.block(s.xyzIndex({x, y, z, 0, 0, 0}));
        return b && std::any_of(b, b + nb, [](std::uint8_t e) { return e != 0; });
    };
    VolumeInformation info;
    for (int x = 0; x < s.numVoxels[0]; ++x)
        for (int y = 0; y < s.numVoxels[1]; ++y)
            for (int z = 0; z < s.numVoxels[2]; ++z)
            {
                if (!filled(x, y, z))
                    continue;
                ++info.filledVoxels;
                if (!filled(x - 1, y, z) || !filled(x + 1, y, z) || !filled(x, y - 1, z) || !filled(x, y + 1, z) ||
                    !filled(x, y, z - 1) || !filled(x, y, z + 1))
                    ++info.borderVoxels;
            }
    double cell = 1e-9;
    for (std::size_t k = 0; k < 3; ++k)
        cell *= double(s.maxBounds[k] - s.minBounds[k]) / s.numVoxels[k];
    info.filledVolumeM3 = double(info.filledVoxels) * cell;
    info.borderVolumeM3 = double(info.borderVoxels) * cell;
    return info;
}

void workspaceExtends(const WorkspaceMap& map, Eigen::Vector3d& minBB, Eigen::Vector3d& maxBB)
{
    for (int k = 0; k < 3; ++k)
    {
        minBB[k] = map.spec().minBounds[static_cast<std::size_t>(k)];
        maxBB[k] = map.spec().maxBounds[static_cast<std::size_t>(k)];
    }
}

} // namespace simox::workspace
