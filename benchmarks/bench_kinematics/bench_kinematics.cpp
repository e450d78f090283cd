// bench_kinematics --robot FILE.xml --rns NAME --queries DIR [--json] [--limit N] [--kdl-limit N]
//                  [--ik LIST] [--no-kdl-ik] [--armar FILE] [--armar-ik N]
// FK, Jacobian and IK on the shared bench robots (../shared/bench), side by side with KDL built
// from the robot's JSON chain (FILE.json beside FILE.xml; metres inside KDL). Success: position
// error < 0.1 mm, orientation error < 1e-3 rad, within the limits, checked by FK.
#include <VirtualRobot/IK/GenericIKSolver.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/ik/jacobian_ik_solver.hpp>
#include <simox/ik/make_ik_problem.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/model/kinematics.hpp>
#ifdef SIMOX_HAVE_IK_LM
#include <simox/plugins/ik_lm/lm_ik_solver.hpp>
#endif
#ifdef SIMOX_HAVE_IK_ANALYTIC
#include <simox/plugins/ik_analytic/analytic_ik_solver.hpp>
#endif

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <nlohmann/json.hpp>

#include "bench_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>

#include <time.h>

namespace
{
using simox::bench::Clock;
using simox::bench::median;
using simox::bench::nsSince;
namespace kin = simox::kinematics;

std::vector<std::vector<double>> readCsv(const std::string& file)
{
    std::ifstream in(file);
    if (!in)
        throw std::runtime_error("cannot read " + file);
    std::string line;
    std::getline(in, line); // header
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line))
    {
        std::vector<double> row;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ','))
            row.push_back(std::stod(cell));
        if (!row.empty())
            rows.push_back(row);
    }
    return rows;
}

KDL::Frame kdlFrame(const nlohmann::json& origin)
{
    const auto& xyz = origin["xyz"];
    const auto& rpy = origin["rpy"];
    return KDL::Frame(KDL::Rotation::RPY(rpy[0], rpy[1], rpy[2]),
                      KDL::Vector(xyz[0].get<double>() / 1000.0, xyz[1].get<double>() / 1000.0,
                                  xyz[2].get<double>() / 1000.0));
}

// T = F_1 Rz(q_1) F_2 ... Rz(q_n) F_tool as KDL segments.
KDL::Chain kdlChain(const nlohmann::json& robot, KDL::JntArray& lo, KDL::JntArray& hi)
{
    KDL::Chain chain;
    const auto& joints = robot["joints"];
    chain.addSegment(KDL::Segment("base_offset", KDL::Joint(KDL::Joint::None), kdlFrame(joints[0]["origin"])));
    lo.resize(static_cast<unsigned>(joints.size()));
    hi.resize(static_cast<unsigned>(joints.size()));
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        const KDL::Frame tip = i + 1 < joints.size() ? kdlFrame(joints[i + 1]["origin"]) : kdlFrame(robot["tool"]["origin"]);
        chain.addSegment(KDL::Segment(joints[i]["child_link"].get<std::string>(),
                                      KDL::Joint(joints[i]["name"].get<std::string>(), KDL::Joint::RotZ), tip));
        lo(static_cast<unsigned>(i)) = joints[i]["limits"]["lo"];
        hi(static_cast<unsigned>(i)) = joints[i]["limits"]["hi"];
    }
    return chain;
}

// ns per call: chunks of `chunk` calls timed together, median over chunks.
template <class F> double nsPerCall(std::size_t count, F&& call, std::size_t chunk = 100)
{
    std::vector<double> perCall;
    for (std::size_t begin = 0; begin + chunk <= count; begin += chunk)
    {
        const auto t0 = Clock::now();
        for (std::size_t i = begin; i < begin + chunk; ++i)
            call(i);
        perCall.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / static_cast<double>(chunk));
    }
    return median(perCall);
}

double threadCpuMicroseconds()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

