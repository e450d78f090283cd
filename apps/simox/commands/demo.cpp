// simox demo [--scene FILE]: the main job. Loads the demo scene (robot, table, objects, grasps)
// and prints its summary and the TCP pose at the scene's configurations and trajectory points.
// Later stages (planning, grasping, a picture) add to this command.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"
#include "option_values.hpp"
#include "scene_planning.hpp"

#include <GraspPlanning/ApproachMovementSurfaceNormal.h>
#include <GraspPlanning/GraspPlanner/GenericGraspPlanner.h>
#include <GraspPlanning/GraspQuality/GraspQualityMeasureWrenchSpace.h>
#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Visualization/SceneDrawing.h>
#include <simox/ik/ik_solver_plugin.hpp>
#include <simox/model/kinematics.hpp>
#include <simox/planning/ik_goal_sampler.hpp>
#include <simox/planning/path.hpp>
#include <simox/planning/path_shortcutting.hpp>
#include <simox/planning/planners/birrt.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/planning_drawing.hpp>
#include <simox/visualization/image.hpp>
#include <simox/visualization/visualization_backend.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/Trajectory.h>
#include <simox/core/exception.hpp>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/math/pose.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox demo [--scene FILE] [--rns NAME] [--eef NAME] [--object NAME]
                  [--seed N] [--grasps N] [--time-limit S] [--out DIR] [--no-pictures]
                  [--summary-only] [--armar] [--json] [--data-path DIR] [--config FILE]

The main job, the toolkit's whole pipeline on the demo scene (default: scenes/demo_scene.xml of
the project's data, which an install keeps in PREFIX/share/simox):
  1. the scene: what it holds, the TCP of node set NAME (default Arm) at its configurations;
  2. grasps: N (default 10) force-closure grasps for the object (default Cup) with the end
     effector (default Hand), wrench-space quality, surface-normal approaches, seed N;
  3. the best reachable grasp: IK for the grasps in order of quality, the hand allowed to touch
     the object, everything else collision-free;
  4. a motion: BiRRT from the robot's configuration in the scene to the grasp's, shortcut, and
     re-checked at an eighth of the planner's step;
  5. files in DIR (default out): demo_trajectory.xml (the scene with the trajectory and the
     planned grasp set), demo.png (the scene, the TCP path, ghost poses and the hand at the
     grasp), demo_grasps.png (the object with the planned grasps).
Progress on stderr; a summary with each stage's time on stdout (--json: as JSON). The same seed
gives the same grasps and the same trajectory. --summary-only stops after stage 1. --armar runs
the same pipeline on ArmarIII in the kitchen of the manual's GraspRrt example (the shared Simox
data: a data path or ../shared/data/simox), grasping the cereal box with the left hand.
)";

void printPose(const std::string& label, const Eigen::Matrix4f& m)
{
    const Eigen::Vector3d rpy = math::rotationToRpy(m.block<3, 3>(0, 0).cast<double>());
    std::printf("  %-28s x %9.2f  y %9.2f  z %9.2f mm   roll %7.3f  pitch %7.3f  yaw %7.3f rad\n",
                label.c_str(), m(0, 3), m(1, 3), m(2, 3), rpy.x(), rpy.y(), rpy.z());
}

/// The project's data folder: ../share/simox beside this executable (an install), else, only for
/// the executable of the build tree, the source tree's data/.
std::filesystem::path projectDataDir()
{
    std::error_code error;
    const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
    const std::filesystem::path binDir = error ? std::filesystem::path() : executable.parent_path();
    const std::filesystem::path installed = binDir / ".." / "share" / "simox";
    if (!binDir.empty() && std::filesystem::is_directory(installed / "scenes", error))
        return std::filesystem::weakly_canonical(installed, error);
    if (!binDir.empty() && std::filesystem::equivalent(binDir, SIMOX_TOOL_BUILD_BIN_DIR, error))
        return SIMOX_TOOL_PROJECT_DATA_DIR;
    throw simox::Exception(
        "demo: expected the project's data in " + installed.lexically_normal().string() +
        " (installed with simox), got no such folder; pass --scene FILE");
}


