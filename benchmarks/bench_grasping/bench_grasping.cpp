// bench_grasping [--json] [--samples N] [--grasps N] [--threads N] [--backend NAME]
//
// ArmarIII's left hand ("Hand L", Power Preshape, ArmarIII-LeftHand.xml) on the shared wok, rice
// box and water bottle (../shared/data/simox/objects):
//   object_wrench_space_ms  the object wrench space (300 faces x 8 cones, qhull), once per object
//   close_actors_us         closing the hand from an approach pose until it touches the object
//   quality_us              the wrench-space quality of the contacts (the OWS already made)
//   evaluation_us           one grasp evaluation: closeActors + static-part contacts + quality
//   planned_grasps_per_s    GraspPlanner::plan for N force-closure grasps on T threads
// Each sample starts at a fresh random approach (not timed). Prints a table, or with --json one
// object with the medians over all objects and a row per object.

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/grasping/close_actors.hpp>
#include <simox/grasping/grasp_planner.hpp>
#include <simox/grasping/wrench_space_measures.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include "bench_timing.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

namespace
{

using namespace simox;
using simox::bench::Clock;
using simox::bench::median;
using simox::bench::nsSince;

struct Row
{
    std::string object;
    std::size_t faces = 0;
    double owsMs = 0.0;
    std::vector<double> closeUs, qualityUs, evaluationUs;
    /// The quality of the force-closure samples alone (a hull each; the others are mostly
    /// refused by separateOrigin in microseconds).
    std::vector<double> qualityClosureUs;
    std::vector<double> queries;
    std::size_t planned = 0;
    double planSeconds = 0.0;
    std::size_t attempts = 0;
};

} // namespace

