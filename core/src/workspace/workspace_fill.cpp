#include <simox/workspace/workspace_fill.hpp>

#include <simox/core/exception.hpp>
#include <simox/model/kinematics.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace simox::workspace
{
namespace
{

std::uint64_t splitmix64(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

/// Joint sampling ranges of the chain: the limits, one turn for limitless joints.
struct SampleRanges
{
    Eigen::VectorXd lo, span;
    explicit SampleRanges(const WorkspaceChain& chain)
    {
        const auto n = chain.group.size();
        lo.resize(n);
        span.resize(n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            const model::Node& node = chain.model->node(chain.group.nodes[static_cast<std::size_t>(i)]);
            double l = node.joint.limits.lo, h = node.joint.limits.hi;
            if (node.joint.limits.limitless)
            {
                l = -M_PI;
                h = M_PI;
            }
            if (node.jointIndex == model::kNoIndex)
                l = h = 0;
            lo[i] = l;
            span[i] = std::max(0.0, h - l);
        }
    }
    void draw(std::mt19937_64& random, Eigen::VectorXd& q) const
    {
        for (Eigen::Index i = 0; i < lo.size(); ++i)
            q[i] = lo[i] + span[i] * (static_cast<double>(random() >> 11) * 0x1.0p-53);
    }
};

/// One thread's counters, a cache line of its own (they change on every sample).
struct alignas(64) ThreadTotals
{
    FillResult result;
    std::uint64_t newCells = 0;
};

void extend(FillResult& r, const Vector6f& x)
{
    if (!r.any)
    {
        r.achievedMin = r.achievedMax = x;
        r.any = true;
        return;
    }
    for (std::size_t k = 0; k < 6; ++k)
    {
        r.achievedMin[k] = std::min(r.achievedMin[k], x[k]);
        r.achievedMax[k] = std::max(r.achievedMax[k], x[k]);
    }
}

void combine(FillResult& into, const FillResult& r)
{
    into.posesAdded += r.posesAdded;
    into.collisionConfigs += r.collisionConfigs;
    into.failedSamples += r.failedSamples;
    if (r.any)
    {
        extend(into, r.achievedMin);
        extend(into, r.achievedMax);
    }
}

/// Runs this process's share of the sample blocks on the requested threads. Thread t makes its
/// sink with makeSink(t) on its own stack; `sink.add(data, voxel, inGrid)` is called for every
/// accepted configuration and `sink.flush()` when the thread is done. Both return the number of
/// cells they filled that were empty in that thread's own storage (for the progress line).
template <class MakeSink>
FillResult runBlocks(const WorkspaceChain& chain, const WorkspaceGridSpec& spec, const FillRequest& request, int threads,
                     MakeSink&& makeSink)
{
    SIMOX_THROW_IF(!chain.model, "workspace fill: the chain has no model");
    SIMOX_THROW_IF(request.blockSize == 0, "workspace fill: expected a block size > 0, got 0");
    SIMOX_THROW_IF(request.shareCount < 1 || request.shareIndex < 0 || request.shareIndex >= request.shareCount,
                   "workspace fill: expected 0 <= shareIndex < shareCount, got " + std::to_string(request.shareIndex) +
                       " of " + std::to_string(request.shareCount));
    SIMOX_THROW_IF(request.checkSelfCollisions && !chain.world,
                   "workspace fill: self-collision checks requested but the chain has no collision world");
    const std::uint64_t blocks = (request.samples + request.blockSize - 1) / request.blockSize;
    std::vector<std::uint64_t> mine;
    for (std::uint64_t b = static_cast<std::uint64_t>(request.shareIndex); b < blocks;
         b += static_cast<std::uint64_t>(request.shareCount))
        mine.push_back(b);
    std::uint64_t myTotal = 0;
    for (std::uint64_t b : mine)
        myTotal += std::min(request.blockSize, request.samples - b * request.blockSize);

    std::atomic<std::size_t> next{0};
    std::atomic<std::uint64_t> done{0}, cells{0};
    std::mutex progressMutex;
    std::vector<ThreadTotals> totals(static_cast<std::size_t>(threads));
    const SampleRanges ranges(chain);
    const model::RobotData initial(*chain.model);

    const VoxelIndexer indexer(spec);
    auto work = [&](int t)
    {
        model::RobotData data = initial;
        data.enforceJointLimits = false;
        collision::WorldScratch scratch;
        Eigen::VectorXd q(chain.group.size());
        // Counted here, copied to totals[t] at the end: no cache line shared with another thread.
        ThreadTotals mineTotals;
        auto sink = makeSink(t);
        std::uint64_t reported = 0;
        for (std::size_t i; (i = next.fetch_add(1)) < mine.size();)
        {
            if (request.cancel && request.cancel->load())
                break;
            const std::uint64_t b = mine[i];
            std::mt19937_64 random(blockSeed(request.seed, b));
            const std::uint64_t n = std::min(request.blockSize, request.samples - b * request.blockSize);
            for (std::uint64_t s = 0; s < n; ++s)
            {
                ranges.draw(random, q);
                chain.group.setValues(*chain.model, data, q);
                if (request.checkSelfCollisions)
                {
                    int tries = 0;
                    bool colliding = chain.world->inCollision(data, &chain.collisionPairs, scratch);
                    while (colliding && tries < request.maxCollisionRetries)
                    {
                        ++mineTotals.result.collisionConfigs;
                        ++tries;
                        ranges.draw(random, q);
                        chain.group.setValues(*chain.model, data, q);
                        colliding = chain.world->inCollision(data, &chain.collisionPairs, scratch);
                    }
                    if (colliding)
                    {
                        ++mineTotals.result.collisionConfigs;
                        ++mineTotals.result.failedSamples;
                        continue;
                    }
                }
                const Vector6f x = poseToVector(chain.relativeTcpPose(data), spec.orientation);
                extend(mineTotals.result, x);
                ++mineTotals.result.posesAdded;
                Voxel v;
                const bool inGrid = indexer.voxelOf(x, v);
                mineTotals.newCells += sink.add(data, v, inGrid);
            }
            const std::uint64_t d = done.fetch_add(n) + n;
            cells.fetch_add(mineTotals.newCells - reported);
            reported = mineTotals.newCells;
            if (request.progress)
            {
                std::lock_guard<std::mutex> lock(progressMutex);
                request.progress(FillProgress{d, myTotal, cells.load()});
            }
        }
        mineTotals.newCells += sink.flush();
        totals[static_cast<std::size_t>(t)] = mineTotals;
    };
    if (threads == 1)
        work(0);
    else
    {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t)
            pool.emplace_back(work, t);
        for (auto& th : pool)
            th.join();
    }
    FillResult result;
    for (const ThreadTotals& t : totals)
        combine(result, t.result);
    return result;
}

int threadCount(const FillRequest& request)
{
    SIMOX_THROW_IF(request.threads < 0, "workspace fill: expected threads >= 0, got " + std::to_string(request.threads));
    if (request.threads == 0)
        return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    return request.threads;
}

} // namespace

std::uint64_t blockSeed(std::uint64_t seed, std::uint64_t block)
{
    return splitmix64(splitmix64(seed) ^ (block * 0xd1b54a32d192ed03ull));
}

WorkspaceChain WorkspaceChain::make(std::shared_ptr<const model::RobotModel> model, const std::string& nodeSet,
                                    const std::string& tcp, const std::string& base)
{
    SIMOX_THROW_IF(!model, "workspace: no robot model");
    const model::NodeSetSpec* set = model->findNodeSet(nodeSet);
    if (!set)
    {
        std::string names;
        for (const auto& s : model->nodeSets())
            names += (names.empty() ? "" : ", ") + s.name;
        throw Exception("workspace: robot '" + model->type() + "' has no node set '" + nodeSet + "' (it has: " + names +
                        ")");
    }
    SIMOX_THROW_IF(set->nodes.empty(), "workspace: node set '" + nodeSet + "' is empty");
    for (model::NodeIndex n : set->nodes)
        SIMOX_THROW_IF(model::isMultiDof(model->node(n).joint.type),
                       "workspace: node '" + model->node(n).name + "' of node set '" + nodeSet + "' has a " +
                           model::toString(model->node(n).joint.type) +
                           " joint (expected revolute and prismatic joints: a map samples each joint within its limits)");
    for (std::size_t i = 1; i < set->nodes.size(); ++i)
        if (!model->isAncestorOrSelf(set->nodes[i - 1], set->nodes[i]))
            throw Exception("workspace: node set '" + nodeSet + "' is not a kinematic chain: '" +
                            model->node(set->nodes[i - 1]).name + "' is not an ancestor of '" +
                            model->node(set->nodes[i]).name + "'");
    WorkspaceChain c;
    c.nodeSetName = nodeSet;
    c.group = kinematics::JointGroup(*model, set->nodes);
    c.tcp = set->tcp != model::kNoIndex ? set->tcp : set->nodes.back();
    if (!tcp.empty())
    {
        c.tcp = model->findNode(tcp);
        SIMOX_THROW_IF(c.tcp == model::kNoIndex, "workspace: robot '" + model->type() + "' has no TCP node '" + tcp + "'");
    }
    if (!base.empty())
    {
        c.base = model->findNode(base);
        SIMOX_THROW_IF(c.base == model::kNoIndex,
                       "workspace: robot '" + model->type() + "' has no base node '" + base + "'");
        for (model::NodeIndex n : set->nodes)
            if (n == c.base)
                throw Exception("workspace: the base node '" + base + "' belongs to node set '" + nodeSet +
                                "' (expected a node outside the set)");
    }
    c.model = std::move(model);
    return c;
}

void WorkspaceChain::setCollisionCheck(collision::CollisionWorldPtr w, const std::string& staticSet,
                                       const std::string& dynamicSet)
{
    SIMOX_THROW_IF(!w, "workspace: no collision world");
    auto nodesOf = [&](const std::string& name)
    {
        const model::NodeSetSpec* s = model->findNodeSet(name);
        SIMOX_THROW_IF(!s, "workspace: robot '" + model->type() + "' has no node set '" + name + "' (collision set)");
        return s->nodes;
    };
    setCollisionCheck(std::move(w), nodesOf(staticSet), nodesOf(dynamicSet), staticSet, dynamicSet);
}

void WorkspaceChain::setCollisionCheck(collision::CollisionWorldPtr w, const std::vector<model::NodeIndex>& staticNodes,
                                       const std::vector<model::NodeIndex>& dynamicNodes, const std::string& staticName,
                                       const std::string& dynamicName)
{
    SIMOX_THROW_IF(!w, "workspace: no collision world");
    SIMOX_THROW_IF(w->robot().get() != model.get(), "workspace: the collision world is not one of this chain's robot");
    collisionPairs = w->pairsBetween(w->bodiesOfNodes(staticNodes), w->bodiesOfNodes(dynamicNodes));
    world = std::move(w);
    staticCollisionSet = staticName;
    dynamicCollisionSet = dynamicName;
}

Pose WorkspaceChain::relativeTcpPose(const model::RobotData& data) const
{
    if (base == model::kNoIndex)
        return data.globalPose(tcp);
    return data.globalPose(base).inverse(Eigen::Isometry) * data.globalPose(tcp);
}

WorkspaceInfo WorkspaceChain::describe(MapKind kind) const
{
    WorkspaceInfo info;
    info.kind = kind;
    info.robotType = model->type();
    info.nodeSet = nodeSetName;
    for (Eigen::Index i = 0; i < group.size(); ++i)
        info.jointLimits.emplace_back(static_cast<float>(group.lo[i]), static_cast<float>(group.hi[i]));
    info.tcp = model->node(tcp).name;
    info.base = base == model::kNoIndex ? "" : model->node(base).name;
    info.staticCollisionSet = staticCollisionSet;
    info.dynamicCollisionSet = dynamicCollisionSet;
    return info;
}

CountGrid countPoses(const WorkspaceChain& chain, const WorkspaceGridSpec& spec, const FillRequest& request,
                     FillResult& result)
{
    const int threads = threadCount(request);
    std::vector<std::unique_ptr<CountGrid>> grids;
    for (int t = 0; t < threads; ++t)
        grids.push_back(std::make_unique<CountGrid>(spec));
    // The count of a sample is incremented one sample later: its cache line is prefetched at
    // once and arrives while the next sample's forward kinematics runs (the grids are far larger
    // than the caches, so a direct increment would wait for memory on most samples).
    struct CountSink
    {
        CountGrid* grid;
        const VoxelIndexer* indexer;
        std::uint32_t* pending = nullptr;
        std::uint64_t add(const model::RobotData&, const Voxel& v, bool inGrid)
        {
            const std::uint64_t fresh = flush();
            if (inGrid)
            {
                pending = grid->blockForWriting(indexer->xyzIndex(v)) + indexer->orientationIndex(v);
                __builtin_prefetch(pending, 1);
            }
            return fresh;
        }
        std::uint64_t flush()
        {
            if (!pending)
                return 0;
            const bool fresh = (*pending)++ == 0;
            pending = nullptr;
            return fresh ? 1 : 0;
        }
    };
    const VoxelIndexer indexer(spec);
    result = runBlocks(chain, spec, request, threads,
                       [&](int t) { return CountSink{grids[static_cast<std::size_t>(t)].get(), &indexer}; });
    // The merge on the same threads, each over its own range of (x,y,z) cells of grid 0.
    if (threads > 1)
    {
        const std::uint64_t cells = spec.numberOfXyzCells();
        auto mergeRange = [&](int part)
        {
            const std::uint64_t begin = cells * std::uint64_t(part) / std::uint64_t(threads);
            const std::uint64_t end = cells * std::uint64_t(part + 1) / std::uint64_t(threads);
            for (int t = 1; t < threads; ++t)
                grids[0]->merge(*grids[static_cast<std::size_t>(t)], begin, end);
        };
        std::vector<std::thread> pool;
        for (int part = 1; part < threads; ++part)
            pool.emplace_back(mergeRange, part);
        mergeRange(0);
        for (auto& th : pool)
            th.join();
    }
    return std::move(*grids[0]);
}

void recordFill(WorkspaceMap& map, const FillResult& result)
{
    WorkspaceInfo& info = map.info();
    if (result.any)
    {
        if (info.buildUpLoops == 0)
        {
            info.achievedMin = result.achievedMin;
            info.achievedMax = result.achievedMax;
        }
        else
            for (std::size_t k = 0; k < 6; ++k)
            {
                info.achievedMin[k] = std::min(info.achievedMin[k], result.achievedMin[k]);
                info.achievedMax[k] = std::max(info.achievedMax[k], result.achievedMax[k]);
            }
    }
    info.buildUpLoops += static_cast<std::int64_t>(result.posesAdded);
    info.collisionConfigs += static_cast<std::int64_t>(result.collisionConfigs);
}

FillResult fillReachability(const WorkspaceChain& chain, WorkspaceMap& map, const FillRequest& request)
{
    FillResult result;
    const CountGrid counts = countPoses(chain, map.spec(), request, result);
    applyCounts(map, counts, request.adjustOnOverflow);
    recordFill(map, result);
    return result;
}

std::uint8_t manipulabilityEntry(double quality, float maxManipulability)
{
    double m = maxManipulability > 0 ? quality / maxManipulability : 0.0;
    m = std::clamp(m, 0.0, 1.0);
    return static_cast<std::uint8_t>(std::max(1L, std::lround(255.0 * m)));
}

WorkspaceMap manipulabilityPoses(const WorkspaceChain& chain, const WorkspaceGridSpec& spec,
                                 const ManipulabilityOptions& measure, float maxManipulability,
                                 const FillRequest& request, FillResult& result)
{
    const int threads = threadCount(request);
    std::vector<std::unique_ptr<WorkspaceMap>> maps;
    for (int t = 0; t < threads; ++t)
        maps.push_back(std::make_unique<WorkspaceMap>(spec));
    struct MaxSink
    {
        WorkspaceMap* map;
        const WorkspaceChain* chain;
        const ManipulabilityOptions* measure;
        float maxManipulability;
        std::uint64_t add(const model::RobotData& data, const Voxel& v, bool inGrid)
        {
            if (!inGrid)
                return 0;
            const std::uint8_t e = manipulabilityEntry(
                manipulability(*chain->model, data, chain->group, chain->tcp, *measure), maxManipulability);
            std::uint8_t& c = map->blockForWriting(map->spec().xyzIndex(v))[map->spec().orientationIndex(v)];
            const bool fresh = c == 0;
            c = std::max(c, e);
            return fresh ? 1 : 0;
        }
        std::uint64_t flush() { return 0; }
    };
    result = runBlocks(chain, spec, request, threads,
                       [&](int t) {
                           return MaxSink{maps[static_cast<std::size_t>(t)].get(), &chain, &measure, maxManipulability};
                       });
    for (int t = 1; t < threads; ++t)
    {
        mergeMax(*maps[0], *maps[static_cast<std::size_t>(t)]);
        maps[static_cast<std::size_t>(t)].reset();
    }
    return std::move(*maps[0]);
}

FillResult fillManipulability(const WorkspaceChain& chain, WorkspaceMap& map, const ManipulabilityOptions& measure,
                              const FillRequest& request)
{
    FillResult result;
    const WorkspaceMap local =
        manipulabilityPoses(chain, map.spec(), measure, map.info().maxManipulability, request, result);
    mergeMax(map, local);
    recordFill(map, result);
    return result;
}

ParameterEstimate estimateParameters(const WorkspaceChain& chain, int samples, std::uint64_t seed,
                                     OrientationType orientation, const ManipulabilityOptions* measure)
{
    SIMOX_THROW_IF(samples < 1, "workspace: expected at least 1 sample for the bounds, got " + std::to_string(samples));
    const SampleRanges ranges(chain);
    model::RobotData data(*chain.model);
    data.enforceJointLimits = false;
    std::mt19937_64 random(blockSeed(seed, ~0ull));
    Eigen::VectorXd q(chain.group.size());
    FillResult r;
    ParameterEstimate e;
    for (int i = 0; i < samples; ++i)
    {
        ranges.draw(random, q);
        chain.group.setValues(*chain.model, data, q);
        extend(r, poseToVector(chain.relativeTcpPose(data), orientation));
        if (measure)
            e.maxManipulability = std::max(
                e.maxManipulability, static_cast<float>(manipulability(*chain.model, data, chain.group, chain.tcp, *measure)));
    }
    for (std::size_t k = 0; k < 6; ++k)
    {
        float range = r.achievedMax[k] - r.achievedMin[k];
        const float widen = (k < 3 ? 0.2f : 0.05f) * range;
        e.minBounds[k] = r.achievedMin[k] - widen;
        e.maxBounds[k] = r.achievedMax[k] + widen;
        if (!(e.minBounds[k] < e.maxBounds[k])) // a dimension the chain does not move
        {
            const float pad = k < 3 ? 1.0f : 0.01f;
            e.minBounds[k] -= pad;
            e.maxBounds[k] += pad;
        }
    }
    return e;
}

std::uint64_t worstCaseFillBytes(const WorkspaceGridSpec& spec, int threads, MapKind kind)
{
    double cells = 1;
    for (int n : spec.numVoxels)
        cells *= n;
    const double perThread = kind == MapKind::Reachability ? 4.0 : 1.0;
    const double bytes = cells * (1.0 + perThread * std::max(1, threads)) +
                         double(spec.numVoxels[0]) * spec.numVoxels[1] * spec.numVoxels[2] * 8.0 * (1 + std::max(1, threads));
    return bytes > 1.8e19 ? ~0ull : static_cast<std::uint64_t>(bytes);
}

void checkMemory(const WorkspaceGridSpec& spec, int threads, MapKind kind, std::uint64_t limitBytes)
{
    const std::uint64_t need = worstCaseFillBytes(spec, threads, kind);
    const std::uint64_t have = limitBytes ? limitBytes : availableMemoryBytes();
    if (have && need > have)
    {
        std::ostringstream m;
        m << "workspace grid of " << spec.numVoxels[0] << "x" << spec.numVoxels[1] << "x" << spec.numVoxels[2] << "x"
          << spec.numVoxels[3] << "x" << spec.numVoxels[4] << "x" << spec.numVoxels[5]
          << " cells would need up to " << double(need) / (1024.0 * 1024.0) << " MiB with " << threads
          << " thread(s), but " << double(have) / (1024.0 * 1024.0)
          << " MiB are available: use larger steps or smaller bounds";
        throw Exception(m.str());
    }
}

} // namespace simox::workspace