struct DemoSettings
{
    std::string rns = "Arm";
    std::string eef = "Hand";
    std::string object = "Cup";
    std::uint64_t seed = 1;
    int grasps = 10;
    double timeLimit = 10.0;
    std::filesystem::path out = "out";
    bool pictures = true;
};

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start)
{
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

void progress(const std::string& text) { std::fprintf(stderr, "demo: %s\n", text.c_str()); }

/// A floor grid at z = 0 around `box` (every 250 mm), so that pictures show where the ground is.
void addFloorGrid(visualization::DrawList& list, const Eigen::AlignedBox3d& box)
{
    const double step = 250.0;
    const double x0 = std::floor((box.min().x() - 500.0) / step) * step;
    const double x1 = std::ceil((box.max().x() + 500.0) / step) * step;
    const double y0 = std::floor((box.min().y() - 500.0) / step) * step;
    const double y1 = std::ceil((box.max().y() + 500.0) / step) * step;
    visualization::LineItem grid;
    grid.strip = false;
    grid.width = 1.0;
    grid.color = {0.55f, 0.55f, 0.6f, 1.0f};
    for (double x = x0; x <= x1 + 1e-9; x += step)
        grid.points.insert(grid.points.end(), {Eigen::Vector3d(x, y0, 0), Eigen::Vector3d(x, y1, 0)});
    for (double y = y0; y <= y1 + 1e-9; y += step)
        grid.points.insert(grid.points.end(), {Eigen::Vector3d(x0, y, 0), Eigen::Vector3d(x1, y, 0)});
    list.lines.push_back(std::move(grid));
}

/// Renders `content` framed on `focus` (what matters), lit by the backend, to `file`.
void renderPicture(const visualization::DrawList& content, const Eigen::AlignedBox3d& focus,
                   const plugin::Config& config, plugin::PluginRegistry& registry,
                   const std::filesystem::path& file)
{
    std::string backendName = config.backend(visualization::VisualizationBackend::kPluginKind);
    if (backendName.empty())
        backendName = "osg";
    auto backend = plugin::createConfigured<visualization::VisualizationBackend>(registry, config,
                                                                                  backendName);
    visualization::RenderOptions renderOptions;
    renderOptions.width = 1024;
    renderOptions.height = 768;
    renderOptions.background = {0.93f, 0.94f, 0.96f, 1.0f};
    renderOptions.samples = 4;
    const double aspect = static_cast<double>(renderOptions.width) / renderOptions.height;
    visualization::Camera camera = visualization::frameBox(focus, aspect);
    const Eigen::AlignedBox3d all = visualization::bounds(content);
    camera.farPlane = std::max(camera.farPlane,
                               2.0 * ((camera.eye() - all.center()).norm() + all.diagonal().norm()));
    visualization::writePng(file.string(), backend->render(content, camera, renderOptions));
}

/// The shared Simox data (robots/ArmarIII/ArmarIII.xml): a data path, else ../shared/data/simox
/// from the working folder (the repository's root when `make demo` runs).
std::filesystem::path sharedSimoxData()
{
    std::string viaDataPath = "robots/ArmarIII/ArmarIII.xml";
    if (VirtualRobot::RuntimeEnvironment::getDataFileAbsolute(viaDataPath))
        return std::filesystem::path(viaDataPath).parent_path().parent_path().parent_path();
    const std::filesystem::path beside = std::filesystem::absolute("../shared/data/simox");
    if (std::filesystem::exists(beside / "robots/ArmarIII/ArmarIII.xml"))
        return beside;
    throw UsageError("demo --armar: needs the shared Simox data (robots/ArmarIII/ArmarIII.xml) "
                     "in a data path (--data-path DIR) or in ../shared/data/simox");
}

/// The manual's chapter-6 setting (the GraspRrt example's kitchen): ArmarIII at the sideboard
/// with the cereal box (Vitalis) to grasp and a can beside it, written as a scene file.
std::string writeArmarScene(const std::filesystem::path& data, const std::filesystem::path& out)
{
    const std::string d = data.string();
    std::ostringstream xml;
    xml << R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by simox demo --armar after ../shared/data/simox/scenes/examples/GraspRrt/planning.xml -->
<Scene name="ArmarIIIKitchen">
  <Robot name="Armar-III">
    <File>)" << d << R"(/robots/ArmarIII/ArmarIII.xml</File>
    <GlobalPose><Transform><Translation x="-6115.0" y="3580.0" z="0"/></Transform></GlobalPose>
  </Robot>
  <Obstacle name="Sideboard">
    <Visualization><File type="inventor">)" << d << R"(/environment/KIT_kitchen_sideboard.wrl</File><UseAsCollisionModel/></Visualization>
  </Obstacle>
  <Obstacle name="Can">
    <Visualization><File type="inventor">)" << d << R"(/objects/iv/can_online.wrl</File><UseAsCollisionModel/></Visualization>
    <GlobalPose><Transform><Translation x="-6170" y="4200" z="930"/></Transform></GlobalPose>
  </Obstacle>
  <ManipulationObject name="Vitalis">
    <Visualization><File type="inventor">)" << d << R"(/objects/iv/vitalis.iv</File><UseAsCollisionModel/></Visualization>
    <GlobalPose><Transform><Translation x="-6025" y="4150" z="1025"/>
      <rollpitchyaw units="degree" roll="90" pitch="0" yaw="90"/></Transform></GlobalPose>
  </ManipulationObject>
</Scene>
)";
    std::filesystem::create_directories(out);
    const std::filesystem::path file = out / "armar_scene.xml";
    std::ofstream(file) << xml.str();
    return file.string();
}

