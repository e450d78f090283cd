#include "reachability_session.hpp"

#include <VirtualRobot/Robot.h>

#include <simox/core/exception.hpp>
#include <simox/visualization/workspace_drawing.hpp>
#include <simox/workspace/workspace_file.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace simox::viewer
{
namespace ws = simox::workspace;

std::string ReachBuildOutcome::summary() const
{
    if (!ran)
        return "Cannot build the map: " + error;
    std::ostringstream s;
    s << posesAdded << " poses, " << filledCells << " cells filled in " << std::fixed << std::setprecision(1)
      << seconds << " s" << (cancelled ? " (stopped)" : "");
    return s.str();
}

std::string ReachQuery::summary() const
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << "TCP (" << tcpInBase.translation().x() << ", "
      << tcpInBase.translation().y() << ", " << tcpInBase.translation().z() << ") mm: ";
    if (!inGrid)
        s << "outside the map";
    else if (entry > 0)
        s << "reachable, entry " << entry;
    else
        s << "not reachable";
    return s.str();
}

ReachabilitySession::ReachabilitySession(VirtualRobot::RobotPtr robot) : robot_(std::move(robot))
{
    SIMOX_THROW_IF(!robot_, "reachability: no robot");
}

std::vector<std::string> ReachabilitySession::chainSets() const
{
    std::vector<std::string> names;
    const model::RobotModel& model = robot_->model();
    for (const model::NodeSetSpec& set : model.nodeSets())
    {
        bool chain = !set.nodes.empty();
        for (std::size_t i = 1; chain && i < set.nodes.size(); ++i)
            chain = model.isAncestorOrSelf(set.nodes[i - 1], set.nodes[i]);
        bool joints = false;
        for (model::NodeIndex n : set.nodes)
            joints = joints || model.node(n).jointIndex != model::kNoIndex;
        if (chain && joints)
            names.push_back(set.name);
    }
    return names;
}

void ReachabilitySession::adopt(ws::WorkspaceMap map, ws::WorkspaceChain chain)
{
    map_ = std::make_unique<ws::WorkspaceMap>(std::move(map));
    chain_ = std::move(chain);
}

void ReachabilitySession::load(const std::string& file)
{
    ws::WorkspaceMap map = ws::loadWorkspace(file);
    const ws::WorkspaceInfo& info = map.info();
    if (info.robotType != robot_->getType())
        throw Exception(file + ": the map is of robot type '" + info.robotType + "', this robot is '" +
                        robot_->getType() + "'");
    ws::WorkspaceChain chain;
    try
    {
        chain = ws::WorkspaceChain::make(robot_->modelPtr(), info.nodeSet, info.tcp, info.base);
    }
    catch (const Exception& e)
    {
        throw Exception(file + ": " + e.what());
    }
    adopt(std::move(map), std::move(chain));
}

void ReachabilitySession::save(const std::string& file) const
{
    ws::saveWorkspace(map(), file);
}

const ws::WorkspaceMap& ReachabilitySession::map() const
{
    SIMOX_THROW_IF(!map_, "reachability: no map (load or build one first)");
    return *map_;
}

std::string ReachabilitySession::describeMap() const
{
    if (!map_)
        return std::string();
    const ws::WorkspaceGridSpec& s = map_->spec();
    std::ostringstream d;
    d << map_->info().nodeSet << ", ";
    for (std::size_t k = 0; k < 6; ++k)
        d << s.numVoxels[k] << (k < 5 ? " x " : " cells, ");
    d << map_->filledCells() << " filled, " << map_->info().buildUpLoops << " samples";
    return d.str();
}

