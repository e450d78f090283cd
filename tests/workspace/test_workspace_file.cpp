// Simox's workspace binary files (spec simox-xml-format.md 12): round trips of every layout
// (2.9 bzip2, 2.4 per-cell RLE, 2.0-2.3 one RLE block, 1.0/1.2 raw), the header fields by hand,
// and every corrupted-file case: truncated anywhere, a flipped byte in the compressed data,
// a wrong version or type, trailing bytes; errors name the file and the byte offset, and a
// failed save leaves the old file as it was.
#include <simox/core/exception.hpp>
#include <simox/workspace/workspace_file.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

using namespace simox;
using namespace simox::workspace;
namespace fs = std::filesystem;

namespace
{

WorkspaceMap sampleMap(OrientationType orientation, MapKind kind = MapKind::Reachability)
{
    const WorkspaceGridSpec s = WorkspaceGridSpec::make(25, 0.5f, {-100, -50, 0, 0, 0, 0}, {100, 50, 40, 3, 3, 1.5f},
                                                        orientation);
    WorkspaceInfo info;
    info.kind = kind;
    info.robotType = "PlanarArm";
    info.nodeSet = "Arm";
    info.jointLimits = {{-1.5f, 1.5f}, {-2.0f, 2.5f}};
    info.tcp = "TCP";
    info.base = "Base";
    info.staticCollisionSet = "Torso";
    info.buildUpLoops = 1234;
    info.collisionConfigs = 56;
    info.achievedMin = {-90, -40, 1, 0.1f, 0.2f, 0.3f};
    info.achievedMax = {90, 40, 30, 2.9f, 2.8f, 1.4f};
    if (kind == MapKind::Manipulability)
    {
        info.measureName = "PoseQualityExtendedManipulability_JLWeightsQuadrants";
        info.considerJointLimits = true;
        info.maxManipulability = 0.75f;
        info.considerSelfDistance = true;
        info.selfDistanceStatic = "Torso";
        info.selfDistanceDynamic = "Arm";
        info.selfDistanceAlpha = 0.5f;
        info.selfDistanceBeta = 2.0f;
    }
    WorkspaceMap map(s, info);
    std::mt19937_64 random(3);
    for (int i = 0; i < 400; ++i)
    {
        Voxel v;
        for (std::size_t k = 0; k < 6; ++k)
            v[k] = static_cast<int>(random() % static_cast<std::uint64_t>(s.numVoxels[k]));
        map.set(v, static_cast<std::uint8_t>(1 + random() % 255));
    }
    return map;
}

void expectSameInfo(const WorkspaceInfo& a, const WorkspaceInfo& b, bool manipulability)
{
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.robotType, b.robotType);
    EXPECT_EQ(a.nodeSet, b.nodeSet);
    EXPECT_EQ(a.jointLimits, b.jointLimits);
    EXPECT_EQ(a.tcp, b.tcp);
    EXPECT_EQ(a.base, b.base);
    EXPECT_EQ(a.staticCollisionSet, b.staticCollisionSet);
    EXPECT_EQ(a.dynamicCollisionSet, b.dynamicCollisionSet);
    EXPECT_EQ(a.buildUpLoops, b.buildUpLoops);
    EXPECT_EQ(a.collisionConfigs, b.collisionConfigs);
    EXPECT_EQ(a.achievedMin, b.achievedMin);
    EXPECT_EQ(a.achievedMax, b.achievedMax);
    if (manipulability)
    {
        EXPECT_EQ(a.measureName, b.measureName);
        EXPECT_EQ(a.considerJointLimits, b.considerJointLimits);
        EXPECT_EQ(a.maxManipulability, b.maxManipulability);
        EXPECT_EQ(a.considerSelfDistance, b.considerSelfDistance);
        EXPECT_EQ(a.selfDistanceStatic, b.selfDistanceStatic);
        EXPECT_EQ(a.selfDistanceDynamic, b.selfDistanceDynamic);
        EXPECT_EQ(a.selfDistanceAlpha, b.selfDistanceAlpha);
        EXPECT_EQ(a.selfDistanceBeta, b.selfDistanceBeta);
    }
}

