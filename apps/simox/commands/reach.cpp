// simox reach build|query|info: reachability and manipulability maps (the manual's 3.2.6) on the
// command line. `build` fills a map on all cores (or, under mpirun, on every rank: each rank fills
// its share of the seeded sample blocks and the counts are reduced onto rank 0, which writes the
// file); `query` answers a pose; `info` describes a file.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/core/exception.hpp>
#include <simox/workspace/workspace_file.hpp>
#include <simox/workspace/workspace_fill.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#if SIMOX_HAVE_MPI
#define OMPI_SKIP_MPICXX 1 // the C API only
#include <mpi.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <thread>

namespace simox::tool
{
namespace
{

namespace ws = simox::workspace;

constexpr const char* kHelp = R"(usage: simox reach build ROBOT.xml --rns SET [--tcp NODE] [--base NODE] [--step-mm 20]
                         [--step-rad 0.4] [--samples N] [--threads T] [--seed S] [--manipulability]
                         [--bounds XMIN XMAX YMIN YMAX ZMIN ZMAX] [--bounds-samples N]
                         [--self-collision STATIC_SET DYNAMIC_SET] [--max-memory-mb M] -o MAP.bin [--json]
       simox reach query MAP.bin --pose X Y Z QW QX QY QZ [--json]
       simox reach info MAP.bin [--json]

build: a reachability map (cells count the TCP poses of random configurations of node set SET,
relative to --base, default the set's kinematic root; 255 at most, every cell halved on overflow)
or, with --manipulability, a manipulability map (each cell the best round(255 m / max m)).
Defaults: 20 mm, 0.4 rad, 1000000 samples, all cores, seed 0. The translation bounds come from
--bounds-samples (2000) random configurations widened by 20 % unless --bounds gives them; the
orientation (Hopf coordinates) spans [0, 2pi) x [0, 2pi) x [0, pi/2]. A progress bar goes to
stderr. The map is the same for any --threads and, under `mpirun -n K simox reach build ...`,
for any K (rank 0 writes the file). The file is Simox's binary format 2.9, written atomically.
query: the entry of the cell of a pose given in the map's base frame (mm, unit quaternion);
--json prints {"reachable", "entry"}.
info: the map's header; --json prints {"robot_type", "node_set", "tcp", "base", "kind", "cells",
"filled_cells", "samples", "collision_configs", "voxels", "step_mm", "step_rad", "max_entry", "version"}.
Bad input (unknown set or node, a set that is not a chain, a base inside the set, steps <= 0,
inverted bounds, a grid beyond the memory, a corrupted file) exits with status 2 and writes nothing.
)";

// The command line's one numeric-option rule (apps/common/numeric_option.hpp), with reach's ranges.
double number(const std::string& option, const std::string& text, bool positive)
{
    return parseNumberOption(option, text, positive ? NumberRange::positive() : NumberRange::any());
}

std::uint64_t integer(const std::string& option, const std::string& text, std::uint64_t min, std::uint64_t max)
{
    return parseIntegerOption<std::uint64_t>(option, text, min, max);
}

struct Args
{
    std::vector<std::string> positional;
    std::vector<std::string> rest;
    std::size_t i = 0;
    const std::string& value(const std::string& option)
    {
        if (i + 1 >= rest.size())
            throw UsageError(option + " needs a value");
        return rest[++i];
    }
};

/// Which MPI rank this process is and how many there are (0 of 1 without mpirun).
struct Ranks
{
    int rank = 0;
    int size = 1;
    bool mpi = false;
};

bool launchedByMpirun()
{
    return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

/// "[#######.........] 1.2M/5.0M samples, 2.31 M/s, 48211 cells, 0:02 left" on one stderr line.
class ProgressBar
{
  public:
    explicit ProgressBar(bool enabled) : enabled_(enabled), start_(std::chrono::steady_clock::now()) {}
    void update(const ws::FillProgress& p, bool last = false)
    {
        if (!enabled_)
            return;
        const auto now = std::chrono::steady_clock::now();
        if (!last && now - lastPrint_ < std::chrono::milliseconds(200))
            return;
        lastPrint_ = now;
        const double s = std::chrono::duration<double>(now - start_).count();
        const double rate = s > 0 ? double(p.samplesDone) / s : 0.0;
        const double left = rate > 0 ? double(p.samplesTotal - p.samplesDone) / rate : 0.0;
        constexpr int kWidth = 24;
        const int filled = p.samplesTotal ? int(kWidth * double(p.samplesDone) / double(p.samplesTotal)) : kWidth;
        char line[200];
        std::snprintf(line, sizeof line, "\r[%s%s] %llu/%llu samples, %.2f M/s, %llu cells, %d:%02d left ",
                      std::string(static_cast<std::size_t>(filled), '#').c_str(),
                      std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(),
                      static_cast<unsigned long long>(p.samplesDone), static_cast<unsigned long long>(p.samplesTotal),
                      rate / 1e6, static_cast<unsigned long long>(p.cellsFilled), int(left) / 60, int(left) % 60);
        std::cerr << line << (last ? "\n" : "") << std::flush;
    }

  private:
    bool enabled_;
    std::chrono::steady_clock::time_point start_, lastPrint_{};
};

#if SIMOX_HAVE_MPI
/// Rank r > 0 sends its allocated blocks (index, data) to rank 0, which merges them with `merge`.
template <class Block, class Grid, class Merge>
void reduceBlocks(Grid& grid, const ws::WorkspaceGridSpec& spec, const Ranks& ranks, Merge&& merge)
{
    const std::size_t nb = spec.orientationBlockSize();
    if (ranks.rank != 0)
    {
        std::vector<char> buffer;
        for (std::uint64_t i = 0; i < spec.numberOfXyzCells(); ++i)
            if (const Block* b = grid.block(i))
            {
                const std::size_t at = buffer.size();
                buffer.resize(at + sizeof(std::uint64_t) + nb * sizeof(Block));
                std::memcpy(buffer.data() + at, &i, sizeof i);
                std::memcpy(buffer.data() + at + sizeof i, b, nb * sizeof(Block));
            }
        std::uint64_t size = buffer.size();
        MPI_Send(&size, 1, MPI_UINT64_T, 0, 1, MPI_COMM_WORLD);
        for (std::uint64_t off = 0; off < size; off += (1u << 30))
            MPI_Send(buffer.data() + off, static_cast<int>(std::min<std::uint64_t>(1u << 30, size - off)), MPI_BYTE, 0, 2,
                     MPI_COMM_WORLD);
        return;
    }
    for (int r = 1; r < ranks.size; ++r)
    {
        std::uint64_t size = 0;
        MPI_Recv(&size, 1, MPI_UINT64_T, r, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        std::vector<char> buffer(size);
        for (std::uint64_t off = 0; off < size; off += (1u << 30))
            MPI_Recv(buffer.data() + off, static_cast<int>(std::min<std::uint64_t>(1u << 30, size - off)), MPI_BYTE, r, 2,
                     MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const std::size_t record = sizeof(std::uint64_t) + nb * sizeof(Block);
        std::vector<Block> block(nb);
        for (std::size_t at = 0; at + record <= buffer.size(); at += record)
        {
            std::uint64_t index;
            std::memcpy(&index, buffer.data() + at, sizeof index);
            std::memcpy(block.data(), buffer.data() + at + sizeof index, nb * sizeof(Block));
            merge(index, block.data());
        }
    }
}

void reduceResult(ws::FillResult& r)
{
    unsigned long long counts[3] = {r.posesAdded, r.collisionConfigs, r.failedSamples}, sums[3];
    MPI_Allreduce(counts, sums, 3, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    r.posesAdded = sums[0];
    r.collisionConfigs = sums[1];
    r.failedSamples = sums[2];
    int any = r.any ? 1 : 0, anyAll = 0;
    MPI_Allreduce(&any, &anyAll, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    float lo[6], hi[6];
    for (std::size_t k = 0; k < 6; ++k)
    {
        lo[k] = r.any ? r.achievedMin[k] : INFINITY;
        hi[k] = r.any ? r.achievedMax[k] : -INFINITY;
    }
    MPI_Allreduce(MPI_IN_PLACE, lo, 6, MPI_FLOAT, MPI_MIN, MPI_COMM_WORLD);
    MPI_Allreduce(MPI_IN_PLACE, hi, 6, MPI_FLOAT, MPI_MAX, MPI_COMM_WORLD);
    r.any = anyAll != 0;
    for (std::size_t k = 0; k < 6; ++k)
    {
        r.achievedMin[k] = lo[k];
        r.achievedMax[k] = hi[k];
    }
}
#endif

int runBuild(CommonOptions& options)
{
    Args a;
    a.rest = options.rest;
    std::string robotFile, rns, tcp, base, out, staticSet, dynamicSet;
    bool baseGiven = false, manipulability = false, boundsGiven = false;
    double stepMm = 20, stepRad = 0.4;
    std::uint64_t samples = 1000000, seed = 0, boundsSamples = 2000, maxMemoryMb = 0;
    int threads = 0;
    double bounds[6] = {0, 0, 0, 0, 0, 0};
    for (a.i = 0; a.i < a.rest.size(); ++a.i)
    {
        const std::string& o = a.rest[a.i];
        if (o == "--rns")
            rns = a.value(o);
        else if (o == "--tcp")
            tcp = a.value(o);
        else if (o == "--base")
        {
            base = a.value(o);
            baseGiven = true;
        }
        else if (o == "--step-mm")
            stepMm = number(o, a.value(o), true);
        else if (o == "--step-rad")
            stepRad = number(o, a.value(o), true);
        else if (o == "--samples")
            samples = integer(o, a.value(o), 1, std::uint64_t(1) << 40);
        else if (o == "--threads")
            threads = static_cast<int>(integer(o, a.value(o), 1, 1024));
        else if (o == "--seed")
            seed = integer(o, a.value(o), 0, ~std::uint64_t(0));
        else if (o == "--bounds-samples")
            boundsSamples = integer(o, a.value(o), 1, 100000000);
        else if (o == "--max-memory-mb")
            maxMemoryMb = integer(o, a.value(o), 1, std::uint64_t(1) << 30);
        else if (o == "--manipulability")
            manipulability = true;
        else if (o == "--bounds")
        {
            for (double& b : bounds)
                b = number(o, a.value(o), false);
            boundsGiven = true;
        }
        else if (o == "--self-collision")
        {
            staticSet = a.value(o);
            dynamicSet = a.value(o);
        }
        else if (o == "-o" || o == "--output")
            out = a.value(o);
        else if (o.rfind("-", 0) == 0)
            throw UsageError("reach build: unknown option '" + o + "'");
        else if (robotFile.empty())
            robotFile = o;
        else
            throw UsageError("reach build: unexpected argument '" + o + "'");
    }
    if (robotFile.empty())
        throw UsageError("reach build: which robot? (simox reach build ROBOT.xml --rns SET -o MAP.bin)");
    if (rns.empty())
        throw UsageError("reach build: which node set? (--rns SET)");
    if (out.empty())
        throw UsageError("reach build: where to? (-o MAP.bin)");
    if (boundsGiven)
        for (int k = 0; k < 3; ++k)
            if (!(bounds[2 * k] < bounds[2 * k + 1]))
                throw UsageError("--bounds: expected min < max for " + std::string(1, "xyz"[k]) + ", got " +
                                 std::to_string(bounds[2 * k]) + " and " + std::to_string(bounds[2 * k + 1]));

    Ranks ranks;
#if SIMOX_HAVE_MPI
    if (launchedByMpirun())
    {
        MPI_Init(nullptr, nullptr);
        ranks.mpi = true;
        MPI_Comm_rank(MPI_COMM_WORLD, &ranks.rank);
        MPI_Comm_size(MPI_COMM_WORLD, &ranks.size);
    }
    struct Finalize
    {
        bool on;
        ~Finalize()
        {
            if (on)
                MPI_Finalize();
        }
    } finalize{ranks.mpi};
#else
    if (launchedByMpirun())
        std::cerr << "simox: warning: this simox was built without MPI; every rank fills the whole map\n";
#endif

    const bool collision = !staticSet.empty();
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(
        robotFile, collision ? VirtualRobot::RobotIO::eCollisionModel : VirtualRobot::RobotIO::eStructure);
    const model::RobotModel& model = robot->model();
    const model::NodeSetSpec* set = model.findNodeSet(rns);
    if (set && !baseGiven && set->kinematicRoot != model::kNoIndex &&
        std::find(set->nodes.begin(), set->nodes.end(), set->kinematicRoot) == set->nodes.end())
        base = model.node(set->kinematicRoot).name;
    ws::WorkspaceChain chain = ws::WorkspaceChain::make(robot->modelPtr(), rns, tcp, base);
    if (collision)
        chain.setCollisionCheck(VirtualRobot::buildCollisionWorld(
                                    *robot, VirtualRobot::CollisionChecker::getGlobalCollisionChecker()->getBackend()),
                                staticSet, dynamicSet);

    const int threadCount = threads ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    ws::ManipulabilityOptions measure;
    const ws::ParameterEstimate estimate = ws::estimateParameters(chain, static_cast<int>(boundsSamples), seed,
                                                                  ws::OrientationType::Hopf,
                                                                  manipulability ? &measure : nullptr);
    ws::Vector6f lo = estimate.minBounds, hi = estimate.maxBounds;
    if (boundsGiven)
        for (std::size_t k = 0; k < 3; ++k)
        {
            lo[k] = static_cast<float>(bounds[2 * k]);
            hi[k] = static_cast<float>(bounds[2 * k + 1]);
        }
    lo[3] = lo[4] = lo[5] = 0;
    hi[3] = hi[4] = float(2 * M_PI);
    hi[5] = float(M_PI / 2);
    const ws::WorkspaceGridSpec spec =
        ws::WorkspaceGridSpec::make(static_cast<float>(stepMm), static_cast<float>(stepRad), lo, hi);
    const ws::MapKind kind = manipulability ? ws::MapKind::Manipulability : ws::MapKind::Reachability;
    ws::checkMemory(spec, threadCount, kind, maxMemoryMb * 1024 * 1024);

    ws::WorkspaceMap map(spec, chain.describe(kind));
    if (manipulability)
    {
        map.info().measureName = ws::manipulabilityMeasureName(measure);
        map.info().maxManipulability = estimate.maxManipulability > 0 ? estimate.maxManipulability : 1.0f;
    }
    ws::FillRequest request;
    request.samples = samples;
    request.seed = seed;
    request.threads = threadCount;
    request.shareIndex = ranks.rank;
    request.shareCount = ranks.size;
    request.checkSelfCollisions = collision;
    ProgressBar bar(ranks.rank == 0 && !options.json);
    request.progress = [&](const ws::FillProgress& p) { bar.update(p); };
    const auto start = std::chrono::steady_clock::now();
    ws::FillResult result;
    if (!manipulability)
    {
        ws::CountGrid counts = ws::countPoses(chain, spec, request, result);
#if SIMOX_HAVE_MPI
        if (ranks.mpi)
        {
            reduceBlocks<std::uint32_t>(counts, spec, ranks,
                                        [&](std::uint64_t index, const std::uint32_t* b)
                                        {
                                            std::uint32_t* dst = counts.blockForWriting(index);
                                            for (std::size_t k = 0; k < spec.orientationBlockSize(); ++k)
                                                dst[k] += b[k];
                                        });
            reduceResult(result);
        }
#endif
        if (ranks.rank == 0)
            ws::applyCounts(map, counts);
    }
    else
    {
        ws::WorkspaceMap local =
            ws::manipulabilityPoses(chain, spec, measure, map.info().maxManipulability, request, result);
#if SIMOX_HAVE_MPI
        if (ranks.mpi)
        {
            reduceBlocks<std::uint8_t>(local, spec, ranks,
                                       [&](std::uint64_t index, const std::uint8_t* b)
                                       {
                                           std::uint8_t* dst = local.blockForWriting(index);
                                           for (std::size_t k = 0; k < spec.orientationBlockSize(); ++k)
                                               dst[k] = std::max(dst[k], b[k]);
                                       });
            reduceResult(result);
        }
#endif
        if (ranks.rank == 0)
            ws::mergeMax(map, local);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (ranks.rank != 0)
        return 0;
    ws::recordFill(map, result);
    bar.update({result.posesAdded, result.posesAdded, map.filledCells()}, true);
    ws::saveWorkspace(map, out);
    const double rate = seconds > 0 ? double(result.posesAdded) / seconds : 0.0;
    if (options.json)
        std::cout << jsonText(nlohmann::json{{"file", out},
                                    {"kind", manipulability ? "manipulability" : "reachability"},
                                    {"samples", result.posesAdded},
                                    {"cells", spec.numberOfCells()},
                                    {"filled_cells", map.filledCells()},
                                    {"max_entry", map.maxEntry()},
                                    {"threads", threadCount},
                                    {"ranks", ranks.size},
                                    {"seconds", seconds},
                                    {"poses_per_s", rate}})
                  << '\n';
    else
        std::cout << "wrote " << out << ": " << result.posesAdded << " poses, " << map.filledCells() << " of "
                  << spec.numberOfCells() << " cells filled, max entry " << int(map.maxEntry()) << ", " << seconds
                  << " s (" << rate / 1e6 << " M poses/s on " << threadCount << " thread(s) x " << ranks.size
                  << " rank(s))\n";
    return 0;
}

std::string oneFile(const CommonOptions& options, const char* command, std::vector<std::string>* rest)
{
    std::string file;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        if (a.rfind("--", 0) == 0 && rest)
        {
            rest->push_back(a);
            continue;
        }
        if (a.rfind("-", 0) == 0 && !rest)
            throw UsageError(std::string("reach ") + command + ": unknown option '" + a + "'");
        if (!rest || file.empty())
        {
            if (!file.empty())
                throw UsageError(std::string("reach ") + command + ": unexpected argument '" + a + "'");
            file = a;
        }
        else
            rest->push_back(a);
    }
    if (file.empty())
        throw UsageError(std::string("reach ") + command + ": which map? (simox reach " + command + " MAP.bin)");
    return file;
}

int runQuery(const CommonOptions& options)
{
    std::vector<std::string> rest;
    const std::string file = oneFile(options, "query", &rest);
    std::vector<double> pose;
    for (std::size_t i = 0; i < rest.size(); ++i)
    {
        if (rest[i] != "--pose")
            throw UsageError("reach query: unknown option '" + rest[i] + "'");
        if (rest.size() - i - 1 < 7)
            throw UsageError("--pose needs 7 numbers: X Y Z QW QX QY QZ");
        for (int k = 1; k <= 7; ++k)
            pose.push_back(number("--pose", rest[i + static_cast<std::size_t>(k)], false));
        i += 7;
    }
    if (pose.size() != 7)
        throw UsageError("reach query: which pose? (--pose X Y Z QW QX QY QZ)");
    Eigen::Quaterniond q(pose[3], pose[4], pose[5], pose[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3)
        throw UsageError("--pose: expected a unit quaternion, got norm " + std::to_string(q.norm()));
    const ws::WorkspaceMap map = ws::loadWorkspace(file);
    Pose p = Pose::Identity();
    p.linear() = q.normalized().toRotationMatrix();
    p.translation() << pose[0], pose[1], pose[2];
    const int entry = map.entry(p);
    if (options.json)
        std::cout << jsonText(nlohmann::json{{"reachable", entry > 0}, {"entry", entry}}) << '\n';
    else
        std::cout << (entry > 0 ? "reachable" : "not reachable") << " (entry " << entry << ")\n";
    return 0;
}

int runInfoOf(const CommonOptions& options)
{
    const std::string file = oneFile(options, "info", nullptr);
    ws::FileVersion version;
    const ws::WorkspaceMap map = ws::loadWorkspace(file, &version);
    const ws::WorkspaceInfo& i = map.info();
    const ws::WorkspaceGridSpec& s = map.spec();
    nlohmann::json voxels = nlohmann::json::array();
    for (int n : s.numVoxels)
        voxels.push_back(n);
    const nlohmann::json j{{"robot_type", i.robotType},
                           {"node_set", i.nodeSet},
                           {"tcp", i.tcp},
                           {"base", i.base},
                           {"kind", i.kind == ws::MapKind::Manipulability ? "manipulability" : "reachability"},
                           {"cells", s.numberOfCells()},
                           {"filled_cells", map.filledCells()},
                           {"samples", i.buildUpLoops},
                           {"collision_configs", i.collisionConfigs},
                           {"voxels", voxels},
                           {"step_mm", s.stepTranslation},
                           {"step_rad", s.stepRotation},
                           {"max_entry", map.maxEntry()},
                           {"version", std::to_string(version.major) + "." + std::to_string(version.minor)}};
    if (options.json)
        std::cout << jsonText(j) << '\n';
    else
        for (const auto& [k, v] : j.items())
            std::cout << k << ": " << jsonText(v, -1) << '\n';
    return 0;
}

} // namespace

int runReach(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help || options.rest.empty())
    {
        (options.help ? std::cout : std::cerr) << kHelp;
        return options.help ? 0 : 2;
    }
    const std::string sub = options.rest.front();
    options.rest.erase(options.rest.begin());
    if (sub == "build")
    {
        takeDataPaths(options.rest);
        return runBuild(options);
    }
    if (sub == "query")
        return runQuery(options);
    if (sub == "info")
        return runInfoOf(options);
    throw UsageError("reach: unknown subcommand '" + sub + "' (build, query or info)");
}

} // namespace simox::tool