struct IkStats
{
    int solved = 0;
    int total = 0;
    std::vector<double> timesUs;
    std::vector<double> cpuUs; ///< CPU time of the thread (robust against preemption on a loaded machine)
    nlohmann::json toJson() const
    {
        const double mean = timesUs.empty() ? 0.0 : std::accumulate(timesUs.begin(), timesUs.end(), 0.0) / timesUs.size();
        return {{"success_rate", total ? static_cast<double>(solved) / total : 0.0},
                {"mean_us", mean},
                {"median_us", median(timesUs)},
                {"cpu_mean_us", cpuUs.empty() ? 0.0 : std::accumulate(cpuUs.begin(), cpuUs.end(), 0.0) / cpuUs.size()},
                {"cpu_median_us", median(cpuUs)},
                {"queries", total}};
    }
};

bool withinLimits(const Eigen::VectorXd& q, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi)
{
    for (Eigen::Index i = 0; i < q.size(); ++i)
    {
        double v = q[i];
        // Revolute angles may be shifted by 2 pi (the bench's rule).
        while (v < lo[i] - 1e-12 && v + 2 * M_PI <= hi[i] + 1e-12)
            v += 2 * M_PI;
        while (v > hi[i] + 1e-12 && v - 2 * M_PI >= lo[i] - 1e-12)
            v -= 2 * M_PI;
        if (v < lo[i] - 1e-12 || v > hi[i] + 1e-12)
            return false;
    }
    return true;
}

// GenericIKSolver (eSVDDamped) on ArmarIII TorsoRightArm as the original Simox was measured:
// targets = FK of random configurations, 1 mm / 0.01 rad, the attempt from the initial
// configuration plus up to 10 random restarts (maxLoops 11). Success verified by FK here again.
nlohmann::json armarGenericIk(const std::string& file, std::size_t count)
{
    VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(file, VirtualRobot::RobotIO::eStructure);
    VirtualRobot::RobotNodeSetPtr set = robot->getRobotNodeSet("TorsoRightArm");
    const kin::JointGroup group(robot->model(), set->getSpec().nodes);
    const simox::model::RobotData initial = robot->data();
    std::mt19937_64 random(7);
    std::vector<Eigen::Matrix4f> targets;
    for (std::size_t k = 0; k < count; ++k)
    {
        Eigen::VectorXd q(group.size());
        for (Eigen::Index j = 0; j < q.size(); ++j)
            q[j] = group.lo[j] + (group.hi[j] - group.lo[j]) * (static_cast<double>(random() >> 11) * 0x1.0p-53);
        group.setValues(robot->model(), robot->data(), q);
        targets.push_back(robot->data().globalPose(set->getSpec().tcp).matrix().cast<float>());
    }
    VirtualRobot::GenericIKSolver solver(set, VirtualRobot::JacobiProvider::eSVDDamped);
    solver.setMaximumError(1.0f, 0.01f);
    solver.setRandomSeed(11);
    IkStats stats;
    for (const Eigen::Matrix4f& target : targets)
    {
        robot->data() = initial;
        const double cpu0 = threadCpuMicroseconds();
        const auto t0 = Clock::now();
        const bool reported = solver.solve(target, VirtualRobot::IKSolver::All, 11);
        stats.timesUs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        stats.cpuUs.push_back(threadCpuMicroseconds() - cpu0);
        ++stats.total;
        simox::model::forwardKinematics(robot->model(), robot->data());
        const simox::Pose& tcp = robot->data().globalPose(set->getSpec().tcp);
        const Eigen::Matrix4d goal = target.cast<double>();
        if (reported && (tcp.translation() - goal.block<3, 1>(0, 3)).norm() < 1.0 &&
            kin::rotationAngle(tcp.linear(), goal.block<3, 3>(0, 0)) < 0.01)
            ++stats.solved;
    }
    return stats.toJson();
}

