// simox grasp plan OBJECT.xml --eef ROBOT.xml:EEF ... -o OUT.xml: grasps planned with the engine's
// GraspPlanner and written into the object's file; simox grasp eval OBJECT.xml --eef ROBOT.xml:EEF:
// the quality and force closure of the grasps stored there, the hand closed again at each.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/core/atomic_file.hpp>
#include <simox/grasping/grasp_planner.hpp>
#include <simox/grasping/grasp_set_file.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp =
    R"(usage: simox grasp plan OBJECT.xml --eef ROBOT.xml:EEF [--preshape NAME] [--count N]
                  [--timeout S] [--quality NAME] [--seed N] [--threads N] [--set NAME]
                  [--data-path DIR] [--config FILE] [--json] -o OUT.xml
       simox grasp eval OBJECT.xml --eef ROBOT.xml:EEF [--set NAME] [--quality NAME] [--json]

plan: grasps of the end effector EEF of the robot in ROBOT.xml on the object (Simox's generic
grasp planner: surface-normal approaches, closing, the quality measure; force closure required),
written as a <GraspSet> (default name "simox grasp plan") into a copy of OBJECT.xml at OUT.xml
(OUT may be OBJECT itself; everything else in the file stays; relative file names in it resolve
from OUT's folder). --count grasps wanted (default 10), --timeout seconds (default 0: none; the
attempts stop at 1000 per grasp), --seed (default 0: a seed gives the same grasps), --threads
(default: every core), --quality a grasp-quality measure (default: the config's, wrench-space).
A progress bar goes to stderr. Exit status 0 when COUNT grasps were found, 1 when fewer (those
found are written), 2 for bad input.

eval: for each stored grasp of the robot's type and EEF (or of the set --set), the open hand is
put at the grasp and closed; prints its quality and force closure. Exit status 0, 2 for bad input.

--json prints {"grasps": [{"name", "quality", "force_closure", "pose" (the object in the TCP
frame, 16 numbers row by row, mm), "contacts": [{"point" (object frame, mm), "normal" (unit, out
of the object)}]}], "mu", "quality_measure", "stats" (plan) / "stored_quality" per grasp (eval)}.
)";

struct Options
{
    std::string subcommand;
    std::string object;
    std::string robotFile;
    std::string eef;
    std::string preshape;
    std::string quality;
    std::string setName = "simox grasp plan";
    bool setGiven = false;
    std::string output;
    std::size_t count = 10;
    double timeout = 0.0;
    std::uint64_t seed = 0;
    unsigned threads = 0;
};

double parseNumber(const std::string& text, const std::string& what)
{
    return parseNumberOption(what, text, NumberRange::nonNegative());
}

std::uint64_t parseCount(const std::string& text, const std::string& what)
{
    return static_cast<std::uint64_t>(parseIntegerOption<std::int64_t>(what, text, 0));
}

