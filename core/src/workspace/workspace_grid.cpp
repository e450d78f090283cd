#include <simox/workspace/workspace_grid.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>

namespace simox::workspace
{
namespace
{
constexpr int kMinValueToStoreGrasps = 100;
const std::vector<int> kNoGrasps;
} // namespace

WorkspaceGrid::WorkspaceGrid(double minX, double maxX, double minY, double maxY, double cellSize)
    : minX_(minX), minY_(minY), extentX_(maxX - minX), extentY_(maxY - minY), cell_(cellSize)
{
    SIMOX_THROW_IF(!(minX < maxX) || !(minY < maxY),
                   "WorkspaceGrid: expected min < max, got x [" + std::to_string(minX) + ", " + std::to_string(maxX) +
                       "] y [" + std::to_string(minY) + ", " + std::to_string(maxY) + "]");
    SIMOX_THROW_IF(!(cellSize > 0), "WorkspaceGrid: expected a cell size > 0, got " + std::to_string(cellSize));
    nx_ = static_cast<int>(extentX_ / cellSize) + 1;
    ny_ = static_cast<int>(extentY_ / cellSize) + 1;
    SIMOX_THROW_IF(double(nx_) * ny_ > 1e8, "WorkspaceGrid: " + std::to_string(double(nx_) * ny_) +
                                                " cells (expected at most 1e8)");
    data_ = Eigen::MatrixXi::Zero(nx_, ny_);
    grasps_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
}

void WorkspaceGrid::setGridPosition(double x, double y)
{
    minX_ = x - extentX_ / 2;
    minY_ = y - extentY_ / 2;
}

bool WorkspaceGrid::cellOf(double x, double y, int& i, int& j) const
{
    const double fi = (x - minX_) / cell_, fj = (y - minY_) / cell_;
    if (!(fi >= 0) || !(fj >= 0))
        return false;
    i = static_cast<int>(fi);
    j = static_cast<int>(fj);
    return i < nx_ && j < ny_;
}

Eigen::Vector2d WorkspaceGrid::cellCentre(int i, int j) const
{
    return {minX_ + (i + 0.5) * cell_, minY_ + (j + 0.5) * cell_};
}

int WorkspaceGrid::cellEntry(int i, int j) const
{
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_)
        return 0;
    return data_(i, j);
}

int WorkspaceGrid::entry(double x, double y) const
{
    int i, j;
    return cellOf(x, y, i, j) ? data_(i, j) : 0;
}

const std::vector<int>& WorkspaceGrid::cellGrasps(int i, int j) const
{
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_)
        return kNoGrasps;
    return grasps_[static_cast<std::size_t>(i) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j)];
}

void WorkspaceGrid::setCellEntry(int i, int j, int value, int graspId)
{
    if (i < 0 || j < 0 || i >= nx_ || j >= ny_)
        return;
    int& e = data_(i, j);
    const bool link = value >= e || value >= kMinValueToStoreGrasps;
    e = std::max(e, value);
    if (link && graspId >= 0)
    {
        auto& g = grasps_[static_cast<std::size_t>(i) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(j)];
        if (std::find(g.begin(), g.end(), graspId) == g.end())
            g.push_back(graspId);
    }
}

void WorkspaceGrid::fill(const std::vector<CutTransformation>& transformations, const Pose& graspPose, int graspId)
{
    for (const CutTransformation& t : transformations)
    {
        const Pose base = graspPose * t.transformation.inverse(Eigen::Isometry);
        int i, j;
        if (!cellOf(base.translation().x(), base.translation().y(), i, j))
            continue;
        setCellEntry(i, j, t.value, graspId);
        if (i > 0 && j > 0 && i < nx_ - 1 && j < ny_ - 1)
            for (int di = -1; di <= 1; ++di)
                for (int dj = -1; dj <= 1; ++dj)
                    if (di || dj)
                        setCellEntry(i + di, j + dj, t.value, graspId);
    }
}

bool WorkspaceGrid::randomPosition(int minEntry, std::mt19937_64& random, double& x, double& y,
                                   std::vector<int>& grasps, int maxLoops) const
{
    for (int l = 0; l < maxLoops; ++l)
    {
        const int i = static_cast<int>(random() % static_cast<std::uint64_t>(nx_));
        const int j = static_cast<int>(random() % static_cast<std::uint64_t>(ny_));
        if (data_(i, j) >= minEntry && data_(i, j) > 0)
        {
            const Eigen::Vector2d c = cellCentre(i, j);
            x = c.x();
            y = c.y();
            grasps = cellGrasps(i, j);
            return true;
        }
    }
    return false;
}

int WorkspaceGrid::maxEntry() const
{
    return data_.size() ? data_.maxCoeff() : 0;
}

int WorkspaceGrid::cellsWithEntry(int minEntry) const
{
    return static_cast<int>((data_.array() >= minEntry).count());
}

void WorkspaceGrid::clear()
{
    data_.setZero();
    for (auto& g : grasps_)
        g.clear();
}

void WorkspaceGrid::merge(const WorkspaceGrid& other)
{
    SIMOX_THROW_IF(other.nx_ != nx_ || other.ny_ != ny_ || std::abs(other.minX_ - minX_) > 1e-6 ||
                       std::abs(other.minY_ - minY_) > 1e-6 || other.cell_ != cell_,
                   "WorkspaceGrid::merge: the grids differ in position, size or cell size");
    for (int i = 0; i < nx_; ++i)
        for (int j = 0; j < ny_; ++j)
            for (int g : other.cellGrasps(i, j))
                setCellEntry(i, j, other.data_(i, j), g);
    data_ = data_.cwiseMax(other.data_);
}

} // namespace simox::workspace