int main(int argc, char** argv)
{
    bool json = false;
    std::size_t samples = 200, grasps = 20;
    unsigned threads = 2;
    std::string backendName = "pqp";
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg == "--json")
            json = true;
        else if (arg == "--samples" && i + 1 < argc)
            samples = std::stoul(argv[++i]);
        else if (arg == "--grasps" && i + 1 < argc)
            grasps = std::stoul(argv[++i]);
        else if (arg == "--threads" && i + 1 < argc)
            threads = static_cast<unsigned>(std::stoul(argv[++i]));
        else if (arg == "--backend" && i + 1 < argc)
            backendName = argv[++i];
        else
        {
            std::cerr << "usage: bench_grasping [--json] [--samples N] [--grasps N] [--threads N] "
                         "[--backend NAME]\n";
            return 2;
        }
    }
    const std::filesystem::path shared = std::filesystem::path(SIMOX_SHARED_DIR) / "data/simox";
    const std::filesystem::path handFile = shared / "robots/ArmarIII/ArmarIII-LeftHand.xml";
    if (!std::filesystem::exists(handFile))
    {
        std::cerr << "bench_grasping: missing " << handFile << " (../shared is not present)\n";
        return 2;
    }
    plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    const std::shared_ptr<const collision::CollisionBackend> backend =
        registry.create<collision::CollisionBackend>(backendName);
    const VirtualRobot::RobotPtr robot =
        VirtualRobot::RobotIO::loadRobot(handFile.string(), VirtualRobot::RobotIO::eCollisionModel);

    std::vector<Row> rows;
    for (const char* name : {"wok", "riceBox", "WaterBottle"})
    {
        Row row;
        row.object = name;
        const VirtualRobot::ManipulationObjectPtr object = VirtualRobot::ObjectIO::loadManipulationObject(
            (shared / "objects" / (std::string(name) + ".xml")).string());
        const auto mesh = object->getCollisionModel()->getTriMeshModel();
        row.faces = mesh->triangles.size();
        const auto graspObject = std::make_shared<const grasping::GraspObject>(mesh, name);
        const auto quality = std::make_shared<const grasping::WrenchSpaceQuality>();
        const Clock::time_point owsStart = Clock::now();
        graspObject->preparation(*quality);
        row.owsMs = nsSince(owsStart) / 1e6;

        const auto hand = std::make_shared<const grasping::HandWorld>(
            robot->modelPtr(), "Hand L", backend,
            std::vector<grasping::HandTarget>{{name, mesh, Pose::Identity()}});
        grasping::SurfaceNormalApproachSettings approachSettings;
        approachSettings.preshape = "Power Preshape";
        const grasping::GraspPlanner planner(grasping::SurfaceNormalApproach(hand, approachSettings),
                                             graspObject, quality);
        std::mt19937_64 random(1);
        collision::WorldScratch scratch;
        for (std::size_t s = 0; s < samples; ++s)
        {
            model::RobotData data = robot->data();
            const grasping::Approach approach = planner.approach().sample(data, random, scratch);
            if (!approach.found)
                continue;
            const model::RobotData open = data;
            // closeActors alone.
            Clock::time_point t = Clock::now();
            grasping::CloseActorsResult closed = grasping::closeActors(*hand, data, 0.02, scratch);
            row.closeUs.push_back(nsSince(t) / 1e3);
            row.queries.push_back(static_cast<double>(closed.collisionQueries));
            // The quality of those contacts.
            grasping::addStaticPartContacts(*hand, data, 0, -approach.normal, closed.contacts);
            grasping::GraspQualityInput input;
            input.contacts = grasping::toGraspContacts(closed.contacts, Pose::Identity());
            input.object = graspObject.get();
            t = Clock::now();
            const grasping::GraspQualityResult rated = quality->evaluate(input);
            row.qualityUs.push_back(nsSince(t) / 1e3);
            if (rated.forceClosure)
                row.qualityClosureUs.push_back(row.qualityUs.back());
            // The whole evaluation from the same open pose.
            data = open;
            t = Clock::now();
            planner.rateClosed(data, -approach.normal, scratch);
            row.evaluationUs.push_back(nsSince(t) / 1e3);
        }
        grasping::GraspPlanRequest request;
        request.grasps = grasps;
        request.seed = 1;
        request.threads = threads;
        const grasping::GraspPlanResult plan = planner.plan(request, robot->data());
        row.planned = plan.grasps.size();
        row.planSeconds = plan.stats.wallMs / 1e3;
        row.attempts = plan.stats.generated;
        rows.push_back(std::move(row));
    }

    std::vector<double> closeUs, qualityUs, evaluationUs, qualityClosureUs, queries;
    double owsMs = 0.0, planSeconds = 0.0;
    std::size_t planned = 0;
    for (const Row& r : rows)
    {
        closeUs.insert(closeUs.end(), r.closeUs.begin(), r.closeUs.end());
        qualityUs.insert(qualityUs.end(), r.qualityUs.begin(), r.qualityUs.end());
        evaluationUs.insert(evaluationUs.end(), r.evaluationUs.begin(), r.evaluationUs.end());
        qualityClosureUs.insert(qualityClosureUs.end(), r.qualityClosureUs.begin(),
                                r.qualityClosureUs.end());
        queries.insert(queries.end(), r.queries.begin(), r.queries.end());
        owsMs = std::max(owsMs, r.owsMs);
        planSeconds += r.planSeconds;
        planned += r.planned;
    }
    const double perSecond = planSeconds > 0.0 ? planned / planSeconds : 0.0;
    if (json)
    {
        std::printf("{\n  \"backend\": \"%s\", \"threads\": %u,\n  \"evaluation_us_median\": %.1f,\n"
                    "  \"close_actors_us_median\": %.1f,\n  \"quality_us_median\": %.1f,\n"
                    "  \"object_wrench_space_ms\": %.1f,\n  \"planned_grasps_per_s\": %.2f,\n"
                    "  \"quality_force_closure_us_median\": %.1f,\n"
                    "  \"force_closure_samples\": %zu, \"samples\": %zu,\n"
                    "  \"close_actors_queries_median\": %.0f,\n"
                    "  \"objects\": [\n",
                    backendName.c_str(), threads, median(evaluationUs), median(closeUs),
                    median(qualityUs), owsMs, perSecond, median(qualityClosureUs),
                    qualityClosureUs.size(), evaluationUs.size(), median(queries));
        for (std::size_t i = 0; i < rows.size(); ++i)
        {
            const Row& r = rows[i];
            std::printf("    {\"object\": \"%s\", \"faces\": %zu, \"object_wrench_space_ms\": %.1f, "
                        "\"evaluation_us_median\": %.1f, \"close_actors_us_median\": %.1f, "
                        "\"quality_us_median\": %.1f, \"quality_force_closure_us_median\": %.1f, "
                        "\"close_actors_queries_median\": %.0f, "
                        "\"samples\": %zu, \"force_closure_samples\": %zu, \"planned\": %zu, "
                        "\"attempts\": %zu, \"planned_grasps_per_s\": %.2f}%s\n",
                        r.object.c_str(), r.faces, r.owsMs, median(r.evaluationUs),
                        median(r.closeUs), median(r.qualityUs), median(r.qualityClosureUs),
                        median(r.queries), r.evaluationUs.size(), r.qualityClosureUs.size(), r.planned,
                        r.attempts, r.planSeconds > 0 ? r.planned / r.planSeconds : 0.0,
                        i + 1 < rows.size() ? "," : "");
        }
        std::printf("  ]\n}\n");
        return 0;
    }
    std::printf("%-12s %6s %9s %10s %10s %8s %10s %9s %8s %9s %8s\n", "object", "faces",
                "OWS ms", "eval us", "close us", "queries", "quality us", "FC us", "FC/all",
                "attempts", "grasp/s");
    for (const Row& r : rows)
        std::printf("%-12s %6zu %9.1f %10.1f %10.1f %8.0f %10.1f %9.1f %4zu/%-3zu %9zu %8.2f\n",
                    r.object.c_str(), r.faces, r.owsMs, median(r.evaluationUs), median(r.closeUs),
                    median(r.queries), median(r.qualityUs), median(r.qualityClosureUs),
                    r.qualityClosureUs.size(), r.evaluationUs.size(), r.attempts,
                    r.planSeconds > 0 ? r.planned / r.planSeconds : 0.0);
    std::printf("%-12s %6s %9.1f %10.1f %10.1f %8.0f %10.1f %9.1f %4zu/%-3zu %9s %8.2f  (%s, %u "
                "threads, %zu planned)\n",
                "all", "", owsMs, median(evaluationUs), median(closeUs), median(queries),
                median(qualityUs), median(qualityClosureUs), qualityClosureUs.size(),
                evaluationUs.size(), "", perSecond, backendName.c_str(), threads, planned);
    return 0;
}