Options parse(std::vector<std::string> rest)
{
    Options o;
    if (rest.empty() || (rest[0] != "plan" && rest[0] != "eval"))
        throw UsageError("grasp: expected 'plan' or 'eval', got '" + (rest.empty() ? "" : rest[0]) + "'");
    o.subcommand = rest[0];
    for (std::size_t i = 1; i < rest.size(); ++i)
    {
        const std::string& a = rest[i];
        auto value = [&](const char* what) -> std::string
        {
            if (i + 1 >= rest.size())
                throw UsageError("grasp: " + a + " needs " + what);
            return rest[++i];
        };
        if (a == "--eef")
        {
            const std::string spec = value("ROBOT.xml:EEF");
            const std::size_t colon = spec.rfind(':');
            if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size())
                throw UsageError("grasp: expected --eef ROBOT.xml:EEF, got '" + spec + "'");
            o.robotFile = spec.substr(0, colon);
            o.eef = spec.substr(colon + 1);
        }
        else if (a == "--preshape")
            o.preshape = value("a preshape name");
        else if (a == "--count")
            o.count = parseCount(value("a number"), "--count");
        else if (a == "--timeout")
        {
            o.timeout = parseNumber(value("seconds"), "--timeout");
            if (o.timeout < 0)
                throw UsageError("grasp: expected --timeout >= 0 seconds, got " + rest[i]);
        }
        else if (a == "--quality")
            o.quality = value("a grasp-quality measure");
        else if (a == "--seed")
            o.seed = parseCount(value("a number"), "--seed");
        else if (a == "--threads")
            o.threads = parseIntegerOption<unsigned>("--threads", value("a number"), 0);
        else if (a == "--set")
        {
            o.setName = value("a grasp set name");
            o.setGiven = true;
        }
        else if (a == "-o" || a == "--output")
            o.output = value("a file");
        else if (a.rfind("-", 0) == 0)
            throw UsageError("grasp: unknown option '" + a + "'");
        else if (o.object.empty())
            o.object = a;
        else
            throw UsageError("grasp: unexpected argument '" + a + "'");
    }
    if (o.object.empty())
        throw UsageError("grasp: which object? (simox grasp " + o.subcommand + " OBJECT.xml ...)");
    if (o.eef.empty())
        throw UsageError("grasp: which hand? (--eef ROBOT.xml:EEF)");
    if (o.subcommand == "plan" && o.output.empty())
        throw UsageError("grasp plan: where to write the grasps? (-o OUT.xml)");
    if (o.subcommand == "eval" && !o.output.empty())
        throw UsageError("grasp eval: -o is for plan");
    return o;
}

nlohmann::json graspJson(const grasping::Grasp& g)
{
    nlohmann::json pose = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            pose.push_back(g.objectInTcp.matrix()(r, c));
    nlohmann::json contacts = nlohmann::json::array();
    for (const grasping::GraspContact& c : g.contacts)
        contacts.push_back({{"point", {c.position.x(), c.position.y(), c.position.z()}},
                            {"normal", {c.normal.x(), c.normal.y(), c.normal.z()}}});
    return {{"name", g.name}, {"quality", g.quality}, {"force_closure", g.forceClosure},
            {"pose", pose}, {"contacts", contacts}};
}

/// "[#####.....] 3/10 grasps, 42 attempts, 12.5 attempts/s" on one line of stderr.
void printProgress(const grasping::GraspPlannerStatistics& s, std::size_t wanted, bool last)
{
    constexpr int kWidth = 24;
    const int filled = wanted ? static_cast<int>(kWidth * std::min(s.valid, wanted) / wanted) : kWidth;
    const double rate = s.wallMs > 0 ? 1000.0 * s.generated / s.wallMs : 0.0;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] "
              << std::min(s.valid, wanted) << "/" << wanted << " grasps, " << s.generated
              << " attempts, " << std::fixed << std::setprecision(1) << rate << " attempts/s"
              << std::defaultfloat << (last ? "\n" : "") << std::flush;
}

struct Setup
{
    VirtualRobot::ManipulationObjectPtr object;
    VirtualRobot::RobotPtr robot;
    grasping::HandWorldPtr hand;
    grasping::GraspObjectPtr graspObject;
    std::shared_ptr<grasping::GraspQualityMeasure> quality;
};