std::int32_t readInt(const std::string& bytes, std::size_t at)
{
    std::int32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

fs::path tempDir()
{
    const fs::path d = fs::temp_directory_path() / ("simox_ws_test_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
}

std::string errorOf(const std::string& bytes, const std::string& name = "map.bin")
{
    try
    {
        parseWorkspace(bytes, name);
    }
    catch (const Exception& e)
    {
        return e.what();
    }
    return "";
}

} // namespace

TEST(WorkspaceFile, Version29RoundTripsReachabilityAndManipulability)
{
    for (MapKind kind : {MapKind::Reachability, MapKind::Manipulability})
    {
        const WorkspaceMap map = sampleMap(OrientationType::Hopf, kind);
        const std::string bytes = serializeWorkspace(map);
        FileVersion v{0, 0};
        const WorkspaceMap back = parseWorkspace(bytes, "x.bin", &v);
        EXPECT_EQ(v.major, 2);
        EXPECT_EQ(v.minor, 9);
        EXPECT_TRUE(back.sameEntries(map));
        EXPECT_TRUE(back.spec() == map.spec());
        expectSameInfo(back.info(), map.info(), kind == MapKind::Manipulability);
        EXPECT_EQ(back.filledCells(), map.filledCells());
    }
}

TEST(WorkspaceFile, HeaderFieldsAsTheSpecLaysThemOut)
{
    const WorkspaceMap map = sampleMap(OrientationType::Hopf);
    const std::string b = serializeWorkspace(map);
    std::size_t at = 0;
    auto str = [&]
    {
        const std::int32_t n = readInt(b, at);
        std::string s = b.substr(at + 4, static_cast<std::size_t>(n));
        at += 4 + static_cast<std::size_t>(n);
        return s;
    };
    auto i32 = [&]
    {
        const std::int32_t v = readInt(b, at);
        at += 4;
        return v;
    };
    EXPECT_EQ(str(), "Reachability Binary File");
    EXPECT_EQ(i32(), 2);
    EXPECT_EQ(i32(), 9);
    EXPECT_EQ(str(), "PlanarArm");
    EXPECT_EQ(str(), "Arm");
    EXPECT_EQ(i32(), 2); // joints
    at += 16;
    EXPECT_EQ(str(), "TCP");
    EXPECT_EQ(str(), "Base");
    EXPECT_EQ(str(), "Torso");
    EXPECT_EQ(str(), "not set");
    EXPECT_EQ(i32(), 1234);
    EXPECT_EQ(i32(), 56);
    at += 8; // steps
    EXPECT_EQ(i32(), 9); // floor(200 / 25) + 1
    EXPECT_EQ(i32(), 5);
    EXPECT_EQ(i32(), 2);
    EXPECT_EQ(i32(), 7); // floor(3 / 0.5) + 1
    EXPECT_EQ(i32(), 7);
    EXPECT_EQ(i32(), 4);
    EXPECT_EQ(i32(), static_cast<std::int32_t>(map.filledCells()));
    EXPECT_EQ(i32(), map.maxEntry());
    at += 48 + 48; // bounds, achieved bounds
    EXPECT_EQ(str(), "DATA_START");
    EXPECT_EQ(b.substr(at, 3), "BZh"); // a standard bzip2 stream
    EXPECT_EQ(b[at + 3], '9');
    EXPECT_EQ(b.substr(b.size() - 8), "DATA_END");
}

TEST(WorkspaceFile, OlderLayoutsRoundTrip)
{
    struct Case
    {
        FileVersion version;
        OrientationType orientation;
    };
    for (const Case& c : {Case{{2, 8}, OrientationType::Hopf}, Case{{2, 7}, OrientationType::EulerXYZExtrinsic},
                          Case{{2, 6}, OrientationType::EulerXYZ}, Case{{2, 5}, OrientationType::RPY},
                          Case{{2, 4}, OrientationType::RPY}, Case{{2, 3}, OrientationType::RPY},
                          Case{{2, 0}, OrientationType::RPY}, Case{{1, 3}, OrientationType::RPY},
                          Case{{1, 2}, OrientationType::RPY}, Case{{1, 0}, OrientationType::RPY}})
    {
        SCOPED_TRACE(std::to_string(c.version.major) + "." + std::to_string(c.version.minor));
        for (MapKind kind : {MapKind::Reachability, MapKind::Manipulability})
        {
            const WorkspaceMap map = sampleMap(c.orientation, kind);
            FileVersion read{0, 0};
            const WorkspaceMap back = parseWorkspace(serializeWorkspace(map, c.version), "old.bin", &read);
            EXPECT_EQ(read.major, c.version.major);
            EXPECT_EQ(read.minor, c.version.minor);
            EXPECT_EQ(back.spec().orientation, c.orientation);
            EXPECT_TRUE(back.sameEntries(map));
            EXPECT_EQ(back.info().kind, kind);
            if (c.version.major == 1 && c.version.minor == 0)
            {
                EXPECT_TRUE(back.info().jointLimits.empty()); // 1.0 has neither limits nor base
                EXPECT_EQ(back.info().base, "");
            }
            else
                EXPECT_EQ(back.info().base, "Base");
        }
    }
    // A map whose orientation type the version cannot hold is refused.
    EXPECT_THROW(serializeWorkspace(sampleMap(OrientationType::Hopf), {2, 4}), Exception);
    EXPECT_THROW(serializeWorkspace(sampleMap(OrientationType::Hopf), {2, 10}), Exception);
}

TEST(WorkspaceFile, OldTypeNamesAreAccepted)
{
    const std::string bytes = serializeWorkspace(sampleMap(OrientationType::Hopf));
    const std::string tail = bytes.substr(4 + std::strlen("Reachability Binary File"));
    for (const std::string type : {"WorkspaceRepresentation Binary File", "ReachabilitySpace Binary File",
                                   "Reachbaility Binary File"})
    {
        std::string b(4, '\0');
        const auto n = static_cast<std::int32_t>(type.size());
        std::memcpy(b.data(), &n, 4);
        b += type + tail;
        EXPECT_EQ(parseWorkspace(b, "typo.bin").info().kind, MapKind::Reachability) << type;
    }
}

TEST(WorkspaceFile, EveryTruncationIsAnErrorNamingFileAndOffset)
{
    for (FileVersion v : {FileVersion{2, 9}, FileVersion{2, 4}, FileVersion{2, 0}, FileVersion{1, 0}})
    {
        const WorkspaceMap map = sampleMap(v.major == 2 && v.minor == 9 ? OrientationType::Hopf : OrientationType::RPY);
        const std::string bytes = serializeWorkspace(map, v);
        // Every prefix (all of them for the header, a stride through the data) fails clearly.
        for (std::size_t n = 0; n < bytes.size(); n += (n < 400 ? 1 : 7))
        {
            const std::string e = errorOf(bytes.substr(0, n), "cut.bin");
            ASSERT_FALSE(e.empty()) << "a file cut at " << n << " of " << bytes.size() << " bytes was accepted";
            EXPECT_EQ(e.rfind("cut.bin: byte ", 0), 0u) << e;
        }
    }
    // The offset is the one of the field that is cut: the version ends the 28-byte type string.
    const std::string bytes = serializeWorkspace(sampleMap(OrientationType::Hopf));
    EXPECT_NE(errorOf(bytes.substr(0, 30)).find("byte 28: truncated file"), std::string::npos) << errorOf(bytes.substr(0, 30));
}

TEST(WorkspaceFile, CorruptedDataWrongVersionAndTrailingBytes)
{
    const WorkspaceMap map = sampleMap(OrientationType::Hopf);
    const std::string bytes = serializeWorkspace(map);
    const std::size_t dataStart = bytes.find("BZh9");
    ASSERT_NE(dataStart, std::string::npos);
    // Flipped bytes inside the compressed stream: bzip2's CRCs catch them.
    int caught = 0;
    for (std::size_t at = dataStart + 10; at < bytes.size() - 20; at += 13)
    {
        std::string b = bytes;
        b[at] = static_cast<char>(b[at] ^ 0x5a);
        const std::string e = errorOf(b);
        if (!e.empty())
        {
            ++caught;
            EXPECT_EQ(e.rfind("map.bin: byte ", 0), 0u) << e;
        }
        else
            ADD_FAILURE() << "a flipped byte at " << at << " was not noticed";
    }
    EXPECT_GT(caught, 0);
    // No bzip2 header at all.
    {
        std::string b = bytes;
        b[dataStart] = 'X';
        EXPECT_NE(errorOf(b).find("corrupted bzip2 data"), std::string::npos) << errorOf(b);
    }
    // Wrong versions: 3.0, 2.10 and 1.1; the offset is the version's.
    for (auto [major, minor] : {std::pair{3, 0}, std::pair{2, 10}, std::pair{1, 1}})
    {
        std::string b = bytes;
        std::memcpy(b.data() + 28, &major, 4);
        std::memcpy(b.data() + 32, &minor, 4);
        const std::string e = errorOf(b);
        EXPECT_NE(e.find("map.bin: byte 28: unsupported version " + std::to_string(major) + "." + std::to_string(minor)),
                  std::string::npos)
            << e;
    }
    // Not a workspace file.
    {
        std::string b = bytes;
        b[4] = 'X';
        EXPECT_NE(errorOf(b).find("byte 0: expected a workspace file type"), std::string::npos) << errorOf(b);
    }
    // A negative string length.
    {
        std::string b = bytes;
        const std::int32_t n = -5;
        std::memcpy(b.data(), &n, 4);
        EXPECT_NE(errorOf(b).find("byte 0:"), std::string::npos) << errorOf(b);
    }
    // Trailing bytes, a wrong end tag.
    EXPECT_NE(errorOf(bytes + "xx").find("unexpected bytes after DATA_END"), std::string::npos);
    {
        std::string b = bytes;
        b[b.size() - 1] = 'X';
        EXPECT_NE(errorOf(b).find("expected \"DATA_END\""), std::string::npos) << errorOf(b);
    }
    // Voxel counts of 0 are refused where they are.
    {
        std::string b = serializeWorkspace(map);
        const std::size_t counts = b.find("not set") + 7 + 16; // after loops, configs, steps
        const std::int32_t zero = 0;
        std::memcpy(b.data() + counts, &zero, 4);
        EXPECT_NE(errorOf(b).find("byte " + std::to_string(counts) + ": expected voxel counts > 0"), std::string::npos)
            << errorOf(b);
    }
    // An RLE block that decodes to too many cells (2.4).
    {
        const std::string old = serializeWorkspace(sampleMap(OrientationType::RPY), {2, 4});
        std::string b = old;
        const std::size_t first = old.find("DATA_START") + 10 + 4; // the first block's size
        b[first + 4] = static_cast<char>(255);                     // the first pair's count
        EXPECT_NE(errorOf(b).find("RLE data decodes to"), std::string::npos) << errorOf(b);
    }
}

TEST(WorkspaceFile, SaveIsAtomicAndLoadNamesTheFile)
{
    const fs::path dir = tempDir();
    const fs::path file = dir / "map.bin";
    const WorkspaceMap map = sampleMap(OrientationType::Hopf);
    saveWorkspace(map, file.string());
    EXPECT_TRUE(loadWorkspace(file.string()).sameEntries(map));
    const auto size = fs::file_size(file);
    // A failing save (the map's orientation does not fit version 2.4) leaves the old file.
    EXPECT_THROW(saveWorkspace(map, file.string(), {2, 4}), Exception);
    EXPECT_EQ(fs::file_size(file), size);
    // Into a folder that does not exist: an error, nothing written.
    EXPECT_THROW(saveWorkspace(map, (dir / "missing" / "m.bin").string()), Exception);
    EXPECT_FALSE(fs::exists(dir / "missing"));
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir))
    {
        (void)e;
        ++entries;
    }
    EXPECT_EQ(entries, 1); // no temporary file left
    try
    {
        loadWorkspace((dir / "nope.bin").string());
        FAIL();
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("nope.bin"), std::string::npos);
    }
    try
    {
        loadWorkspace(dir.string()); // a folder (or a FIFO, /dev/zero) is refused before it is read
        FAIL();
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find(dir.string() + ": is a folder, not a file"), std::string::npos) << e.what();
    }
    // Truncated on disk: the path and offset are named.
    {
        std::ofstream out(dir / "short.bin", std::ios::binary);
        const std::string bytes = serializeWorkspace(map);
        out.write(bytes.data(), 100);
    }
    try
    {
        loadWorkspace((dir / "short.bin").string());
        FAIL();
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find((dir / "short.bin").string() + ": byte "), std::string::npos) << e.what();
    }
    fs::remove_all(dir);
}