int runPipeline(const std::string& sceneFile, const DemoSettings& settings,
                const CommonOptions& options)
{
    nlohmann::ordered_json summary;
    summary["seed"] = settings.seed;
    const plugin::Config config = loadToolConfig(options);
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);

    // 1. The scene (loaded again: the summary above moved the robot through its configurations).
    auto stage = Clock::now();
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(sceneFile);
    if (scene->getRobots().empty())
        throw UsageError("demo: the scene has no robot");
    VirtualRobot::RobotPtr robot = scene->getRobots().front();
    VirtualRobot::RobotNodeSetPtr set = robot->getRobotNodeSet(settings.rns);
    VirtualRobot::EndEffectorPtr eef = robot->getEndEffector(settings.eef);
    VirtualRobot::ManipulationObjectPtr object = scene->getManipulationObject(settings.object);
    if (!set || !set->getTCP())
        throw UsageError("demo: robot '" + robot->getName() + "' has no node set '" + settings.rns + "' with a TCP");
    if (!eef)
        throw UsageError("demo: robot '" + robot->getName() + "' has no end effector '" + settings.eef + "'");
    if (!object)
        throw UsageError("demo: the scene has no manipulation object '" + settings.object + "'");
    summary["stages_ms"]["load"] = msSince(stage);

    // 2. Grasps for the object: wrench space, surface-normal approaches, force closure; the
    // other objects and obstacles must not be touched.
    stage = Clock::now();
    progress("planning " + std::to_string(settings.grasps) + " grasps for '" + object->getName() +
             "' with '" + eef->getName() + "' (seed " + std::to_string(settings.seed) + ")");
    GraspStudio::GraspQualityMeasureWrenchSpacePtr quality(
        new GraspStudio::GraspQualityMeasureWrenchSpace(object));
    quality->calculateObjectProperties();
    GraspStudio::ApproachMovementSurfaceNormalPtr approach(
        new GraspStudio::ApproachMovementSurfaceNormal(object, eef));
    VirtualRobot::GraspSetPtr graspSet(
        new VirtualRobot::GraspSet("DemoPlannedGrasps", robot->getType(), eef->getName()));
    GraspStudio::GenericGraspPlanner graspPlanner(graspSet, quality, approach, 0.0f, true);
    graspPlanner.setSeed(settings.seed);
    graspPlanner.setThreads(0);
    VirtualRobot::SceneObjectSetPtr obstacles(new VirtualRobot::SceneObjectSet("DemoObstacles"));
    for (const VirtualRobot::ObstaclePtr& obstacle : scene->getObstacles())
        obstacles->addSceneObject(obstacle);
    for (const VirtualRobot::ManipulationObjectPtr& other : scene->getManipulationObjects())
        if (other != object)
            obstacles->addSceneObject(other);
    const int planned = graspPlanner.plan(settings.grasps, 60000, obstacles);
    progress(graspPlanner.getEvaluation().toString());
    if (planned == 0)
        throw simox::Exception("demo: no force-closure grasp of '" + object->getName() + "' found");
    summary["stages_ms"]["grasps"] = msSince(stage);
    summary["grasps"] = planned;

    // 3. The best reachable grasp: IK in order of quality, the hand allowed to touch the object.
    stage = Clock::now();
    const VirtualRobot::CollisionCheckerPtr checker = VirtualRobot::CollisionChecker::fromConfig(config);
    ScenePlanningOptions planningOptions;
    planningOptions.graspedObject = object;
    planningOptions.endEffector = eef->getName();
    const ScenePlanning setup = makeScenePlanning(*scene, robot, set, checker, planningOptions);
    const planning::State start = [&] {
        planning::State q(static_cast<Eigen::Index>(setup.joints.size()));
        for (std::size_t i = 0; i < setup.joints.size(); ++i)
            q[static_cast<Eigen::Index>(i)] = model::jointValue(robot->model(), robot->data(), setup.joints[i]);
        return q;
    }();
    if (!setup.information->isValid(start))
        throw simox::Exception("demo: the robot's configuration in the scene " + setup.whyInvalid(start));
    std::vector<VirtualRobot::GraspPtr> byQuality = graspPlanner.getPlannedGrasps();
    std::stable_sort(byQuality.begin(), byQuality.end(),
                     [](const VirtualRobot::GraspPtr& a, const VirtualRobot::GraspPtr& b)
                     { return a->getQuality() > b->getQuality(); });
    std::shared_ptr<const ik::IkSolverPlugin> solver = goalIkSolver(registry, config);
    // A goal must be valid as the planner sees states: bounds, the world's pairs.
    const auto validGoal = std::make_shared<planning::FunctionValidityChecker>(
        [&setup](const planning::State& q) { return setup.information->isValid(q); });
    VirtualRobot::GraspPtr chosen;
    planning::State goal;
    planning::Rng rng(settings.seed);
    for (const VirtualRobot::GraspPtr& grasp : byQuality)
    {
        planning::IkGoalSamplerOptions samplerOptions;
        samplerOptions.restarts = 30;
        samplerOptions.attemptsPerTarget = 3;
        planning::IkGoalSampler sampler(
            solver, robot->modelPtr(), robot->data(), setup.joints, set->getTCP()->getIndex(),
            {{grasp->getName(), math::fromMatrix4f(grasp->getTcpPoseGlobal(object->getGlobalPose()))}},
            validGoal, samplerOptions);
        while (sampler.canSample())
            if (auto q = sampler.sampleGoal(rng))
            {
                goal = *q;
                break;
            }
        if (goal.size() != 0)
        {
            chosen = grasp;
            break;
        }
    }
    if (!chosen)
        throw simox::Exception("demo: none of the " + std::to_string(planned) +
                               " grasps is reachable without collision");
    progress("grasp '" + chosen->getName() + "' (quality " + std::to_string(chosen->getQuality()) +
             ") is reachable");
    summary["stages_ms"]["ik"] = msSince(stage);
    summary["grasp"] = {{"name", chosen->getName()}, {"quality", chosen->getQuality()}};

    // 4. The motion: BiRRT, shortcut, dense re-check at an eighth of the planner's step. Checks
    // are discrete: when the path grazes an obstacle between the planner's checked states, plan
    // again at half the step (docs/planning.md).
    stage = Clock::now();
    planning::PlannerResult result;
    planning::Path path;
    double planMs = 0.0, shortcutMs = 0.0, dense = 0.0;
    // A finer step needs only a new motion validator: the world and the checker stay.
    std::shared_ptr<const planning::SpaceInformation> information = setup.information;
    for (double resolution = planningOptions.resolution;; resolution /= 2.0)
    {
        if (resolution != planningOptions.resolution)
            information = std::make_shared<planning::SpaceInformation>(
                setup.information->spacePtr(), setup.validity, resolution);
        simox::planning::BiRrt planner;
        planner.setup(information, {{"seed", static_cast<std::int64_t>(settings.seed)}});
        const auto planBegan = Clock::now();
        result = planner.solve(
            planning::ProblemDefinition::between(information->space(), start, goal),
            planning::TerminationCondition::afterSeconds(settings.timeLimit));
        if (!result.status.solved())
            throw simox::Exception("demo: no motion to the grasp: " + result.status.toString());
        planMs += msSince(planBegan);
        const auto shortcutBegan = Clock::now();
        planning::ShortcutOptions shortcut;
        shortcut.attempts = 100;
        shortcut.seed = settings.seed;
        path = planning::shortcutPath(*information, result.path, shortcut);
        shortcutMs += msSince(shortcutBegan);
        dense = information->recheckResolution() / 2.0;
        const auto bad = planning::firstInvalidSegment(*information, path, dense);
        if (!bad)
            break;
        if (resolution < planningOptions.resolution / 8.0)
            throw simox::Exception("demo: the path still grazes an obstacle at a step of " +
                                   std::to_string(resolution) + " rad");
        progress("the path grazes an obstacle between checked states (segment " +
                 std::to_string(*bad) + "); planning again at a step of " +
                 std::to_string(resolution / 2.0) + " rad");
    }
    progress("motion: " + std::to_string(result.path.size()) + " states (" +
             std::to_string(planning::pathLength(information->space(), result.path)) +
             " rad), shortcut to " + std::to_string(path.size()) + " (" +
             std::to_string(planning::pathLength(information->space(), path)) + " rad)");
    summary["stages_ms"]["plan"] = planMs;
    summary["stages_ms"]["shortcut"] = shortcutMs;
    summary["path"] = {{"resolution", information->resolution()},
                       {"states_raw", result.path.size()},
                       {"states", path.size()},
                       {"length_raw", planning::pathLength(information->space(), result.path)},
                       {"length", planning::pathLength(information->space(), path)},
                       {"states_checked", result.stats.statesChecked},
                       {"dense_recheck_step", dense}};

    // 5. Files.
    stage = Clock::now();
    std::filesystem::create_directories(settings.out);
    auto trajectory = std::make_shared<VirtualRobot::Trajectory>(set, "DemoToGrasp");
    for (const planning::State& q : path)
        trajectory->addPoint(q.cast<float>());
    scene->addTrajectory(trajectory);
    object->addGraspSet(graspSet);
    const std::filesystem::path trajectoryFile = settings.out / "demo_trajectory.xml";
    if (!VirtualRobot::SceneIO::saveScene(scene, trajectoryFile.string()))
        throw simox::Exception("demo: cannot write " + trajectoryFile.string());
    summary["files"]["trajectory"] = std::filesystem::absolute(trajectoryFile).string();

    if (settings.pictures)
    {
        visualization::DrawOptions drawOptions;
        const model::RobotModel& model = robot->model();
        const model::NodeIndex tcp = set->getTCP()->getIndex();
        // demo.png: the scene, ghosts along the path, the TCP trace, the robot at the grasp.
        visualization::DrawList focus;
        visualization::GhostStyle ghosts;
        ghosts.name = robot->getName();
        visualization::addGhosts(focus, model, robot->data(), setup.joints, path, 4, ghosts);
        visualization::PathStyle trace;
        trace.nodeRadius = 6.0;
        visualization::addTcpTrace(focus, model, robot->data(), setup.joints, tcp, path, trace);
        visualization::addSceneObject(focus, *object, drawOptions);
        visualization::DrawList picture;
        for (const VirtualRobot::ObstaclePtr& obstacle : scene->getObstacles())
            visualization::addSceneObject(picture, *obstacle, drawOptions);
        for (const VirtualRobot::ManipulationObjectPtr& other : scene->getManipulationObjects())
            if (other != object)
                visualization::addSceneObject(picture, *other, drawOptions);
        picture.append(focus);
        addFloorGrid(picture, visualization::bounds(picture));
        const std::filesystem::path scenePicture = settings.out / "demo.png";
        renderPicture(picture, visualization::bounds(focus), config, registry, scenePicture);
        summary["files"]["picture"] = std::filesystem::absolute(scenePicture).string();

        // demo_grasps.png: the object with every planned grasp's TCP frame, the chosen one's hand.
        visualization::DrawList grasps;
        visualization::addSceneObject(grasps, *object, drawOptions);
        visualization::addGraspFrames(grasps, *graspSet, object->getGlobalPose(), 40.0);
        visualization::DrawList hand;
        visualization::addHandAtGrasp(hand, *eef, *chosen, object->getGlobalPose(), drawOptions);
        grasps.append(hand);
        const std::filesystem::path graspPicture = settings.out / "demo_grasps.png";
        renderPicture(grasps, visualization::bounds(grasps), config, registry, graspPicture);
        summary["files"]["grasps_picture"] = std::filesystem::absolute(graspPicture).string();
    }
    summary["stages_ms"]["write"] = msSince(stage);
    summary["physics"] = "not run: no physics-engine plugin in this build";

    if (options.json)
        std::cout << jsonText(summary) << '\n';
    else
    {
        std::printf("\npipeline (seed %llu):\n", static_cast<unsigned long long>(settings.seed));
        for (const auto& [name, ms] : summary["stages_ms"].items())
            std::printf("  %-9s %9.1f ms\n", name.c_str(), ms.get<double>());
        std::printf("  %d grasps planned; grasp '%s' (quality %.4f) reached by IK\n", planned,
                    chosen->getName().c_str(), chosen->getQuality());
        std::printf("  path: %zu states, %.3f rad raw; %zu states, %.3f rad after shortcutting; "
                    "re-checked every %.4f rad\n",
                    result.path.size(), summary["path"]["length_raw"].get<double>(), path.size(),
                    summary["path"]["length"].get<double>(), dense);
        for (const auto& [name, file] : summary["files"].items())
            std::printf("  %-15s %s\n", name.c_str(), file.get<std::string>().c_str());
    }
    return 0;
}

} // namespace

