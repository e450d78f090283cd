// bench_workspace: poses added per second to a reachability map (FK + a cell update) for the
// Panda (../shared/bench) and ArmarIII's TorsoRightArm, on 1 and 2 threads, with and without
// self-collision checks, on 1 and 2 MPI ranks (through `mpirun simox reach build` when MPI was
// built), and the median time of one isReachable query. Prints a table, or with --json
// {"rows": [{"robot", "threads", "ranks", "collision", "poses_per_s"}], "query_ns_median", ...}.
#include "bench_timing.hpp"

#include <simox/collision/collision_world.hpp>
#include <simox/collision/pqp_backend.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/workspace/workspace_fill.hpp>

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <thread>

using namespace simox;
namespace ws = simox::workspace;

namespace
{

struct RobotCase
{
    std::string name, file, set, base;
    std::vector<std::string> staticNodes, dynamicNodes;
};

struct Row
{
    std::string robot;
    int threads = 1, ranks = 1;
    bool collision = false;
    double posesPerS = 0;
    std::uint64_t samples = 0;
    std::uint64_t rejected = 0;
};

ws::WorkspaceGridSpec gridOf(const ws::WorkspaceChain& chain)
{
    const ws::ParameterEstimate e = ws::estimateParameters(chain, 2000, 1);
    ws::Vector6f lo = e.minBounds, hi = e.maxBounds;
    lo[3] = lo[4] = lo[5] = 0;
    hi[3] = hi[4] = float(2 * M_PI);
    hi[5] = float(M_PI / 2);
    return ws::WorkspaceGridSpec::make(100.0f, 0.5f, lo, hi);
}

double fillRate(const ws::WorkspaceChain& chain, const ws::WorkspaceGridSpec& spec, int threads, bool collision,
                std::uint64_t samples, std::uint64_t& rejected)
{
    double best = 0;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
        ws::WorkspaceMap map(spec);
        ws::FillRequest r;
        r.samples = samples;
        r.seed = 17 + static_cast<std::uint64_t>(repeat);
        r.threads = threads;
        r.checkSelfCollisions = collision;
        const auto start = bench::Clock::now();
        const ws::FillResult result = ws::fillReachability(chain, map, r);
        const double s = bench::nsSince(start) * 1e-9;
        rejected = result.collisionConfigs;
        best = std::max(best, double(result.posesAdded) / s);
    }
    return best;
}

/// Poses per second of the fill's forward kinematics alone on one thread (the same sampling,
/// setValues and the TCP pose in the base frame, no cell update): the bound the fill can reach.
double fkOnlyRate(const ws::WorkspaceChain& chain, std::uint64_t samples)
{
    double best = 0;
    model::RobotData data(*chain.model);
    data.enforceJointLimits = false;
    Eigen::VectorXd q(chain.group.size());
    for (int repeat = 0; repeat < 3; ++repeat)
    {
        std::mt19937_64 random(ws::blockSeed(9, static_cast<std::uint64_t>(repeat)));
        double sink = 0;
        const auto start = bench::Clock::now();
        for (std::uint64_t s = 0; s < samples; ++s)
        {
            for (Eigen::Index j = 0; j < q.size(); ++j)
                q[j] = chain.group.lo[j] + (chain.group.hi[j] - chain.group.lo[j]) * double(random() >> 11) * 0x1.0p-53;
            chain.group.setValues(*chain.model, data, q);
            sink += chain.relativeTcpPose(data).translation().x();
        }
        const double sec = bench::nsSince(start) * 1e-9;
        volatile double keep = sink;
        (void)keep;
        best = std::max(best, double(samples) / sec);
    }
    return best;
}

/// The pose -> cell route before the fast path (kept here as the same-run baseline): Hopf
/// coordinates through the quaternion with libm's atan2/asin and fmod, and Simox's index rule
/// with a division per dimension.
bool referencePoseToCell(const Pose& pose, const ws::WorkspaceGridSpec& spec, ws::Voxel& v)
{
    auto wrap = [](double a)
    {
        a = std::fmod(a, 2.0 * M_PI);
        if (a < 0)
            a += 2.0 * M_PI;
        return a >= 2.0 * M_PI ? 0.0 : a;
    };
    Eigen::Quaterniond q(pose.linear());
    q.normalize();
    if (q.w() < 0)
        q.coeffs() = -q.coeffs();
    const double psi = std::atan2(q.z(), q.w()), phi = std::atan2(q.y(), q.x());
    const double s = std::min(1.0, std::sqrt(q.x() * q.x() + q.y() * q.y()));
    const ws::Vector6f x{float(pose.translation().x()), float(pose.translation().y()), float(pose.translation().z()),
                         float(wrap(phi - psi)), float(wrap(psi + phi)), float(std::asin(s))};
    for (std::size_t k = 0; k < 6; ++k)
    {
        const float p = (x[k] - spec.minBounds[k]) / (spec.maxBounds[k] - spec.minBounds[k]) * float(spec.numVoxels[k]);
        if (!std::isfinite(p))
            return false;
        int i = static_cast<int>(p);
        if (i == -1 && p > -1.5f)
            i = 0;
        else if (i == spec.numVoxels[k] && p < float(spec.numVoxels[k]) + 0.5f)
            i = spec.numVoxels[k] - 1;
        if (i < 0 || i >= spec.numVoxels[k])
            return false;
        v[k] = i;
    }
    return true;
}