#ifdef SIMOX_HAVE_IK_LM
// The lm plugin with random restarts on the same ArmarIII targets as armarGenericIk (FK of random
// configurations of TorsoRightArm, 1 mm / 0.01 rad, from the initial configuration): the IK
// that IK-RRT's goal sampling needs on an arm without a closed form. Verified by FK here again.
nlohmann::json armarLmIk(const std::string& file, std::size_t count)
{
    const auto model = VirtualRobot::RobotIO::loadRobotModel(file);
    const simox::model::NodeSetSpec* set = model->findNodeSet("TorsoRightArm");
    const kin::JointGroup group(*model, set->nodes);
    const simox::model::RobotData initial(*model);
    std::mt19937_64 random(7); // the targets of armarGenericIk
    const simox::ik::LmIkSolver solver;
    IkStats stats;
    for (std::size_t k = 0; k < count; ++k)
    {
        Eigen::VectorXd q(group.size());
        for (Eigen::Index j = 0; j < q.size(); ++j)
            q[j] = group.lo[j] + (group.hi[j] - group.lo[j]) * (static_cast<double>(random() >> 11) * 0x1.0p-53);
        simox::model::RobotData at = initial;
        group.setValues(*model, at, q);
        const simox::Pose target = at.globalPose(set->tcp);
        simox::ik::IkProblem problem = simox::ik::makeIkProblem(*model, initial, *set, target);
        problem.positionTolerance = 1.0;
        problem.orientationTolerance = 0.01;
        problem.maxRestarts = 100;
        problem.maxIterations = 500 * 101;
        problem.timeBudgetUs = 5000.0;
        problem.randomSeed = k;
        const double cpu0 = threadCpuMicroseconds();
        const auto t0 = Clock::now();
        const simox::ik::IkResult r = solver.solve(problem);
        stats.timesUs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        stats.cpuUs.push_back(threadCpuMicroseconds() - cpu0);
        ++stats.total;
        if (!r.success)
            continue;
        simox::model::RobotData check = initial;
        check.enforceJointLimits = false;
        group.setValues(*model, check, r.q);
        const simox::Pose& tcp = check.globalPose(set->tcp);
        if ((tcp.translation() - target.translation()).norm() < 1.0 &&
            kin::rotationAngle(tcp.linear(), target.linear()) < 0.01 && withinLimits(r.q, group.lo, group.hi))
            ++stats.solved;
    }
    return stats.toJson();
}
#endif

// The facade GenericIKSolver (eSVDDamped, step 0.3, <= 500 steps) under the bench's rule: one attempt
// from the given seed, 0.1 mm / 1e-3 rad, success verified by FK here again.
nlohmann::json facadeGenericIk(const std::shared_ptr<const simox::model::RobotModel>& model, const std::string& rns,
                               const std::vector<std::vector<double>>& queries)
{
    VirtualRobot::RobotPtr robot = VirtualRobot::Robot::create(model);
    VirtualRobot::RobotNodeSetPtr set = robot->getRobotNodeSet(rns);
    const kin::JointGroup group(robot->model(), set->getSpec().nodes);
    VirtualRobot::GenericIKSolver solver(set, VirtualRobot::JacobiProvider::eSVDDamped);
    solver.setMaximumError(0.1f, 1e-3f);
    solver.setupJacobian(0.3f, 500);
    IkStats stats;
    for (const auto& row : queries)
    {
        const Eigen::Index n = group.size();
        group.setValues(robot->model(), robot->data(), Eigen::Map<const Eigen::VectorXd>(row.data() + 7, n));
        const simox::Pose goal = simox::math::translation(Eigen::Vector3d(row[0], row[1], row[2])) *
                                 simox::math::rotation(Eigen::Quaterniond(row[3], row[4], row[5], row[6]).toRotationMatrix());
        const double cpu0 = threadCpuMicroseconds();
        const auto t0 = Clock::now();
        const bool reported = solver.solve(goal.matrix().cast<float>(), VirtualRobot::IKSolver::All, 1);
        stats.timesUs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        stats.cpuUs.push_back(threadCpuMicroseconds() - cpu0);
        ++stats.total;
        simox::model::forwardKinematics(robot->model(), robot->data());
        const simox::Pose& tcp = robot->data().globalPose(set->getSpec().tcp);
        if (reported && (tcp.translation() - goal.translation()).norm() < 0.1 &&
            kin::rotationAngle(tcp.linear(), goal.linear()) < 1e-3)
            ++stats.solved;
    }
    return stats.toJson();
}