int runDemo(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string sceneFile;
    DemoSettings settings;
    bool summaryOnly = false;
    bool armar = false;
    bool graspsGiven = false;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        auto value = [&](const char* what) -> std::string
        {
            if (i + 1 >= options.rest.size())
                throw UsageError("demo: " + a + " needs " + what);
            return options.rest[++i];
        };
        auto count = [&](const char* what, std::int64_t lo, std::int64_t hi)
        { return parseIntegerOptionIn(a, value(what), lo, hi); };
        if (a == "--scene")
            sceneFile = value("a scene file");
        else if (a == "--rns")
            settings.rns = value("a node set");
        else if (a == "--eef")
            settings.eef = value("an end effector");
        else if (a == "--object")
            settings.object = value("a manipulation object");
        else if (a == "--seed")
            settings.seed = static_cast<std::uint64_t>(parseIntegerOption<std::int64_t>(a, value("a seed"), 0));
        else if (a == "--grasps")
        {
            settings.grasps = static_cast<int>(count("a count", 1, 1000));
            graspsGiven = true;
        }
        else if (a == "--time-limit")
        {
            settings.timeLimit = parseNumberOption(a, value("seconds"), NumberRange::positive());
        }
        else if (a == "--out")
            settings.out = value("a folder");
        else if (a == "--no-pictures")
            settings.pictures = false;
        else if (a == "--summary-only")
            summaryOnly = true;
        else if (a == "--armar")
            armar = true;
        else
            throw UsageError("demo: unexpected argument '" + a + "'");
    }
    if (armar)
    {
        // ArmarIII's left arm and torso, the left hand, the cereal box.
        sceneFile = writeArmarScene(sharedSimoxData(), settings.out);
        settings.rns = "TorsoLeftArm";
        settings.eef = "Hand L";
        settings.object = "Vitalis";
        // Most grasps of the box face away from the robot: plan more to find reachable ones.
        if (!graspsGiven)
            settings.grasps = 30;
        progress("ArmarIII scene written to " + sceneFile);
    }
    const std::string rnsName = settings.rns;
    if (sceneFile.empty())
    {
        const std::filesystem::path data = projectDataDir();
        // Robots and objects the scene names resolve in the same data folder.
        VirtualRobot::RuntimeEnvironment::addDataPath(data.string(), true);
        sceneFile = (data / "scenes" / "demo_scene.xml").string();
    }

    const auto start = std::chrono::steady_clock::now();
    VirtualRobot::ScenePtr scene = VirtualRobot::SceneIO::loadScene(sceneFile);
    const double loadMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf("scene '%s' from %s (loaded in %.1f ms)\n", scene->getName().c_str(),
                sceneFile.c_str(), loadMs);
    std::printf("  %zu robot(s), %zu obstacle(s), %zu manipulation object(s), %zu object set(s), "
                "%zu trajectory(ies)\n",
                scene->getRobots().size(), scene->getObstacles().size(),
                scene->getManipulationObjects().size(), scene->getSceneObjectSets().size(),
                scene->getTrajectories().size());

    for (const VirtualRobot::RobotPtr& robot : scene->getRobots())
    {
        std::printf(
            "\nrobot '%s' (type %s): %zu nodes, %d joints, %zu node sets, %zu end effectors\n",
            robot->getName().c_str(), robot->getType().c_str(), robot->getNumberOfRobotNodes(),
            robot->model().numberOfJoints(), robot->getRobotNodeSets().size(), robot->getEndEffectors().size());
        VirtualRobot::RobotNodeSetPtr rns = robot->getRobotNodeSet(rnsName);
        if (!rns)
            throw UsageError("demo: robot '" + robot->getName() + "' has no node set '" + rnsName +
                             "'");
        std::printf("TCP '%s' of node set '%s' (%u joints):\n", rns->getTCP()->getName().c_str(),
                    rnsName.c_str(), rns->getSize());
        printPose("as loaded", rns->getTCP()->getGlobalPose());
        for (const VirtualRobot::RobotConfigPtr& config : scene->getRobotConfigs(robot))
        {
            robot->setConfig(config);
            printPose("configuration '" + config->getName() + "'", rns->getTCP()->getGlobalPose());
        }
        for (const VirtualRobot::TrajectoryPtr& trajectory : scene->getTrajectories())
        {
            if (trajectory->getRobotNodeSet()->getName() != rnsName)
                continue;
            for (unsigned int p = 0; p < trajectory->getNumberOfPoints(); ++p)
            {
                rns->setJointValues(trajectory->getPoint(p));
                printPose("'" + trajectory->getName() + "' point " + std::to_string(p),
                          rns->getTCP()->getGlobalPose());
            }
        }
        for (const VirtualRobot::ManipulationObjectPtr& object : scene->getManipulationObjects())
            for (const VirtualRobot::GraspSetPtr& grasps : object->getGraspSets())
            {
                if (grasps->getRobotType() != robot->getType())
                    continue;
                for (const VirtualRobot::GraspPtr& g : grasps->getGrasps())
                    printPose("grasp " + object->getName() + "/" + g->getName(),
                              g->getTcpPoseGlobal(object->getGlobalPose()));
            }
    }
    if (summaryOnly)
        return 0;
    std::fflush(stdout);
    return runPipeline(sceneFile, settings, options);
}

} // namespace simox::tool