Setup load(const Options& o, plugin::Config& config)
{
    Setup s;
    s.object = VirtualRobot::ObjectIO::loadManipulationObject(o.object);
    const VirtualRobot::CollisionModelPtr model = s.object->getCollisionModel();
    if (!model || !model->getTriMeshModel())
        throw UsageError("grasp: the object in " + o.object + " has no collision model");
    s.robot = VirtualRobot::RobotIO::loadRobot(o.robotFile, VirtualRobot::RobotIO::eCollisionModel);
    if (!o.quality.empty())
        config.mergeText("[grasp-quality]\nbackend = \"" + o.quality + "\"\n", "--quality");
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    if (!registry.contains("grasp-quality", config.backend("grasp-quality")))
    {
        std::string names;
        for (const std::string& n : registry.names("grasp-quality"))
            names += (names.empty() ? "" : ", ") + n;
        throw UsageError("grasp: expected a grasp-quality measure among " + names + ", got '" +
                         config.backend("grasp-quality") + "'");
    }
    s.quality = plugin::createSelected<grasping::GraspQualityMeasure>(registry, config);
    const VirtualRobot::CollisionCheckerPtr checker = VirtualRobot::CollisionChecker::fromConfig(config);
    s.hand = std::make_shared<const grasping::HandWorld>(
        s.robot->modelPtr(), o.eef, checker->getBackend(),
        std::vector<grasping::HandTarget>{{s.object->getName(), model->getTriMeshModel(),
                                           math::fromMatrix4f(s.object->getGlobalPose())}});
    s.graspObject = std::make_shared<const grasping::GraspObject>(model->getTriMeshModel(),
                                                                  s.object->getName());
    return s;
}

double muOf(const grasping::GraspQualityMeasure& measure)
{
    return measure.hasParam("mu") ? std::get<double>(measure.param("mu")) : 0.0;
}