// The human-readable form of the results: one row per measurement, ours beside KDL's.
void printTable(const nlohmann::json& out)
{
    auto number = [](const nlohmann::json& j, const char* key) {
        return j.contains(key) && j[key].is_number() ? j[key].get<double>() : -1.0;
    };
    std::printf("%s, node set %s\n", out["robot"].get<std::string>().c_str(), out["rns"].get<std::string>().c_str());
    std::printf("%-28s %12s %12s %8s\n", "", "simox", "KDL", "ratio");
    for (const char* key : {"fk_ns_median", "jacobian_ns_median"})
    {
        const double ours = number(out, key), kdl = out.contains("kdl") ? number(out["kdl"], key) : -1.0;
        std::printf("%-28s %9.0f ns %9.0f ns %8.2f\n", key, ours, kdl, kdl > 0 ? ours / kdl : 0.0);
    }
    std::printf("\n%-28s %10s %10s %10s %10s\n", "IK solver", "success", "mean us", "median us", "cpu mean");
    auto ikRow = [&](const std::string& name, const nlohmann::json& s) {
        std::printf("%-28s %9.2f%% %10.1f %10.1f %10.1f\n", name.c_str(), 100.0 * number(s, "success_rate"),
                    number(s, "mean_us"), number(s, "median_us"), number(s, "cpu_mean_us"));
    };
    if (out.contains("ik"))
        for (const auto& [name, s] : out["ik"].items())
            ikRow(name, s);
    if (out.contains("kdl") && out["kdl"].contains("ik"))
        for (const auto& [name, s] : out["kdl"]["ik"].items())
            ikRow("kdl " + name, s);
    for (const char* key : {"armar_generic_ik", "armar_lm_restarts"})
        if (out.contains(key))
            ikRow(key, out[key]);
}

} // namespace