ReachBuildOutcome ReachabilitySession::build(const ReachBuildSettings& settings, const std::atomic<bool>* cancel,
                                             std::function<void(const ws::FillProgress&)> progress)
{
    ReachBuildOutcome outcome;
    if (!(settings.stepMm > 0) || !std::isfinite(settings.stepMm))
        outcome.error = "expected a translation step > 0 mm, got " + std::to_string(settings.stepMm);
    else if (!(settings.stepRad > 0) || !std::isfinite(settings.stepRad))
        outcome.error = "expected a rotation step > 0 rad, got " + std::to_string(settings.stepRad);
    else if (settings.samples == 0)
        outcome.error = "expected at least one sample, got 0";
    else if (settings.threads == 0)
        outcome.error = "expected at least one thread, got 0";
    if (!outcome.error.empty())
        return outcome;
    try
    {
        const model::RobotModel& model = robot_->model();
        std::string base = settings.base;
        const model::NodeSetSpec* set = model.findNodeSet(settings.nodeSet);
        if (set && base.empty() && set->kinematicRoot != model::kNoIndex &&
            std::find(set->nodes.begin(), set->nodes.end(), set->kinematicRoot) == set->nodes.end())
            base = model.node(set->kinematicRoot).name;
        ws::WorkspaceChain chain = ws::WorkspaceChain::make(robot_->modelPtr(), settings.nodeSet, settings.tcp, base);
        // As `simox reach build`: x/y/z from 2000 random configurations, the full Hopf range.
        const ws::ParameterEstimate estimate = ws::estimateParameters(chain, 2000, settings.seed);
        ws::Vector6f lo = estimate.minBounds, hi = estimate.maxBounds;
        lo[3] = lo[4] = lo[5] = 0;
        hi[3] = hi[4] = float(2 * M_PI);
        hi[5] = float(M_PI / 2);
        const ws::WorkspaceGridSpec spec = ws::WorkspaceGridSpec::make(
            static_cast<float>(settings.stepMm), static_cast<float>(settings.stepRad), lo, hi);
        ws::checkMemory(spec, static_cast<int>(settings.threads), ws::MapKind::Reachability);
        ws::WorkspaceMap map(spec, chain.describe(ws::MapKind::Reachability));
        ws::FillRequest request;
        request.samples = settings.samples;
        request.seed = settings.seed;
        request.threads = static_cast<int>(settings.threads);
        request.cancel = cancel;
        request.progress = std::move(progress);
        const auto start = std::chrono::steady_clock::now();
        const ws::FillResult result = ws::fillReachability(chain, map, request);
        outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        outcome.posesAdded = result.posesAdded;
        outcome.cancelled = cancel && cancel->load() && result.posesAdded < settings.samples;
        outcome.filledCells = map.filledCells();
        outcome.ran = true;
        adopt(std::move(map), std::move(chain));
    }
    catch (const std::exception& e)
    {
        outcome.error = e.what();
    }
    return outcome;
}

ReachQuery ReachabilitySession::queryTcp(const model::RobotData* data) const
{
    const ws::WorkspaceMap& m = map();
    ReachQuery q;
    q.tcpInBase = chain_->relativeTcpPose(data ? *data : robot_->data());
    ws::Voxel v;
    q.inGrid = m.spec().voxelOf(ws::poseToVector(q.tcpInBase, m.spec().orientation), v);
    q.entry = q.inGrid ? m.get(v) : 0;
    return q;
}

Pose ReachabilitySession::basePose() const
{
    if (!chain_ || chain_->base == model::kNoIndex)
        return Pose::Identity();
    return robot_->data().globalPose(chain_->base);
}

void ReachabilitySession::draw(visualization::DrawList& list, const ReachDrawSettings& settings) const
{
    if (!map_)
        return;
    const Pose base = basePose();
    visualization::WorkspaceStyle style;
    style.minEntry = settings.minEntry;
    if (settings.cutAxis == 0)
    {
        style.alpha = settings.voxelAlpha;
        visualization::addReachabilityVoxels(list, *map_, base, style);
        return;
    }
    SIMOX_THROW_IF(settings.cutAxis < 'x' || settings.cutAxis > 'z',
                   std::string("reachability: expected a cut axis x, y or z, got '") + settings.cutAxis + "'");
    visualization::addReachabilityCut(list, *map_, base, settings.cutAxis - 'x', settings.cutAt, style);
}

} // namespace simox::viewer
