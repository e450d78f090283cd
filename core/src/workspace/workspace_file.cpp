#include <simox/workspace/workspace_file.hpp>

#include "../geometry/read_file.hpp"

#include <simox/core/atomic_file.hpp>
#include <simox/core/available_memory.hpp>
#include <simox/core/exception.hpp>

#include <bzlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace simox::workspace
{
namespace
{

constexpr const char* kNotSet = "not set";
constexpr const char* kSelfDistNotSet = "<not set>";
/// The most bytes one byte of bzip2 data decodes to, with a margin: a stream of zeros, bzip2's
/// best case, expands about 1.4 million times (1e9 zero bytes compress to 722).
constexpr double kBzip2MostExpansion = 4.0e6;

bool atLeast(FileVersion v, int major, int minor)
{
    return v.major > major || (v.major == major && v.minor >= minor);
}

bool supported(FileVersion v)
{
    return (v.major == 1 && (v.minor == 0 || v.minor == 2 || v.minor == 3)) || (v.major == 2 && v.minor >= 0 && v.minor <= 9);
}

std::string versionString(FileVersion v)
{
    return std::to_string(v.major) + "." + std::to_string(v.minor);
}

// ---------------------------------------------------------------------------------------- writing

class Writer
{
  public:
    void i32(std::int32_t v)
    {
        const auto u = static_cast<std::uint32_t>(v);
        for (int s = 0; s < 32; s += 8)
            out.push_back(static_cast<char>((u >> s) & 0xff));
    }
    void i64clamped(std::int64_t v) { i32(static_cast<std::int32_t>(std::clamp<std::int64_t>(v, 0, INT32_MAX))); }
    void f32(float v)
    {
        std::uint32_t u;
        std::memcpy(&u, &v, 4);
        i32(static_cast<std::int32_t>(u));
    }
    void str(const std::string& s)
    {
        i32(static_cast<std::int32_t>(s.size()));
        out += s;
    }
    std::string out;
};

/// Run-length pairs (count 1..255, value) of `n` bytes.
void appendRle(std::string& out, const std::uint8_t* data, std::size_t n)
{
    std::size_t i = 0;
    while (i < n)
    {
        std::size_t j = i + 1;
        while (j < n && j - i < 255 && data[j] == data[i])
            ++j;
        out.push_back(static_cast<char>(j - i));
        out.push_back(static_cast<char>(data[i]));
        i = j;
    }
}

void compressBzip2(const WorkspaceMap& map, std::string& out)
{
    const WorkspaceGridSpec& s = map.spec();
    const std::size_t nb = s.orientationBlockSize();
    const std::vector<char> zeros(nb, 0);
    bz_stream strm{};
    if (BZ2_bzCompressInit(&strm, 9, 0, 0) != BZ_OK)
        throw Exception("workspace file: bzip2 could not start");
    std::vector<char> buffer(1 << 16);
    auto drain = [&](int action, const char* data, std::size_t n)
    {
        strm.next_in = const_cast<char*>(data);
        strm.avail_in = static_cast<unsigned>(n);
        for (;;)
        {
            strm.next_out = buffer.data();
            strm.avail_out = static_cast<unsigned>(buffer.size());
            const int r = BZ2_bzCompress(&strm, action);
            out.append(buffer.data(), buffer.size() - strm.avail_out);
            if (r == BZ_STREAM_END)
                return;
            if (r != BZ_RUN_OK && r != BZ_FINISH_OK)
            {
                BZ2_bzCompressEnd(&strm);
                throw Exception("workspace file: bzip2 compression failed (" + std::to_string(r) + ")");
            }
            if (action == BZ_RUN && strm.avail_in == 0)
                return;
        }
    };
    for (std::uint64_t i = 0; i < s.numberOfXyzCells(); ++i)
    {
        const std::uint8_t* b = map.block(i);
        drain(BZ_RUN, b ? reinterpret_cast<const char*>(b) : zeros.data(), nb);
    }
    drain(BZ_FINISH, nullptr, 0);
    BZ2_bzCompressEnd(&strm);
}

// ---------------------------------------------------------------------------------------- reading

class Reader
{
  public:
    Reader(const std::string& bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    [[noreturn]] void fail(const std::string& message, std::size_t at) const
    {
        throw Exception(name_ + ": byte " + std::to_string(at) + ": " + message);
    }
    [[noreturn]] void fail(const std::string& message) const { fail(message, pos_); }

    void need(std::size_t n, const char* what) const
    {
        if (bytes_.size() - pos_ < n)
            fail(std::string("truncated file: expected ") + std::to_string(n) + " bytes of " + what + ", got " +
                 std::to_string(bytes_.size() - pos_));
    }
    std::int32_t i32(const char* what)
    {
        need(4, what);
        std::uint32_t u = 0;
        for (int k = 0; k < 4; ++k)
            u |= std::uint32_t(static_cast<unsigned char>(bytes_[pos_ + std::size_t(k)])) << (8 * k);
        pos_ += 4;
        return static_cast<std::int32_t>(u);
    }
    float f32(const char* what)
    {
        const auto u = static_cast<std::uint32_t>(i32(what));
        float f;
        std::memcpy(&f, &u, 4);
        return f;
    }
    std::string str(const char* what)
    {
        const std::size_t at = pos_;
        const std::int32_t n = i32(what);
        if (n < 0)
            fail(std::string("expected the length of ") + what + " (>= 0), got " + std::to_string(n), at);
        need(static_cast<std::size_t>(n), what);
        std::string s = bytes_.substr(pos_, static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        return s;
    }
    void expect(const std::string& tag)
    {
        const std::size_t at = pos_;
        const std::string s = str(tag.c_str());
        if (s != tag)
            fail("expected \"" + tag + "\", got \"" + s.substr(0, 40) + "\"", at);
    }
    std::size_t pos() const { return pos_; }
    void skip(std::size_t n) { pos_ += n; }
    const std::string& bytes() const { return bytes_; }

  private:
    const std::string& bytes_;
    std::string name_;
    std::size_t pos_ = 0;
};

/// Decodes (count, value) pairs of `size` bytes into exactly `n` bytes written by `put(index, value)`.
template <class Put> void decodeRle(Reader& in, std::uint64_t n, Put&& put)
{
    const std::size_t at = in.pos();
    const std::int32_t size = in.i32("RLE block size");
    if (size < 0 || size % 2 != 0)
        in.fail("expected an even RLE block size >= 0, got " + std::to_string(size), at);
    in.need(static_cast<std::size_t>(size), "RLE data");
    const std::string& b = in.bytes();
    const std::size_t start = in.pos();
    std::uint64_t written = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(size); k += 2)
    {
        const auto count = static_cast<unsigned char>(b[start + k]);
        const auto value = static_cast<unsigned char>(b[start + k + 1]);
        if (written + count > n)
            in.fail("RLE data decodes to more than the grid's " + std::to_string(n) + " cells", start + k);
        for (unsigned c = 0; c < count; ++c)
            put(written++, value);
    }
    if (written != n)
        in.fail("RLE data decodes to " + std::to_string(written) + " cells, expected " + std::to_string(n), at);
    in.skip(static_cast<std::size_t>(size));
}

void decompressBzip2(Reader& in, WorkspaceMap& map)
{
    const WorkspaceGridSpec& s = map.spec();
    const std::size_t nb = s.orientationBlockSize();
    const std::uint64_t cells = s.numberOfXyzCells();
    bz_stream strm{};
    if (BZ2_bzDecompressInit(&strm, 0, 0) != BZ_OK)
        in.fail("bzip2 could not start");
    const std::size_t start = in.pos();
    const std::string& bytes = in.bytes();
    strm.next_in = const_cast<char*>(bytes.data() + start);
    strm.avail_in = static_cast<unsigned>(std::min<std::size_t>(bytes.size() - start, UINT32_MAX));
    std::vector<char> block(nb);
    std::uint64_t cell = 0;
    int r = BZ_OK;
    auto failHere = [&](const std::string& m)
    {
        const std::size_t at = start + (bytes.size() - start - strm.avail_in);
        BZ2_bzDecompressEnd(&strm);
        in.fail(m, at);
    };
    while (cell < cells)
    {
        strm.next_out = block.data();
        strm.avail_out = static_cast<unsigned>(nb);
        while (strm.avail_out > 0)
        {
            r = BZ2_bzDecompress(&strm);
            if (r == BZ_STREAM_END)
                break;
            if (r == BZ_DATA_ERROR || r == BZ_DATA_ERROR_MAGIC)
                failHere("corrupted bzip2 data (" + std::string(r == BZ_DATA_ERROR_MAGIC ? "no bzip2 header" : "bad block") +
                         ")");
            if (r != BZ_OK)
                failHere("bzip2 decompression failed (" + std::to_string(r) + ")");
            if (strm.avail_in == 0 && strm.avail_out > 0)
                failHere("truncated bzip2 data: " + std::to_string(cell) + " of " + std::to_string(cells) +
                         " cells decoded");
        }
        if (strm.avail_out > 0)
            failHere("bzip2 data ends after " + std::to_string(cell) + " of " + std::to_string(cells) + " cells");
        if (std::any_of(block.begin(), block.end(), [](char c) { return c != 0; }))
            std::memcpy(map.blockForWriting(cell), block.data(), nb);
        ++cell;
        if (r == BZ_STREAM_END && cell < cells)
            failHere("bzip2 data ends after " + std::to_string(cell) + " of " + std::to_string(cells) + " cells");
    }
    if (r != BZ_STREAM_END)
    {
        // All cells read: the stream must end here (no further output).
        char extra;
        strm.next_out = &extra;
        strm.avail_out = 1;
        r = BZ2_bzDecompress(&strm);
        if (r == BZ_OK && strm.avail_out == 0)
            failHere("bzip2 data holds more than the grid's " + std::to_string(cells) + " cells");
        if (r != BZ_STREAM_END)
            failHere(strm.avail_in == 0 ? "truncated bzip2 data (no end of stream)" : "corrupted bzip2 data at its end");
    }
    const std::size_t used = bytes.size() - start - strm.avail_in;
    BZ2_bzDecompressEnd(&strm);
    in.skip(used);
}

} // namespace

OrientationType orientationOfVersion(FileVersion v)
{
    if (atLeast(v, 2, 8))
        return OrientationType::Hopf;
    if (v.major == 2 && v.minor == 7)
        return OrientationType::EulerXYZExtrinsic;
    if (v.major == 2 && v.minor == 6)
        return OrientationType::EulerXYZ;
    return OrientationType::RPY;
}

std::string serializeWorkspace(const WorkspaceMap& map, FileVersion version)
{
    SIMOX_THROW_IF(!supported(version), "workspace file: version " + versionString(version) + " is not one Simox reads");
    const WorkspaceGridSpec& s = map.spec();
    SIMOX_THROW_IF(s.orientation != orientationOfVersion(version),
                   "workspace file: version " + versionString(version) +
                       " stores another orientation parametrisation than this map's");
    const WorkspaceInfo& info = map.info();
    const bool manip = info.kind == MapKind::Manipulability;
    Writer w;
    w.str(manip ? "Manipulability Binary File" : "Reachability Binary File");
    w.i32(version.major);
    w.i32(version.minor);
    w.str(info.robotType);
    w.str(info.nodeSet);
    if (atLeast(version, 1, 2))
    {
        w.i32(static_cast<std::int32_t>(info.jointLimits.size()));
        for (const auto& [lo, hi] : info.jointLimits)
        {
            w.f32(lo);
            w.f32(hi);
        }
    }
    w.str(info.tcp);
    if (atLeast(version, 1, 2))
        w.str(info.base);
    w.str(info.staticCollisionSet.empty() ? kNotSet : info.staticCollisionSet);
    w.str(info.dynamicCollisionSet.empty() ? kNotSet : info.dynamicCollisionSet);
    w.i64clamped(info.buildUpLoops);
    w.i64clamped(info.collisionConfigs);
    w.f32(s.stepTranslation);
    w.f32(s.stepRotation);
    for (int n : s.numVoxels)
        w.i32(n);
    w.i64clamped(static_cast<std::int64_t>(map.filledCells()));
    w.i32(map.maxEntry());
    for (std::size_t k = 0; k < 6; ++k)
    {
        w.f32(s.minBounds[k]);
        w.f32(s.maxBounds[k]);
    }
    for (std::size_t k = 0; k < 6; ++k)
    {
        w.f32(info.achievedMin[k]);
        w.f32(info.achievedMax[k]);
    }
    if (atLeast(version, 2, 2) && manip)
    {
        w.str(info.measureName.empty() ? "PoseQualityManipulability" : info.measureName);
        w.i32(info.considerJointLimits ? 1 : 0);
        w.f32(info.maxManipulability);
        if (atLeast(version, 2, 3))
        {
            w.i32(info.considerSelfDistance ? 1 : 0);
            w.str(info.selfDistanceStatic.empty() ? kSelfDistNotSet : info.selfDistanceStatic);
            w.str(info.selfDistanceDynamic.empty() ? kSelfDistNotSet : info.selfDistanceDynamic);
        }
        if (atLeast(version, 2, 9))
        {
            w.f32(info.selfDistanceAlpha);
            w.f32(info.selfDistanceBeta);
        }
    }
    w.str("DATA_START");
    const std::size_t nb = s.orientationBlockSize();
    const std::vector<std::uint8_t> zeros(nb, 0);
    auto blockOf = [&](std::uint64_t i) { return map.block(i) ? map.block(i) : zeros.data(); };
    if (atLeast(version, 2, 5))
        compressBzip2(map, w.out);
    else if (version.major == 2 && version.minor == 4)
        for (std::uint64_t i = 0; i < s.numberOfXyzCells(); ++i)
        {
            std::string rle;
            appendRle(rle, blockOf(i), nb);
            w.i32(static_cast<std::int32_t>(rle.size()));
            w.out += rle;
        }
    else
    {
        std::vector<std::uint8_t> all;
        all.reserve(s.numberOfCells());
        for (std::uint64_t i = 0; i < s.numberOfXyzCells(); ++i)
            all.insert(all.end(), blockOf(i), blockOf(i) + nb);
        if (atLeast(version, 1, 3))
        {
            std::string rle;
            appendRle(rle, all.data(), all.size());
            w.i32(static_cast<std::int32_t>(rle.size()));
            w.out += rle;
        }
        else
            w.out.append(reinterpret_cast<const char*>(all.data()), all.size());
    }
    w.str("DATA_END");
    return std::move(w.out);
}

WorkspaceMap parseWorkspace(const std::string& bytes, const std::string& name, FileVersion* versionRead,
                            std::uint64_t memoryLimitBytes)
{
    Reader in(bytes, name);
    std::size_t at = in.pos();
    const std::string type = in.str("the file type");
    WorkspaceInfo info;
    if (type == "Manipulability Binary File")
        info.kind = MapKind::Manipulability;
    else if (type == "Reachability Binary File" || type == "WorkspaceRepresentation Binary File" ||
             type == "ReachabilitySpace Binary File" || type == "Reachbaility Binary File")
        info.kind = MapKind::Reachability;
    else
        in.fail("expected a workspace file type (\"Reachability Binary File\", ...), got \"" + type.substr(0, 40) + "\"",
                at);
    at = in.pos();
    FileVersion v;
    v.major = in.i32("the major version");
    v.minor = in.i32("the minor version");
    if (!supported(v))
        in.fail("unsupported version " + versionString(v) + " (expected 1.0, 1.2, 1.3 or 2.0-2.9)", at);
    if (versionRead)
        *versionRead = v;
    info.robotType = in.str("the robot type");
    info.nodeSet = in.str("the node set name");
    if (atLeast(v, 1, 2))
    {
        at = in.pos();
        const std::int32_t joints = in.i32("the joint count");
        if (joints < 0 || joints > 10000)
            in.fail("expected a joint count in [0, 10000], got " + std::to_string(joints), at);
        for (std::int32_t j = 0; j < joints; ++j)
        {
            const float lo = in.f32("a joint limit");
            const float hi = in.f32("a joint limit");
            info.jointLimits.emplace_back(lo, hi);
        }
    }
    info.tcp = in.str("the TCP name");
    if (atLeast(v, 1, 2))
        info.base = in.str("the base node name");
    info.staticCollisionSet = in.str("the static collision set");
    if (info.staticCollisionSet == kNotSet)
        info.staticCollisionSet.clear();
    info.dynamicCollisionSet = in.str("the dynamic collision set");
    if (info.dynamicCollisionSet == kNotSet)
        info.dynamicCollisionSet.clear();
    info.buildUpLoops = in.i32("buildUpLoops");
    info.collisionConfigs = in.i32("collisionConfigs");
    at = in.pos();
    const float stepTr = in.f32("the translation step");
    const float stepRot = in.f32("the rotation step");
    if (!(stepTr > 0) || !(stepRot > 0) || !std::isfinite(stepTr) || !std::isfinite(stepRot))
        in.fail("expected steps > 0, got " + std::to_string(stepTr) + " mm and " + std::to_string(stepRot) + " rad", at);
    at = in.pos();
    Voxel n;
    double cells = 1;
    for (int& k : n)
    {
        k = in.i32("the voxel counts");
        if (k <= 0)
            in.fail("expected voxel counts > 0, got " + std::to_string(k), at);
        cells *= k;
    }
    in.i32("voxelFilledCount");
    in.i32("maxEntry");
    WorkspaceGridSpec s;
    s.stepTranslation = stepTr;
    s.stepRotation = stepRot;
    s.numVoxels = n;
    s.orientation = orientationOfVersion(v);
    const std::size_t boundsAt = in.pos();
    for (std::size_t k = 0; k < 6; ++k)
    {
        s.minBounds[k] = in.f32("the bounds");
        s.maxBounds[k] = in.f32("the bounds");
        if (!(s.minBounds[k] < s.maxBounds[k]) || !std::isfinite(s.minBounds[k]) || !std::isfinite(s.maxBounds[k]))
            in.fail("expected finite bounds with min < max in dimension " + std::to_string(k) + ", got " +
                        std::to_string(s.minBounds[k]) + " and " + std::to_string(s.maxBounds[k]),
                    boundsAt + 8 * k);
    }
    for (std::size_t k = 0; k < 6; ++k)
    {
        info.achievedMin[k] = in.f32("the achieved bounds");
        info.achievedMax[k] = in.f32("the achieved bounds");
    }
    if (atLeast(v, 2, 2) && info.kind == MapKind::Manipulability)
    {
        info.measureName = in.str("the measure name");
        info.considerJointLimits = in.i32("considerJointLimits") != 0;
        info.maxManipulability = in.f32("maxManipulability");
        if (atLeast(v, 2, 3))
        {
            info.considerSelfDistance = in.i32("considerSelfDistance") != 0;
            info.selfDistanceStatic = in.str("the self-distance static set");
            info.selfDistanceDynamic = in.str("the self-distance dynamic set");
            if (info.selfDistanceStatic == kSelfDistNotSet)
                info.selfDistanceStatic.clear();
            if (info.selfDistanceDynamic == kSelfDistNotSet)
                info.selfDistanceDynamic.clear();
        }
        if (atLeast(v, 2, 9))
        {
            info.selfDistanceAlpha = in.f32("selfDistAlpha");
            info.selfDistanceBeta = in.f32("selfDistBeta");
        }
    }
    in.expect("DATA_START");
    // Before anything is allocated: the data must be able to hold the grid (a short file cannot
    // ask for gigabytes), and the grid must fit in memory.
    const double xyzCells = double(n[0]) * n[1] * n[2];
    const double dataBytes = double(bytes.size() - in.pos());
    double mostCells = 0; // that the data can decode to
    const char* layout = "";
    if (atLeast(v, 2, 5))
    {
        mostCells = dataBytes * kBzip2MostExpansion;
        layout = "bzip2 data";
    }
    else if (v.major == 2 && v.minor == 4)
    {
        mostCells = xyzCells * 4.0 <= dataBytes ? dataBytes / 2.0 * 255.0 : 0.0;
        layout = "per-cell RLE blocks (at least 4 bytes per (x,y,z) cell)";
    }
    else if (atLeast(v, 1, 3))
    {
        mostCells = dataBytes / 2.0 * 255.0;
        layout = "RLE data (at most 255 cells per 2 bytes)";
    }
    else
    {
        mostCells = dataBytes;
        layout = "raw data (1 byte per cell)";
    }
    if (cells > mostCells)
    {
        char count[32];
        std::snprintf(count, sizeof(count), "%.4g", cells);
        in.fail(std::string("the grid of ") + count + " cells cannot be in the " +
                    std::to_string(bytes.size() - in.pos()) + " bytes of " + layout + " that follow",
                at);
    }
    const double needBytes = cells + xyzCells * 8.0;
    const std::uint64_t have = memoryLimitBytes ? memoryLimitBytes : availableMemoryBytes();
    if (have && needBytes > double(have))
        in.fail("the grid of " + std::to_string(cells) + " cells would need " + std::to_string(needBytes / 1048576.0) +
                    " MiB, more than the " + std::to_string(double(have) / 1048576.0) + " MiB available",
                at);
    WorkspaceMap map(s, std::move(info));
    const std::size_t nb = s.orientationBlockSize();
    if (atLeast(v, 2, 5))
        decompressBzip2(in, map);
    else if (v.major == 2 && v.minor == 4)
        for (std::uint64_t i = 0; i < s.numberOfXyzCells(); ++i)
            decodeRle(in, nb,
                      [&](std::uint64_t k, std::uint8_t e)
                      {
                          if (e)
                              map.set(i, k, e);
                      });
    else if (atLeast(v, 1, 3))
        decodeRle(in, s.numberOfCells(),
                  [&](std::uint64_t k, std::uint8_t e)
                  {
                      if (e)
                          map.set(k / nb, k % nb, e);
                  });
    else
    {
        in.need(s.numberOfCells(), "raw cell data");
        const std::string& b = in.bytes();
        const std::size_t start = in.pos();
        for (std::uint64_t k = 0; k < s.numberOfCells(); ++k)
            if (const auto e = static_cast<std::uint8_t>(b[start + k]))
                map.set(k / nb, k % nb, e);
        in.skip(s.numberOfCells());
    }
    in.expect("DATA_END");
    if (in.pos() != bytes.size())
        in.fail(std::to_string(bytes.size() - in.pos()) + " unexpected bytes after DATA_END");
    return map;
}

void saveWorkspace(const WorkspaceMap& map, const std::string& path, FileVersion version)
{
    writeFileAtomically(path, serializeWorkspace(map, version));
}

WorkspaceMap loadWorkspace(const std::string& path, FileVersion* versionRead)
{
    return parseWorkspace(geometry::detail::readWholeFile(path), path, versionRead);
}

} // namespace simox::workspace