int runPlan(const Options& o, const CommonOptions& common, plugin::Config& config)
{
    Setup s = load(o, config);
    grasping::SurfaceNormalApproachSettings approachSettings;
    approachSettings.preshape = o.preshape;
    const grasping::GraspPlanner planner(grasping::SurfaceNormalApproach(s.hand, approachSettings),
                                         s.graspObject, s.quality);
    grasping::GraspPlanRequest request;
    request.grasps = o.count;
    request.timeoutSeconds = o.timeout;
    request.seed = o.seed;
    request.threads = o.threads;
    auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    std::size_t lastValid = 0;
    request.progress = [&](const grasping::GraspPlannerStatistics& stats)
    {
        const auto now = std::chrono::steady_clock::now();
        if (stats.valid != lastValid || now - lastPrint > std::chrono::milliseconds(100))
        {
            printProgress(stats, o.count, false);
            lastPrint = now;
            lastValid = stats.valid;
        }
        return true;
    };
    const grasping::GraspPlanResult result = planner.plan(request, s.robot->data());
    printProgress(result.stats, o.count, true);

    // Copy the object's text to OUT (unless it is OUT), then put the set in atomically.
    std::ifstream in(o.object, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const io::GraspSetSpec set = grasping::toGraspSetSpec(o.setName, s.robot->getType(), o.eef, result.grasps);
    const std::string updated = grasping::withGraspSet(text.str(), set, o.object);
    writeFileAtomically(o.output, updated);

    const grasping::GraspPlannerStatistics& st = result.stats;
    if (common.json)
    {
        nlohmann::json grasps = nlohmann::json::array();
        for (const grasping::Grasp& g : result.grasps)
            grasps.push_back(graspJson(g));
        const nlohmann::json out = {
            {"grasps", grasps},
            {"mu", muOf(*s.quality)},
            {"quality_measure", s.quality->name()},
            {"output", o.output},
            {"stats",
             {{"generated", st.generated},
              {"valid", st.valid},
              {"rejected_no_approach", st.rejectedNoApproach},
              {"rejected_collision", st.rejectedCollision},
              {"rejected_contacts", st.rejectedContacts},
              {"rejected_force_closure", st.rejectedForceClosure},
              {"rejected_quality", st.rejectedQuality},
              {"wall_ms", st.wallMs},
              {"ms_per_attempt", st.msPerAttempt()},
              {"timed_out", st.timedOut}}}};
        std::cout << jsonText(out) << '\n';
    }
    else
    {
        std::cout << result.grasps.size() << " of " << o.count << " grasps written to " << o.output
                  << " (set '" << o.setName << "', " << s.quality->name() << "); " << st.generated
                  << " attempts: " << st.rejectedNoApproach + st.rejectedCollision
                  << " collision, " << st.rejectedContacts << " contacts, "
                  << st.rejectedForceClosure << " force closure, " << st.rejectedQuality
                  << " quality; " << st.wallMs << " ms\n";
        for (const grasping::Grasp& g : result.grasps)
            std::cout << "  " << g.name << ": quality " << g.quality << ", " << g.contacts.size()
                      << " contacts\n";
    }
    return result.grasps.size() == o.count ? 0 : 1;
}

int runEval(const Options& o, const CommonOptions& common, plugin::Config& config)
{
    Setup s = load(o, config);
    const std::vector<io::GraspSetSpec> sets = grasping::readGraspSets(o.object);
    const model::EndEffectorSpec& eef = s.hand->endEffector();
    nlohmann::json grasps = nlohmann::json::array();
    std::size_t matched = 0;
    bool allForceClosure = true;
    for (const io::GraspSetSpec& set : sets)
    {
        if (o.setGiven ? set.name != o.setName
                       : (set.robotType != s.robot->getType() || set.endEffector != o.eef))
            continue;
        ++matched;
        for (const io::GraspSpec& stored : set.grasps)
        {
            // Open as the grasp was planned (its preshape when the hand has it), put the TCP at
            // the grasp, close and rate.
            grasping::SurfaceNormalApproachSettings settings;
            for (const model::ConfigurationSpec& p : eef.preshapes)
                if (p.name == stored.preshape)
                    settings.preshape = stored.preshape;
            const grasping::GraspPlanner planner(grasping::SurfaceNormalApproach(s.hand, settings),
                                                 s.graspObject, s.quality);
            model::RobotData data = s.robot->data();
            planner.approach().openHand(data);
            const Pose objectPose = s.hand->target(0).pose;
            planner.approach().placeNode(data, eef.tcp, objectPose * stored.objectInTcp.inverse(Eigen::Isometry));
            collision::WorldScratch scratch;
            const bool penetrates = planner.approach().touchesObject(data, scratch);
            const Eigen::Vector3d towards = data.globalPose(planner.approach().gcp()).linear().col(2);
            grasping::GraspCandidate rated = planner.rateClosed(data, towards, scratch);
            rated.grasp.name = stored.name;
            rated.grasp.objectInTcp = stored.objectInTcp;
            allForceClosure = allForceClosure && rated.grasp.forceClosure;
            nlohmann::json j = graspJson(rated.grasp);
            j["stored_quality"] = stored.quality;
            j["set"] = set.name;
            j["open_hand_touches_object"] = penetrates;
            j["reason"] = rated.qualityReason;
            if (!common.json)
                std::cout << set.name << " / " << stored.name << ": quality " << rated.grasp.quality
                          << " (stored " << stored.quality << "), "
                          << (rated.grasp.forceClosure ? "force closure" : "no force closure")
                          << ", " << rated.grasp.contacts.size() << " contacts\n";
            grasps.push_back(j);
        }
    }
    if (matched == 0)
        throw UsageError("grasp eval: " + o.object + " has no grasp set " +
                         (o.setGiven ? "named '" + o.setName + "'"
                                     : "for robot type '" + s.robot->getType() + "' and end effector '" + o.eef + "'"));
    if (common.json)
        std::cout << jsonText(nlohmann::json{{"grasps", grasps},
                                    {"mu", muOf(*s.quality)},
                                    {"quality_measure", s.quality->name()},
                                    {"all_force_closure", allForceClosure}})
                  << '\n';
    return 0;
}

} // namespace

int runGrasp(int argc, char** argv)
{
    CommonOptions common = parseCommonOptions(argc, argv);
    if (common.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(common.rest);
    const Options o = parse(common.rest);
    plugin::Config config = loadToolConfig(common);
    return o.subcommand == "plan" ? runPlan(o, common, config) : runEval(o, common, config);
}

} // namespace simox::tool