int main(int argc, char** argv)
{
    std::string robotFile, rns = "Arm", queries, armarFile;
    bool json = false, kdlIk = true;
    std::size_t limit = 0, kdlLimit = 0, armarIkQueries = 0;
    std::string ikSolvers = "jacobian,jacobian_restarts,lm,lm_restarts,analytic";
    for (int i = 1; i < argc; ++i)
    {
        const std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc)
                throw std::runtime_error(a + " needs a value");
            return argv[++i];
        };
        if (a == "--robot")
            robotFile = next();
        else if (a == "--rns")
            rns = next();
        else if (a == "--queries")
            queries = next();
        else if (a == "--json")
            json = true;
        else if (a == "--limit")
            limit = std::stoul(next());
        else if (a == "--kdl-limit")
            kdlLimit = std::stoul(next());
        else if (a == "--armar")
            armarFile = next();
        else if (a == "--ik")
            ikSolvers = "," + next() + ",";
        else if (a == "--no-kdl-ik")
            kdlIk = false;
        else if (a == "--armar-ik")
            armarIkQueries = std::stoul(next());
        else
        {
            std::cerr << "unknown option " << a << "\n";
            return 2;
        }
    }
    if (robotFile.empty() || queries.empty())
    {
        std::cerr << "usage: bench_kinematics --robot FILE.xml --rns NAME --queries DIR [--json] [--limit N] "
                     "[--kdl-limit N] [--ik jacobian,jacobian_restarts,lm,lm_restarts,generic_ik_facade] [--no-kdl-ik] "
                     "[--armar ArmarIII.xml] [--armar-ik N]\n";
        return 2;
    }
    const std::string stem = std::filesystem::path(robotFile).stem().string();
    VirtualRobot::RobotIO::LoadOptions loadOptions;
    loadOptions.description = VirtualRobot::RobotIO::eStructure;
    loadOptions.warnings = [](const simox::Warning&) {};
    const auto model = VirtualRobot::RobotIO::loadRobotModel(robotFile, loadOptions);
    const simox::model::NodeSetSpec* set = model->findNodeSet(rns);
    if (!set)
        throw std::runtime_error("no node set " + rns);
    const kin::JointGroup group(*model, set->nodes);
    simox::model::RobotData data(*model);
    data.enforceJointLimits = false;

    const auto qs = readCsv(queries + "/q_" + stem + ".csv");
    auto iks = readCsv(queries + "/ik_" + stem + ".csv");
    if (limit > 0 && iks.size() > limit)
        iks.resize(limit);
    const Eigen::Index n = group.size();
    std::vector<Eigen::VectorXd> configurations;
    for (const auto& row : qs)
        configurations.push_back(Eigen::Map<const Eigen::VectorXd>(row.data(), n));

    nlohmann::json out;
    out["robot"] = robotFile;
    out["rns"] = rns;
    volatile double sink = 0.0;
    out["fk_ns_median"] = nsPerCall(configurations.size(), [&](std::size_t i) {
        group.setValues(*model, data, configurations[i]);
        sink = sink + data.globalPose(set->tcp).translation().x();
    });
    Eigen::MatrixXd J(6, n);
    out["jacobian_ns_median"] = nsPerCall(configurations.size(), [&](std::size_t i) {
        group.setValues(*model, data, configurations[i]); // from q, as KDL's JntToJac
        kin::computeJacobian(*model, data, group, set->tcp, J);
        sink = sink + J(0, 0);
    });
    out["jacobian_only_ns_median"] = nsPerCall(configurations.size(), [&](std::size_t i) {
        kin::computeJacobian(*model, data, group, set->tcp, J);
        sink = sink + J(0, static_cast<Eigen::Index>(i % static_cast<std::size_t>(n)));
    });

    // IK through the plugin interface.
    auto makeProblem = [&](const std::vector<double>& row, const simox::model::RobotData& start)
    {
        simox::ik::IkProblem p = simox::ik::makeIkProblem(
            *model, start, *set,
            simox::math::translation(Eigen::Vector3d(row[0], row[1], row[2])) *
                simox::math::rotation(
                    Eigen::Quaterniond(row[3], row[4], row[5], row[6]).toRotationMatrix()));
        p.seed = Eigen::Map<const Eigen::VectorXd>(row.data() + 7, n);
        p.positionTolerance = 0.1;
        p.orientationTolerance = 1e-3;
        p.maxIterations = 500;
        return p;
    };
    const simox::model::RobotData start(*model);
    auto runSolver = [&](const simox::ik::IkSolverPlugin& solver, int restarts, double budgetUs) {
        IkStats stats;
        for (std::size_t k = 0; k < iks.size(); ++k)
        {
            simox::ik::IkProblem p = makeProblem(iks[k], start);
            p.maxRestarts = restarts;
            p.timeBudgetUs = budgetUs;
            p.randomSeed = k;
            if (restarts > 0)
                p.maxIterations = 500 * (restarts + 1);
            const double cpu0 = threadCpuMicroseconds();
            const auto t0 = Clock::now();
            const simox::ik::IkResult r = solver.solve(p);
            stats.timesUs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
            stats.cpuUs.push_back(threadCpuMicroseconds() - cpu0);
            ++stats.total;
            if (!r.success)
                continue;
            // Independent FK check of the reported solution.
            simox::model::RobotData check = start;
            check.enforceJointLimits = false;
            group.setValues(*model, check, r.q);
            simox::model::forwardKinematics(*model, check);
            const simox::Pose& tcp = check.globalPose(set->tcp);
            if ((tcp.translation() - p.target.translation()).norm() < 0.1 &&
                kin::rotationAngle(tcp.linear(), p.target.linear()) < 1e-3 && withinLimits(r.q, group.lo, group.hi))
                ++stats.solved;
        }
        return stats;
    };
    ikSolvers = "," + ikSolvers + ",";
    const auto wanted = [&](const std::string& name) { return ikSolvers.find("," + name + ",") != std::string::npos; };
    const simox::ik::JacobianIkSolver jacobianSolver;
    if (wanted("jacobian"))
        out["ik"]["jacobian"] = runSolver(jacobianSolver, 0, 0.0).toJson();
    if (wanted("generic_ik_facade"))
        out["ik"]["generic_ik_facade"] = facadeGenericIk(model, rns, iks);
    if (wanted("jacobian_restarts"))
        out["ik"]["jacobian_restarts"] = runSolver(jacobianSolver, 50, 5000.0).toJson();