/// poses_per_s that `mpirun -n ranks simox reach build ... --json` reports (0 when it fails).
double mpiRate(const RobotCase& c, int ranks, std::uint64_t samples)
{
#if defined(SIMOX_MPIEXEC) && defined(SIMOX_TOOL)
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("bench-ws-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ostringstream cmd;
    cmd << SIMOX_MPIEXEC << " --allow-run-as-root --oversubscribe -n " << ranks << " " << SIMOX_TOOL << " reach build "
        << c.file << " --rns " << c.set << " --base " << c.base << " --step-mm 100 --step-rad 0.5 --samples " << samples
        << " --threads 1 --seed 3 --json -o " << (dir / "m.bin").string() << " > " << (dir / "out.json").string()
        << " 2> " << (dir / "err.txt").string();
    double rate = 0;
    if (std::system(cmd.str().c_str()) == 0)
    {
        std::ifstream in(dir / "out.json");
        rate = nlohmann::json::parse(in).at("poses_per_s").get<double>();
    }
    std::filesystem::remove_all(dir);
    return rate;
#else
    (void)c;
    (void)ranks;
    (void)samples;
    return 0;
#endif
}

} // namespace

int main(int argc, char** argv)
{
    bool json = false;
    std::uint64_t samples = 2000000;
    for (int i = 1; i < argc; ++i)
    {
        if (std::strcmp(argv[i], "--json") == 0)
            json = true;
        else if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc)
            samples = std::stoull(argv[++i]);
        else
        {
            std::cerr << "usage: bench_workspace [--json] [--samples N]\n";
            return 2;
        }
    }
    const std::string shared = SIMOX_SHARED_DIR;
    const std::vector<RobotCase> cases = {
        {"panda", shared + "/bench/robots/panda.xml", "Arm", "panda_link0",
         {"panda_link0", "panda_joint1", "panda_joint2"}, {"panda_joint5", "panda_joint6", "panda_joint7", "panda_hand_box"}},
        {"armar3_torso_right_arm", shared + "/data/simox/robots/ArmarIII/ArmarIII.xml", "TorsoRightArm", "Platform",
         {}, {}}};
    std::vector<Row> rows;
    double queryNs = 0, poseToCellNs = 0, referenceNs = 0;
    std::uint64_t cellDisagreements = 0;
    nlohmann::json fkOnly = nlohmann::json::object();
    nlohmann::json notes = nlohmann::json::array();
    for (const RobotCase& c : cases)
    {
        if (!std::filesystem::exists(c.file))
        {
            notes.push_back("skipped " + c.name + ": missing " + c.file);
            continue;
        }
        io::LoadOptions options;
        options.robotDescription = c.staticNodes.empty() ? io::RobotDescription::Structure : io::RobotDescription::Full;
        const auto model = io::loadRobotModel(c.file, options);
        ws::WorkspaceChain chain = ws::WorkspaceChain::make(model, c.set, "", c.base);
        const ws::WorkspaceGridSpec spec = gridOf(chain);
        fkOnly[c.name] = fkOnlyRate(chain, samples);
        for (int threads : {1, 2})
        {
            Row r{c.name, threads, 1, false, 0, samples, 0};
            r.posesPerS = fillRate(chain, spec, threads, false, samples, r.rejected);
            rows.push_back(r);
        }
        if (!c.staticNodes.empty())
        {
            collision::CollisionWorldBuilder builder(std::make_shared<collision::PqpBackend>());
            builder.setRobot(model);
            const auto world = builder.build();
            std::vector<model::NodeIndex> st, dy;
            for (const auto& n : c.staticNodes)
                st.push_back(model->findNode(n));
            for (const auto& n : c.dynamicNodes)
                dy.push_back(model->findNode(n));
            chain.setCollisionCheck(world, st, dy, "base", "forearm");
            for (int threads : {1, 2})
            {
                Row r{c.name, threads, 1, true, 0, samples / 10, 0};
                r.posesPerS = fillRate(chain, spec, threads, true, samples / 10, r.rejected);
                rows.push_back(r);
            }
        }
        else
            notes.push_back(c.name + ": no collision rows (its meshes need the coin mesh loader; structure only)");
        for (int ranks : {1, 2})
        {
            const double rate = mpiRate(c, ranks, samples);
            if (rate > 0)
                rows.push_back({c.name, 1, ranks, false, rate, samples, 0});
        }
        if (c.name == "panda")
        {
            // isReachable on a filled map, poses of random configurations.
            ws::WorkspaceMap map(spec);
            ws::FillRequest r;
            r.samples = samples;
            r.threads = 2;
            ws::fillReachability(chain, map, r);
            std::mt19937_64 random(5);
            model::RobotData data(*model);
            std::vector<Pose> poses;
            Eigen::VectorXd q(chain.group.size());
            for (int i = 0; i < 4096; ++i)
            {
                for (Eigen::Index j = 0; j < q.size(); ++j)
                    q[j] = chain.group.lo[j] + (chain.group.hi[j] - chain.group.lo[j]) * double(random() >> 11) * 0x1.0p-53;
                chain.group.setValues(*model, data, q);
                poses.push_back(chain.relativeTcpPose(data));
            }
            std::vector<double> perQuery;
            volatile int sink = 0;
            for (int rep = 0; rep < 200; ++rep)
            {
                const auto start = bench::Clock::now();
                int hits = 0;
                for (const Pose& p : poses)
                    hits += map.isReachable(p);
                perQuery.push_back(bench::nsSince(start) / double(poses.size()));
                sink = sink + hits;
            }
            queryNs = bench::median(perQuery);
            // The query's pose -> cell part alone (Hopf coordinates and the index rule).
            const ws::VoxelIndexer indexer(spec);
            std::vector<double> perCell;
            for (int rep = 0; rep < 200; ++rep)
            {
                const auto start = bench::Clock::now();
                int inside = 0;
                for (const Pose& p : poses)
                {
                    ws::Voxel v;
                    inside += indexer.voxelOf(ws::poseToVector(p, spec.orientation), v) ? v[5] + 1 : 0;
                }
                perCell.push_back(bench::nsSince(start) / double(poses.size()));
                sink = sink + inside;
            }
            poseToCellNs = bench::median(perCell);
            std::vector<double> perReference;
            for (int rep = 0; rep < 200; ++rep)
            {
                const auto start = bench::Clock::now();
                int inside = 0;
                for (const Pose& p : poses)
                {
                    ws::Voxel v;
                    inside += referencePoseToCell(p, spec, v) ? v[5] + 1 : 0;
                }
                perReference.push_back(bench::nsSince(start) / double(poses.size()));
                sink = sink + inside;
            }
            referenceNs = bench::median(perReference);
            for (const Pose& p : poses)
            {
                ws::Voxel a{}, b{};
                const bool ia = indexer.voxelOf(ws::poseToVector(p, spec.orientation), a);
                const bool ib = referencePoseToCell(p, spec, b);
                cellDisagreements += (ia != ib || (ia && a != b)) ? 1 : 0;
            }
        }
    }
    const double hw = std::thread::hardware_concurrency();
    if (json)
    {
        nlohmann::json out;
        out["rows"] = nlohmann::json::array();
        for (const Row& r : rows)
            out["rows"].push_back({{"robot", r.robot},
                                   {"threads", r.threads},
                                   {"ranks", r.ranks},
                                   {"collision", r.collision},
                                   {"poses_per_s", r.posesPerS},
                                   {"samples", r.samples},
                                   {"rejected_samples", r.rejected}});
        out["query_ns_median"] = queryNs;
        out["pose_to_cell_ns_median"] = poseToCellNs;
        out["pose_to_cell_reference_ns_median"] = referenceNs;
        out["pose_to_cell_disagreements"] = cellDisagreements;
        out["fk_only_poses_per_s"] = fkOnly;
        out["grid"] = "100 mm / 0.5 rad, translation bounds from 2000 samples widened by 20 %, Hopf ranges";
        out["hardware_threads"] = hw;
        out["notes"] = notes;
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    std::cout << std::left << std::setw(26) << "robot" << std::right << std::setw(8) << "threads" << std::setw(7)
              << "ranks" << std::setw(11) << "collision" << std::setw(16) << "poses/s" << '\n';
    for (const Row& r : rows)
        std::cout << std::left << std::setw(26) << r.robot << std::right << std::setw(8) << r.threads << std::setw(7)
                  << r.ranks << std::setw(11) << (r.collision ? "yes" : "no") << std::setw(16) << std::fixed
                  << std::setprecision(0) << r.posesPerS << '\n';
    std::cout << "isReachable median: " << std::setprecision(1) << queryNs << " ns (pose -> cell " << poseToCellNs
              << " ns; the route before, same run: " << referenceNs << " ns; cells differing: " << cellDisagreements
              << " of 4096)\n";
    for (const auto& [robot, rate] : fkOnly.items())
        std::cout << "FK alone, 1 thread, " << robot << ": " << std::setprecision(0) << rate.get<double>()
                  << " poses/s\n";
    for (const auto& n : notes)
        std::cout << "note: " << n.get<std::string>() << '\n';
    return 0;
}