// A header that asks for a grid its data cannot hold, or that does not fit the memory limit, is
// refused before anything is allocated (a 200-byte file could otherwise ask for gigabytes);
// infinite bounds or steps are refused like min >= max.
TEST(WorkspaceFile, AGridTheDataCannotHoldIsRefusedBeforeItIsAllocated)
{
    const WorkspaceMap map = sampleMap(OrientationType::RPY);
    for (FileVersion v : {FileVersion{2, 9}, FileVersion{2, 4}, FileVersion{2, 0}, FileVersion{1, 0}})
    {
        const WorkspaceMap m = v.major == 2 && v.minor == 9 ? sampleMap(OrientationType::Hopf) : map;
        std::string b = serializeWorkspace(m, v);
        const std::size_t counts = b.find("not set") + 7 + 16; // after loops, configs, steps
        const std::int32_t huge = 1 << 30;
        std::memcpy(b.data() + counts, &huge, 4);
        const std::string e = errorOf(b, "big.bin");
        EXPECT_EQ(e.rfind("big.bin: byte " + std::to_string(counts) + ": the grid of ", 0), 0u) << e;
        EXPECT_NE(e.find("cannot be in the"), std::string::npos) << e;
    }
    // The memory limit: the sample grid needs about 28 KB.
    const std::string bytes = serializeWorkspace(sampleMap(OrientationType::Hopf));
    try
    {
        parseWorkspace(bytes, "m.bin", nullptr, 1000);
        ADD_FAILURE() << "a grid over the memory limit was read";
    }
    catch (const Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("MiB available"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(parseWorkspace(bytes, "m.bin", nullptr, 1u << 20).sameEntries(sampleMap(OrientationType::Hopf)));
    // An infinite upper bound, an infinite translation step.
    {
        std::string b = bytes;
        const std::size_t bounds = b.find("not set") + 7 + 16 + 24 + 8;
        const float inf = std::numeric_limits<float>::infinity();
        std::memcpy(b.data() + bounds + 4, &inf, 4);
        EXPECT_NE(errorOf(b).find("byte " + std::to_string(bounds) + ": expected finite bounds"), std::string::npos)
            << errorOf(b);
        b = bytes;
        std::memcpy(b.data() + bounds - 40, &inf, 4); // the translation step
        EXPECT_NE(errorOf(b).find("expected steps > 0, got inf"), std::string::npos) << errorOf(b);
    }
}

// The seed corpus of the workspace fuzz harness (tests/fuzz/corpus/workspace/) is what the
// writer writes for a tiny map in every layout. SIMOX_WRITE_FUZZ_CORPUS=1 writes it again.
TEST(WorkspaceFile, FuzzCorpusIsWhatTheWriterWrites)
{
    struct Seed
    {
        const char* name;
        FileVersion version;
        OrientationType orientation;
        MapKind kind;
    };
    const fs::path folder = fs::path(SIMOX_TEST_DATA_DIR).parent_path() / "fuzz" / "corpus" / "workspace";
    const char* write = std::getenv("SIMOX_WRITE_FUZZ_CORPUS");
    const bool writing = write && std::string(write) == "1";
    int compared = 0;
    for (const Seed& seed : {Seed{"reach_1_0_raw.bin", {1, 0}, OrientationType::RPY, MapKind::Reachability},
                             Seed{"reach_1_2_raw.bin", {1, 2}, OrientationType::RPY, MapKind::Reachability},
                             Seed{"reach_2_0_rle.bin", {2, 0}, OrientationType::RPY, MapKind::Reachability},
                             Seed{"manip_2_3_rle.bin", {2, 3}, OrientationType::RPY, MapKind::Manipulability},
                             Seed{"reach_2_4_cell_rle.bin", {2, 4}, OrientationType::RPY, MapKind::Reachability},
                             Seed{"reach_2_7_bzip2.bin", {2, 7}, OrientationType::EulerXYZExtrinsic, MapKind::Reachability},
                             Seed{"reach_2_9_bzip2.bin", {2, 9}, OrientationType::Hopf, MapKind::Reachability},
                             Seed{"manip_2_9_bzip2.bin", {2, 9}, OrientationType::Hopf, MapKind::Manipulability}})
    {
        SCOPED_TRACE(seed.name);
        // 3 x 3 x 2 positions, 3 x 3 x 2 orientations: 324 cells, 12 of them set.
        const WorkspaceGridSpec s = WorkspaceGridSpec::make(50, 1.5f, {-50, -50, 0, 0, 0, 0}, {50, 50, 50, 3, 3, 1.5f},
                                                            seed.orientation);
        WorkspaceInfo info;
        info.kind = seed.kind;
        info.robotType = "Arm";
        info.nodeSet = "Joints";
        info.jointLimits = {{-1, 1}, {-2, 2}};
        info.tcp = "TCP";
        info.base = "Base";
        info.buildUpLoops = 12;
        if (seed.kind == MapKind::Manipulability)
        {
            info.measureName = "PoseQualityManipulability";
            info.considerSelfDistance = true;
            info.selfDistanceStatic = "Base";
            info.selfDistanceAlpha = 0.5f;
            info.selfDistanceBeta = 2.0f;
        }
        WorkspaceMap map(s, info);
        for (int i = 0; i < 12; ++i)
            map.set(Voxel{i % 3, (i / 3) % 3, i % 2, (i * 2) % 3, i % 3, (i / 2) % 2}, static_cast<std::uint8_t>(10 * i + 5));
        const std::string bytes = serializeWorkspace(map, seed.version);
        ASSERT_TRUE(parseWorkspace(bytes, seed.name).sameEntries(map));
        const fs::path file = folder / seed.name;
        if (writing)
        {
            fs::create_directories(folder);
            std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
            continue;
        }
        std::ifstream in(file, std::ios::binary);
        ASSERT_TRUE(in) << file << " is missing (SIMOX_WRITE_FUZZ_CORPUS=1 writes it)";
        const std::string stored((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_EQ(stored, bytes) << file << " is not what the writer writes (SIMOX_WRITE_FUZZ_CORPUS=1 writes it again)";
        ++compared;
    }
    if (!writing)
    {
        EXPECT_EQ(compared, 8);
    }
}