#ifdef SIMOX_HAVE_IK_LM
    const simox::ik::LmIkSolver lmSolver;
    if (wanted("lm"))
        out["ik"]["lm"] = runSolver(lmSolver, 0, 0.0).toJson();
    if (wanted("lm_restarts"))
        out["ik"]["lm_restarts"] = runSolver(lmSolver, 100, 5000.0).toJson();
#endif
#ifdef SIMOX_HAVE_IK_ANALYTIC
    const simox::ik::AnalyticIkSolver analyticSolver;
    if (wanted("analytic"))
        out["ik"]["analytic"] = runSolver(analyticSolver, 0, 0.0).toJson();
#endif
    out["ik_rules"] = "jacobian, lm, analytic: one attempt from the given seed, <= 500 iterations (the bench's rule); "
                      "*_restarts: random restarts allowed (<= 500 iterations per attempt, 5 ms budget; lm counts "
                      "the thread's CPU time). mean/median_us: wall clock; cpu_*: thread CPU time";

    // KDL from the JSON chain.
    std::ifstream jsonFile(std::filesystem::path(robotFile).replace_extension(".json"));
    const nlohmann::json robotJson = nlohmann::json::parse(jsonFile);
    KDL::JntArray lo, hi;
    const KDL::Chain chain = kdlChain(robotJson, lo, hi);
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jacSolver(chain);
    KDL::ChainIkSolverVel_pinv velSolver(chain);
    KDL::ChainIkSolverPos_NR_JL ikSolver(chain, lo, hi, fk, velSolver, 500, 1e-6);
    std::vector<KDL::JntArray> kdlQ;
    for (const auto& c : configurations)
    {
        KDL::JntArray q(static_cast<unsigned>(n));
        q.data = c;
        kdlQ.push_back(q);
    }
    KDL::Frame frame;
    KDL::Jacobian kdlJ(static_cast<unsigned>(n));
    out["kdl"]["fk_ns_median"] = nsPerCall(kdlQ.size(), [&](std::size_t i) {
        fk.JntToCart(kdlQ[i], frame);
        sink = sink + frame.p.x();
    });
    out["kdl"]["jacobian_ns_median"] = nsPerCall(kdlQ.size(), [&](std::size_t i) {
        jacSolver.JntToJac(kdlQ[i], kdlJ);
        sink = sink + kdlJ(0, 0);
    });
    IkStats kdlStats;
    const std::size_t kdlCount = kdlLimit > 0 ? std::min(kdlLimit, iks.size()) : iks.size();
    for (std::size_t k = 0; kdlIk && k < kdlCount; ++k)
    {
        const auto& row = iks[k];
        KDL::JntArray seed(static_cast<unsigned>(n)), result(static_cast<unsigned>(n));
        seed.data = Eigen::Map<const Eigen::VectorXd>(row.data() + 7, n);
        const KDL::Frame target(KDL::Rotation::Quaternion(row[4], row[5], row[6], row[3]),
                                KDL::Vector(row[0] / 1000.0, row[1] / 1000.0, row[2] / 1000.0));
        const double cpu0 = threadCpuMicroseconds();
        const auto t0 = Clock::now();
        ikSolver.CartToJnt(seed, target, result);
        kdlStats.timesUs.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
        kdlStats.cpuUs.push_back(threadCpuMicroseconds() - cpu0);
        ++kdlStats.total;
        KDL::Frame reached;
        fk.JntToCart(result, reached);
        const double posMm = (reached.p - target.p).Norm() * 1000.0;
        double x, y, z, w;
        (reached.M.Inverse() * target.M).GetQuaternion(x, y, z, w);
        const double angle = 2.0 * std::atan2(std::sqrt(x * x + y * y + z * z), std::abs(w));
        if (posMm < 0.1 && angle < 1e-3 && withinLimits(result.data, group.lo, group.hi))
            ++kdlStats.solved;
    }
    if (kdlIk)
        out["kdl"]["ik"]["nr_jl"] = kdlStats.toJson();

    if (!armarFile.empty())
    {
        const auto armar = VirtualRobot::RobotIO::loadRobotModel(armarFile, loadOptions);
        const simox::model::NodeSetSpec* arm = armar->findNodeSet("TorsoRightArm");
        if (arm)
        {
            const kin::JointGroup armGroup(*armar, arm->nodes);
            simox::model::RobotData armData(*armar);
            std::mt19937_64 random(5);
            std::vector<Eigen::VectorXd> armQ;
            for (int i = 0; i < 10000; ++i)
            {
                Eigen::VectorXd q(armGroup.size());
                for (Eigen::Index j = 0; j < q.size(); ++j)
                    q[j] = armGroup.lo[j] + (armGroup.hi[j] - armGroup.lo[j]) * (static_cast<double>(random() >> 11) * 0x1.0p-53);
                armQ.push_back(q);
            }
            out["chain_update"]["armar_torso_right_arm_ns_median"] = nsPerCall(armQ.size(), [&](std::size_t i) {
                armGroup.setValues(*armar, armData, armQ[i]);
                sink = sink + armData.globalPose(arm->tcp).translation().x();
            });
        }
        if (armarIkQueries > 0 && arm)
        {
            out["armar_generic_ik"] = armarGenericIk(armarFile, armarIkQueries);
#ifdef SIMOX_HAVE_IK_LM
            out["armar_lm_restarts"] = armarLmIk(armarFile, armarIkQueries);
#endif
        }
        std::vector<double> loadMs;
        for (int run = 0; run < 5; ++run)
        {
            const auto t0 = Clock::now();
            VirtualRobot::RobotPtr full = VirtualRobot::RobotIO::loadRobot(armarFile, VirtualRobot::RobotIO::eFull);
            loadMs.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
            sink = sink + static_cast<double>(full->getNumberOfRobotNodes());
        }
        out["chain_update"]["armar_full_load_ms_median"] = median(loadMs);
    }
    // The manual's facade: RobotNodeSet::setJointValues(7 floats) with the pose update.
    {
        VirtualRobot::RobotPtr robot = VirtualRobot::Robot::create(model);
        VirtualRobot::RobotNodeSetPtr facadeSet = robot->getRobotNodeSet(rns);
        std::vector<std::vector<float>> values;
        for (const auto& c : configurations)
            values.emplace_back(c.data(), c.data() + c.size());
        out["chain_update"]["facade_set_values_ns_median"] = nsPerCall(values.size(), [&](std::size_t i) {
            facadeSet->setJointValues(values[i]);
        });
    }

    if (json)
    {
        std::cout << out.dump(2) << '\n';
        return 0;
    }
    printTable(out);
    return 0;
}
