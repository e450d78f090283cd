#include <simox/workspace/workspace_map.hpp>

#include <simox/core/exception.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace simox::workspace
{
namespace
{

/// a in [-2 pi, 2 pi] (a difference or sum of two atan2 values) into [0, 2 pi): the value
/// fmod-then-shift gave, without the fmod.
double wrapTwoPi(double a)
{
    if (a >= 2.0 * M_PI || a <= -2.0 * M_PI) // fmod(+-2 pi, 2 pi) = 0 (rare: predicted)
        a = 0;
    // Negative half of the time: added without a branch (a mispredicted one costs more).
    a += double(a < 0) * (2.0 * M_PI);
    if (a >= 2.0 * M_PI)
        a = 0;
    return a;
}

} // namespace

namespace
{

/// The quaternion route (the definition): where phi or psi is atan2(0, 0) its conventions decide.
Eigen::Vector3d hopfFromQuaternion(const Eigen::Matrix3d& rotation)
{
    Eigen::Quaterniond q(rotation);
    q.normalize();
    // q and -q are the same rotation; Hopf's formulas need w >= 0 to be unique on the boundary.
    if (q.w() < 0)
        q.coeffs() = -q.coeffs();
    const double psi = std::atan2(q.z(), q.w());
    const double phi = std::atan2(q.y(), q.x());
    const double s = std::min(1.0, std::sqrt(q.x() * q.x() + q.y() * q.y()));
    return {wrapTwoPi(phi - psi), wrapTwoPi(psi + phi), std::asin(s)};
}

/// atan2 to 1.6e-10 rad (2e6 random arguments against std::atan2; a tenth of a float's
/// resolution of an angle): atan on [0, 1] as a * P(a^2), P of degree 10 fitted by least
/// squares and evaluated by Estrin's scheme, the octant restored without branches (they would
/// be mispredicted half of the time); the signs of zeros as atan2. Not for (0, 0). Inlined, so
/// that the three calls of a conversion overlap.
[[gnu::always_inline]] inline double atan2Fast(double y, double x)
{
    static constexpr double c[11] = {0.99999999732852707,    -0.33333305359801024, 0.19999183184534119,
                                     -0.14274853203156271,   0.11030534828385216,  -0.087190326772775828,
                                     0.06550411133843291,    -0.042188772733269458, 0.020537157396045166,
                                     -0.0064216368229534915, 0.00094203930010694893};
    const double ax = std::fabs(x), ay = std::fabs(y);
    const double a = std::min(ax, ay) / std::max(ax, ay);
    const double t = a * a, t2 = t * t, t4 = t2 * t2, t8 = t4 * t4;
    const double r0 = (c[0] + c[1] * t) + (c[2] + c[3] * t) * t2;
    const double r1 = (c[4] + c[5] * t) + (c[6] + c[7] * t) * t2;
    const double r2 = (c[8] + c[9] * t) + c[10] * t2;
    double r = a * ((r0 + r1 * t4) + r2 * t8); // in [0, pi/4]
    r = std::fabs(double(ay > ax) * M_PI_2 - r);       // pi/2 - r above the diagonal
    r = std::fabs(double(std::signbit(x)) * M_PI - r); // pi - r on the left
    return std::copysign(r, y);
}

/// hopfFromRotation's body, for any 3x3 expression (a pose's linear() block without a copy).
template <class Rotation>
[[gnu::always_inline]] inline Eigen::Vector3d hopfFast(const Rotation& r)
{
    // Straight from the matrix, without the quaternion (the query's and the fill's hot path):
    // with q = (w, x, y, z), (x + iy)(w - iz) = (R21 - i R20) / 2 and (x + iy)(w + iz) =
    // (-R12 + i R02) / 2, so h0 = phi - psi = arg(R21 - i R20), h1 = phi + psi = arg(-R12 + i R02)
    // (the sign of q cancels), and x^2 + y^2 = (1 - R22) / 2. Both products have the modulus
    // |x + iy| |w + iz| = sin(h2) cos(h2) = sqrt(R20^2 + R21^2) / 2, which vanishes at h2 = 0 and
    // h2 = pi/2 (e.g. every rotation about z): there the quaternion route decides. Elsewhere the
    // two agree to 2e-10 rad (atan2Fast's error; 1e6 random rotations with std::atan2: 2.5e-13),
    // far below the float the map stores. h2 = atan2(sin h2, cos h2) with sin^2 = (1 - R22) / 2
    // and cos^2 = (1 + R22) / 2: as asin |x + iy|, better conditioned near pi/2.
    const double s = r(2, 0) * r(2, 0) + r(2, 1) * r(2, 1);
    if (!(s > 1e-10))
        return hopfFromQuaternion(Eigen::Matrix3d(r));
    return {wrapTwoPi(atan2Fast(-r(2, 0), r(2, 1))), wrapTwoPi(atan2Fast(r(0, 2), -r(1, 2))),
            atan2Fast(std::sqrt(std::max(0.0, 1.0 - r(2, 2))), std::sqrt(std::max(0.0, 1.0 + r(2, 2))))};
}

/// poseToVector's body: inlined into the fill and WorkspaceMap::entry (an exported function is
/// called through the PLT inside the library and never inlined).
[[gnu::always_inline]] inline Vector6f poseToVectorInline(const Pose& pose, OrientationType type)
{
    Vector6f x{};
    for (int i = 0; i < 3; ++i)
        x[static_cast<std::size_t>(i)] = static_cast<float>(pose.translation()[i]);
    Eigen::Vector3d o = Eigen::Vector3d::Zero();
    switch (type)
    {
    case OrientationType::Hopf:
        o = hopfFast(pose.linear());
        break;
    case OrientationType::EulerXYZ:
        o = pose.linear().eulerAngles(0, 1, 2);
        break;
    case OrientationType::EulerXYZExtrinsic:
    {
        const Eigen::Vector3d e = pose.linear().eulerAngles(0, 1, 2);
        o = {e[2], e[1], e[0]};
        break;
    }
    case OrientationType::RPY:
        o = math::rotationToRpy(pose.linear());
        break;
    }
    for (int i = 0; i < 3; ++i)
        x[static_cast<std::size_t>(3 + i)] = static_cast<float>(o[i]);
    return x;
}

} // namespace

Eigen::Vector3d hopfFromRotation(const Eigen::Matrix3d& r)
{
    return hopfFast(r);
}

Eigen::Matrix3d rotationFromHopf(const Eigen::Vector3d& h)
{
    const double a = (h[0] + h[1]) / 2.0, b = (h[1] - h[0]) / 2.0;
    Eigen::Quaterniond q(std::cos(b) * std::cos(h[2]), std::cos(a) * std::sin(h[2]), std::sin(a) * std::sin(h[2]),
                         std::sin(b) * std::cos(h[2]));
    q.normalize();
    return q.toRotationMatrix();
}

Vector6f poseToVector(const Pose& pose, OrientationType type)
{
    return poseToVectorInline(pose, type);
}

Pose vectorToPose(const Vector6f& x, OrientationType type)
{
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
    const Eigen::Vector3d o(x[3], x[4], x[5]);
    switch (type)
    {
    case OrientationType::Hopf:
        p.linear() = rotationFromHopf(o);
        break;
    case OrientationType::EulerXYZ:
        p.linear() = (Eigen::AngleAxisd(o[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(o[1], Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(o[2], Eigen::Vector3d::UnitZ()))
                         .toRotationMatrix();
        break;
    case OrientationType::EulerXYZExtrinsic:
        p.linear() = (Eigen::AngleAxisd(o[2], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(o[1], Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(o[0], Eigen::Vector3d::UnitZ()))
                         .toRotationMatrix();
        break;
    case OrientationType::RPY:
        p.linear() = math::rpyToRotation(o[0], o[1], o[2]);
        break;
    }
    return p;
}

WorkspaceGridSpec WorkspaceGridSpec::make(float stepTranslation, float stepRotation, const Vector6f& minBounds,
                                          const Vector6f& maxBounds, OrientationType orientation)
{
    if (!(stepTranslation > 0) || !std::isfinite(stepTranslation))
        throw Exception("workspace grid: expected a translation step > 0 mm, got " + std::to_string(stepTranslation));
    if (!(stepRotation > 0) || !std::isfinite(stepRotation))
        throw Exception("workspace grid: expected a rotation step > 0 rad, got " + std::to_string(stepRotation));
    WorkspaceGridSpec s;
    s.stepTranslation = stepTranslation;
    s.stepRotation = stepRotation;
    s.minBounds = minBounds;
    s.maxBounds = maxBounds;
    s.orientation = orientation;
    for (std::size_t k = 0; k < 6; ++k)
    {
        if (!(minBounds[k] < maxBounds[k]) || !std::isfinite(minBounds[k]) || !std::isfinite(maxBounds[k]))
        {
            std::ostringstream m;
            m << "workspace grid: expected min < max in dimension " << k << ", got min " << minBounds[k] << " max "
              << maxBounds[k];
            throw Exception(m.str());
        }
        const double n = std::floor(double(maxBounds[k] - minBounds[k]) / (k < 3 ? stepTranslation : stepRotation)) + 1;
        if (n > 1e6)
            throw Exception("workspace grid: " + std::to_string(n) + " voxels in dimension " + std::to_string(k) +
                            " (expected at most 1000000)");
        s.numVoxels[k] = static_cast<int>(n);
    }
    return s;
}

VoxelIndexer::VoxelIndexer(const WorkspaceGridSpec& spec)
{
    for (std::size_t k = 0; k < 6; ++k)
    {
        min[k] = spec.minBounds[k];
        n[k] = std::max(1, spec.numVoxels[k]);
        scale[k] = float(spec.numVoxels[k]) / (spec.maxBounds[k] - spec.minBounds[k]);
        upper[k] = float(spec.numVoxels[k]) + 0.5f;
    }
    stride = {spec.numVoxels[1] * spec.numVoxels[2], spec.numVoxels[2], 1,
              spec.numVoxels[4] * spec.numVoxels[5], spec.numVoxels[5], 1};
}

bool WorkspaceGridSpec::voxelOf(const Vector6f& x, Voxel& v) const
{
    return VoxelIndexer(*this).voxelOf(x, v);
}

Vector6f WorkspaceGridSpec::cellCentre(const Voxel& v) const
{
    Vector6f c{};
    for (std::size_t k = 0; k < 6; ++k)
        c[k] = minBounds[k] + (float(v[k]) + 0.5f) * (maxBounds[k] - minBounds[k]) / float(numVoxels[k]);
    return c;
}

bool WorkspaceGridSpec::operator==(const WorkspaceGridSpec& o) const
{
    return stepTranslation == o.stepTranslation && stepRotation == o.stepRotation && minBounds == o.minBounds &&
           maxBounds == o.maxBounds && numVoxels == o.numVoxels && orientation == o.orientation;
}

WorkspaceMap::WorkspaceMap(const WorkspaceGridSpec& spec, WorkspaceInfo info)
    : spec_(spec), indexer_(spec), info_(std::move(info)), blocks_(spec.numberOfXyzCells())
{
}

WorkspaceMap::WorkspaceMap(const WorkspaceMap& other) : spec_(other.spec_), indexer_(other.indexer_), info_(other.info_)
{
    blocks_.resize(other.blocks_.size());
    const std::size_t n = spec_.orientationBlockSize();
    for (std::size_t i = 0; i < blocks_.size(); ++i)
        if (other.blocks_[i])
        {
            blocks_[i].reset(new std::uint8_t[n]);
            std::memcpy(blocks_[i].get(), other.blocks_[i].get(), n);
        }
}

WorkspaceMap& WorkspaceMap::operator=(const WorkspaceMap& other)
{
    if (this != &other)
    {
        WorkspaceMap copy(other);
        *this = std::move(copy);
    }
    return *this;
}

std::uint8_t WorkspaceMap::get(const Voxel& v) const
{
    return get(spec_.xyzIndex(v), spec_.orientationIndex(v));
}

std::uint8_t* WorkspaceMap::blockForWriting(std::uint64_t xyz)
{
    auto& b = blocks_[xyz];
    if (!b)
    {
        const std::size_t n = spec_.orientationBlockSize();
        b.reset(new std::uint8_t[n]);
        std::memset(b.get(), 0, n);
    }
    return b.get();
}

void WorkspaceMap::set(std::uint64_t xyz, std::uint64_t orientation, std::uint8_t value)
{
    if (value == 0 && !blocks_[xyz])
        return;
    blockForWriting(xyz)[orientation] = value;
}

void WorkspaceMap::set(const Voxel& v, std::uint8_t value)
{
    set(spec_.xyzIndex(v), spec_.orientationIndex(v), value);
}

std::uint8_t WorkspaceMap::increment(const Voxel& v, bool adjustOnOverflow)
{
    std::uint8_t* b = blockForWriting(spec_.xyzIndex(v));
    std::uint8_t& e = b[spec_.orientationIndex(v)];
    if (e == 255)
    {
        if (!adjustOnOverflow)
            return e;
        halveEntries();
    }
    return ++e;
}

void WorkspaceMap::halveEntries()
{
    const std::size_t n = spec_.orientationBlockSize();
    for (auto& b : blocks_)
        if (b)
            for (std::size_t i = 0; i < n; ++i)
                if (b[i] > 1)
                    b[i] = static_cast<std::uint8_t>(std::max(1, b[i] / 2));
}

void WorkspaceMap::binarize()
{
    const std::size_t n = spec_.orientationBlockSize();
    for (auto& b : blocks_)
        if (b)
            for (std::size_t i = 0; i < n; ++i)
                if (b[i] > 0)
                    b[i] = 1;
}

void WorkspaceMap::clear()
{
    for (auto& b : blocks_)
        b.reset();
    info_.buildUpLoops = 0;
    info_.collisionConfigs = 0;
}

std::uint8_t WorkspaceMap::maxEntry() const
{
    std::uint8_t m = 0;
    const std::size_t n = spec_.orientationBlockSize();
    for (const auto& b : blocks_)
        if (b)
            m = std::max(m, *std::max_element(b.get(), b.get() + n));
    return m;
}

std::uint64_t WorkspaceMap::filledCells() const
{
    std::uint64_t c = 0;
    const std::size_t n = spec_.orientationBlockSize();
    for (const auto& b : blocks_)
        if (b)
            for (std::size_t i = 0; i < n; ++i)
                c += b[i] != 0;
    return c;
}

std::uint64_t WorkspaceMap::allocatedBlocks() const
{
    return static_cast<std::uint64_t>(std::count_if(blocks_.begin(), blocks_.end(), [](const auto& b) { return bool(b); }));
}

bool WorkspaceMap::sameEntries(const WorkspaceMap& other) const
{
    if (!(spec_ == other.spec_))
        return false;
    const std::size_t n = spec_.orientationBlockSize();
    for (std::size_t i = 0; i < blocks_.size(); ++i)
    {
        const std::uint8_t* a = blocks_[i].get();
        const std::uint8_t* b = other.blocks_[i].get();
        for (std::size_t j = 0; j < n && (a || b); ++j)
            if ((a ? a[j] : 0) != (b ? b[j] : 0))
                return false;
    }
    return true;
}

std::uint8_t WorkspaceMap::entry(const Pose& poseInBase) const
{
    Voxel v;
    if (!indexer_.voxelOf(poseToVectorInline(poseInBase, spec_.orientation), v))
        return 0;
    const std::uint8_t* b = blocks_[indexer_.xyzIndex(v)].get();
    return b ? b[indexer_.orientationIndex(v)] : 0;
}

CountGrid::CountGrid(const WorkspaceGridSpec& spec) : spec_(spec), blocks_(spec.numberOfXyzCells()) {}

std::uint32_t* CountGrid::blockForWriting(std::uint64_t xyz)
{
    auto& b = blocks_[xyz];
    if (!b)
    {
        const std::size_t n = spec_.orientationBlockSize();
        b.reset(new std::uint32_t[n]);
        std::memset(b.get(), 0, n * sizeof(std::uint32_t));
    }
    return b.get();
}

void CountGrid::merge(const CountGrid& other)
{
    merge(other, 0, blocks_.size());
}

void CountGrid::merge(const CountGrid& other, std::uint64_t begin, std::uint64_t end)
{
    SIMOX_THROW_IF(!(spec_ == other.spec_), "CountGrid::merge: the grids differ");
    const std::size_t n = spec_.orientationBlockSize();
    for (std::size_t i = static_cast<std::size_t>(begin); i < std::min<std::size_t>(blocks_.size(), end); ++i)
        if (other.blocks_[i])
        {
            std::uint32_t* a = blockForWriting(i);
            const std::uint32_t* b = other.blocks_[i].get();
            for (std::size_t j = 0; j < n; ++j)
                a[j] += b[j];
        }
}

void applyCounts(WorkspaceMap& map, const CountGrid& counts, bool adjustOnOverflow)
{
    SIMOX_THROW_IF(!(map.spec() == counts.spec()), "applyCounts: the map's grid and the counts' grid differ");
    const std::size_t n = map.spec().orientationBlockSize();
    const std::size_t cells = counts.numberOfXyzCells();
    // Totals and their maximum, then the number of halvings that makes the maximum fit.
    std::uint64_t maxTotal = 0;
    for (std::size_t i = 0; i < cells; ++i)
    {
        const std::uint32_t* c = counts.block(i);
        if (!c)
            continue;
        const std::uint8_t* m = map.block(i);
        for (std::size_t j = 0; j < n; ++j)
            maxTotal = std::max<std::uint64_t>(maxTotal, std::uint64_t(c[j]) + (m ? m[j] : 0));
    }
    int halvings = 0;
    if (adjustOnOverflow)
        for (std::uint64_t t = maxTotal; t > 255; t /= 2)
            ++halvings;
    auto reduce = [halvings](std::uint64_t total) -> std::uint8_t
    {
        if (total == 0)
            return 0;
        for (int h = 0; h < halvings && total > 1; ++h)
            total /= 2;
        return static_cast<std::uint8_t>(std::min<std::uint64_t>(255, std::max<std::uint64_t>(1, total)));
    };
    for (std::size_t i = 0; i < cells; ++i)
    {
        const std::uint32_t* c = counts.block(i);
        if (!c && halvings == 0)
            continue;
        if (!c)
        {
            if (map.block(i))
            {
                std::uint8_t* m = map.blockForWriting(i);
                for (std::size_t j = 0; j < n; ++j)
                    m[j] = reduce(m[j]);
            }
            continue;
        }
        std::uint8_t* m = map.blockForWriting(i);
        for (std::size_t j = 0; j < n; ++j)
            m[j] = reduce(std::uint64_t(c[j]) + m[j]);
    }
}

void mergeMax(WorkspaceMap& map, const WorkspaceMap& other)
{
    SIMOX_THROW_IF(!(map.spec() == other.spec()), "mergeMax: the maps' grids differ");
    const std::size_t n = map.spec().orientationBlockSize();
    for (std::size_t i = 0; i < map.spec().numberOfXyzCells(); ++i)
    {
        const std::uint8_t* b = other.block(i);
        if (!b)
            continue;
        std::uint8_t* a = map.blockForWriting(i);
        for (std::size_t j = 0; j < n; ++j)
            a[j] = std::max(a[j], b[j]);
    }
}

} // namespace simox::workspace
