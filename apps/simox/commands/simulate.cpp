// simox simulate SCENE.xml [--backend bullet|ode] [--seconds T] [--step-ms 1] [--trajectory TRAJ]
//                [--frames DIR --fps N] [--json]: a scene on a physics engine plugin, headless.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"
#include "option_values.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/Visualization/SceneDrawing.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/core/input_file.hpp>
#include <simox/io/scene_reader.hpp>
#include <simox/physics/scene_world.hpp>
#include <simox/physics/select_engine.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/plugin/plugin_options.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/image.hpp>
#include <simox/visualization/visualization_backend.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox simulate SCENE.xml [--backend bullet|ode] [--seconds T] [--step-ms MS]
                      [--trajectory NAME|FILE.xml] [--frames DIR [--fps N]] [--data-path DIR]
                      [--config FILE] [--json]

Simulates the scene on a physics engine plugin (the config's [physics] backend, else bullet, else
ode), headless: its robots (roots fixed at their global poses, in their initConfig) as
articulated bodies with joint motors, its obstacles and objects with their <Physics>, the floor
z = 0, gravity -9.81 m/s^2, a fixed step (--step-ms, default 1). Every joint holds its initial
value under position control; --trajectory follows a <Trajectory> of the scene (by name) or the
first one of another scene file (simox plan writes those) with the joint motors, timed at half
the joints' maximum velocities (1 rad/s where none is given). --seconds defaults to 1, or to the
trajectory's duration plus 0.5 s. --frames writes DIR/frame_NNNNN.png at --fps (default 25)
through the visualization backend (osg unless the config says otherwise). Progress goes to
stderr. The final state: a table, or with --json {"engine", "bodies": {NAME: {"pose": [16
numbers, row-major, mm]}}, "joints": {NAME: {"value", "tracking_error"}} (rad or mm; the largest
deviation from the reference), "simulated_s", "wall_s"}.
)";

struct Reference
{
    std::size_t robot = 0;
    std::vector<int> joints;          ///< world joint per trajectory dimension
    std::vector<Eigen::VectorXd> points; ///< model units
    std::vector<double> times;        ///< s, one per point
};

Reference timeTrajectory(const physics::SceneWorld& world, const io::TrajectorySpec& trajectory,
                         const std::string& robotName)
{
    Reference ref;
    bool found = false;
    for (std::size_t r = 0; r < world.robots.size(); ++r)
        if (world.robots[r].name == robotName || world.robots[r].model->type() == trajectory.robotType)
        {
            ref.robot = r;
            found = true;
            break;
        }
    if (!found)
        throw UsageError("simulate: the trajectory '" + trajectory.name + "' is for robot " + trajectory.robotType +
                         ", which is not in the scene");
    const physics::RobotBodies& robot = world.robots[ref.robot];
    const model::NodeSetSpec* set = robot.model->findNodeSet(trajectory.nodeSet);
    if (!set)
        throw UsageError("simulate: robot '" + robot.name + "' has no node set '" + trajectory.nodeSet + "'");
    if (set->nodes.size() != trajectory.dimension)
        throw UsageError("simulate: the trajectory has dimension " + std::to_string(trajectory.dimension) +
                         ", node set '" + trajectory.nodeSet + "' has " + std::to_string(set->nodes.size()) + " nodes");
    std::vector<double> maxVelocity;
    for (model::NodeIndex n : set->nodes)
    {
        const model::JointIndex q = robot.model->node(n).jointIndex;
        ref.joints.push_back(q == model::kNoIndex ? -1 : robot.qJoint[static_cast<std::size_t>(q)]);
        const double v = robot.model->node(n).joint.maxVelocity;
        maxVelocity.push_back(v > 0.0 ? 0.5 * v : 1.0);
    }
    ref.points = trajectory.points;
    double t = 0.0;
    for (std::size_t i = 0; i < ref.points.size(); ++i)
    {
        if (i > 0)
        {
            double segment = 0.0;
            for (Eigen::Index k = 0; k < ref.points[i].size(); ++k)
                segment = std::max(segment, std::abs(ref.points[i][k] - ref.points[i - 1][k]) /
                                                maxVelocity[static_cast<std::size_t>(k)]);
            t += std::max(segment, 0.01);
        }
        ref.times.push_back(t);
    }
    return ref;
}

/// The reference position and velocity of dimension k at time t.
std::pair<double, double> sample(const Reference& ref, std::size_t k, double t)
{
    const Eigen::Index e = static_cast<Eigen::Index>(k);
    if (t <= 0.0 || ref.points.size() == 1)
        return {ref.points.front()[e], 0.0};
    if (t >= ref.times.back())
        return {ref.points.back()[e], 0.0};
    std::size_t i = 1;
    while (ref.times[i] < t)
        ++i;
    const double dt = ref.times[i] - ref.times[i - 1];
    const double f = (t - ref.times[i - 1]) / dt;
    const double a = ref.points[i - 1][e];
    const double b = ref.points[i][e];
    return {a + f * (b - a), (b - a) / dt};
}

nlohmann::json poseJson(const Pose& poseMm)
{
    nlohmann::json pose = nlohmann::json::array();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            pose.push_back(poseMm.matrix()(r, c));
    return pose;
}

} // namespace

int runSimulate(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string file, backendName, trajectoryArg, framesDir;
    double seconds = -1.0, stepMs = 1.0, fps = 25.0;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        auto value = [&](const char* what)
        {
            if (i + 1 >= options.rest.size())
                throw UsageError("simulate: " + a + " needs " + what);
            return options.rest[++i];
        };
        if (a == "--backend")
            backendName = value("an engine (bullet, ode)");
        else if (a == "--seconds")
            seconds = parseNumberOption(a, value("a number of seconds"), NumberRange::nonNegative());
        else if (a == "--step-ms")
            stepMs = parseNumberOption(a, value("milliseconds"));
        else if (a == "--trajectory")
            trajectoryArg = value("a trajectory name or file");
        else if (a == "--frames")
            framesDir = value("a folder");
        else if (a == "--fps")
        {
            fps = parseNumberOption(a, value("frames per second"), {0.0, 1000.0, true, false});
        }
        else if (a.rfind("-", 0) == 0)
            throw UsageError("simulate: unknown option '" + a + "'");
        else if (file.empty())
            file = a;
        else
            throw UsageError("simulate: unexpected argument '" + a + "'");
    }
    if (file.empty())
        throw UsageError("simulate: which scene? (simox simulate SCENE.xml)");
    if (detectModelFileKind(file) != ModelFileKind::Scene)
        throw UsageError("simulate: " + file + " is not a scene file");

    const plugin::Config config = loadToolConfig(options);
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    std::shared_ptr<physics::PhysicsEngine> engine = physics::createEngine(registry, config, backendName);

    io::LoadOptions load;
    const io::SceneSpec scene = io::loadScene(file, load);
    physics::SceneWorldOptions worldOptions;
    worldOptions.timeStep = 0.001 * stepMs;
    physics::SceneWorld world = physics::buildSceneWorld(scene, worldOptions);
    for (const std::string& w : world.warnings)
        std::cerr << "simox: warning: " << w << '\n';

    std::optional<Reference> reference;
    if (!trajectoryArg.empty())
    {
        const io::TrajectorySpec* chosen = nullptr;
        std::string robotName;
        io::SceneSpec other;
        for (const io::TrajectorySpec& t : scene.trajectories)
            if (t.name == trajectoryArg)
                chosen = &t;
        if (chosen && chosen->robot < scene.robots.size())
            robotName = scene.robots[chosen->robot].name;
        if (!chosen)
        {
            if (const std::string why = whyNotARegularFile(trajectoryArg); !why.empty())
                throw UsageError("simulate: --trajectory: no trajectory '" + trajectoryArg + "' in " + file +
                                 ", and " + trajectoryArg + ": " + why);
            other = io::loadScene(trajectoryArg, load);
            if (other.trajectories.empty())
                throw UsageError("simulate: --trajectory: " + trajectoryArg + " has no <Trajectory>");
            chosen = &other.trajectories.front();
            if (chosen->robot < other.robots.size())
                robotName = other.robots[chosen->robot].name;
        }
        reference = timeTrajectory(world, *chosen, robotName);
        if (seconds < 0.0)
            seconds = reference->times.back() + 0.5;
    }
    if (seconds < 0.0)
        seconds = 1.0;

    // Bad <Physics> and a bad step fail here, before anything is written.
    std::shared_ptr<physics::PhysicsWorld> sim = engine->createWorld(world.spec);

    // Frames: the facade's scene, posed from the simulation, drawn by the visualization backend.
    VirtualRobot::ScenePtr drawn;
    std::shared_ptr<visualization::VisualizationBackend> renderer;
    visualization::Camera camera;
    visualization::RenderOptions renderOptions;
    if (!framesDir.empty())
    {
        drawn = VirtualRobot::SceneIO::loadScene(file);
        std::string visual = config.backend(visualization::VisualizationBackend::kPluginKind);
        if (visual.empty())
            visual = "osg";
        renderer = plugin::createConfigured<visualization::VisualizationBackend>(registry, config, visual);
        visualization::DrawList content;
        visualization::addScene(content, *drawn);
        camera = visualization::frameBox(visualization::bounds(content),
                                         static_cast<double>(renderOptions.width) / renderOptions.height);
        std::filesystem::create_directories(framesDir);
    }
    int frame = 0;
    auto writeFrame = [&]
    {
        const physics::WorldState state = sim->state({false});
        for (std::size_t r = 0; r < world.robots.size(); ++r)
            if (VirtualRobot::RobotPtr robot = drawn->getRobot(world.robots[r].name))
                robot->data() = world.robotData(r, state);
        auto place = [&](const auto& objects)
        {
            for (const auto& object : objects)
            {
                const int body = sim->findBody(object->getName());
                if (body >= 0)
                    object->setGlobalPose(math::toMatrix4f(physics::toMillimetres(state.bodies[static_cast<std::size_t>(body)].pose)));
            }
        };
        place(drawn->getObstacles());
        place(drawn->getManipulationObjects());
        visualization::DrawList content;
        visualization::addScene(content, *drawn);
        char name[32];
        std::snprintf(name, sizeof(name), "frame_%05d.png", frame++);
        visualization::writePng(std::filesystem::path(framesDir) / name, renderer->render(content, camera, renderOptions));
    };

    // Every joint holds its initial value; the trajectory's joints follow it.
    for (std::size_t j = 0; j < world.spec.joints.size(); ++j)
        sim->setCommand(static_cast<int>(j), {physics::JointCommand::Mode::Position, world.spec.joints[j].position, 0.0, 0.0});
    std::vector<double> trackingError(world.spec.joints.size(), 0.0);
    std::vector<double> referenceValue(world.spec.joints.size());
    for (std::size_t j = 0; j < world.spec.joints.size(); ++j)
        referenceValue[j] = world.spec.joints[j].position;

    const long steps = std::lround(seconds / world.spec.timeStep);
    const long stepsPerFrame = std::max(1L, std::lround(1.0 / (fps * world.spec.timeStep)));
    const auto start = std::chrono::steady_clock::now();
    auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    long nextReport = steps / 10;
    if (drawn)
        writeFrame();
    for (long i = 0; i < steps; ++i)
    {
        if (reference)
            for (std::size_t k = 0; k < reference->joints.size(); ++k)
            {
                const int j = reference->joints[k];
                if (j < 0)
                    continue;
                const auto [q, v] = sample(*reference, k, sim->time());
                referenceValue[static_cast<std::size_t>(j)] = world.jointValueToSi(j, q);
                sim->setCommand(j, {physics::JointCommand::Mode::Position, world.jointValueToSi(j, q),
                                    world.jointValueToSi(j, v), 0.0});
            }
        sim->step({1});
        for (std::size_t j = 0; j < world.spec.joints.size(); ++j)
            trackingError[j] = std::max(trackingError[j], std::abs(sim->joint(static_cast<int>(j)).position - referenceValue[j]));
        if (drawn && (i + 1) % stepsPerFrame == 0)
            writeFrame();
        if (i + 1 == nextReport || i + 1 == steps)
        {
            const double w = wall();
            std::cerr << "simulate: " << std::fixed << std::setprecision(2) << sim->time() << " / " << seconds
                      << " s simulated, " << w << " s wall (real-time factor " << std::setprecision(1)
                      << (w > 0.0 ? sim->time() / w : 0.0) << ")\n";
            nextReport += std::max(1L, steps / 10);
        }
    }
    const double wallSeconds = wall();

    const physics::WorldState state = sim->state({false});
    auto jointName = [&](std::size_t j)
    {
        const std::string& name = world.spec.joints[j].name;
        if (world.robots.size() <= 1)
            return name;
        for (const physics::RobotBodies& r : world.robots)
            for (int q : r.qJoint)
                if (q == static_cast<int>(j))
                    return r.name + "/" + name;
        return name;
    };
    if (options.json)
    {
        nlohmann::json bodies = nlohmann::json::object();
        for (std::size_t b = 0; b < world.spec.bodies.size(); ++b)
            bodies[world.spec.bodies[b].name] = {{"pose", poseJson(physics::toMillimetres(state.bodies[b].pose))}};
        nlohmann::json joints = nlohmann::json::object();
        for (std::size_t j = 0; j < world.spec.joints.size(); ++j)
            joints[jointName(j)] = {{"value", world.jointValueInModelUnits(static_cast<int>(j), state.joints[j].position)},
                                    {"tracking_error", world.jointValueInModelUnits(static_cast<int>(j), trackingError[j])}};
        nlohmann::json out{{"engine", engine->name()},
                           {"bodies", bodies},
                           {"joints", joints},
                           {"simulated_s", sim->time()},
                           {"wall_s", wallSeconds}};
        if (drawn)
            out["frames"] = frame;
        std::cout << jsonText(out) << '\n';
        return 0;
    }
    std::cout << "engine " << engine->name() << ", " << std::fixed << std::setprecision(3) << sim->time()
              << " s simulated in " << wallSeconds << " s\n\n"
              << std::left << std::setw(32) << "body" << std::right << std::setw(12) << "x" << std::setw(12) << "y"
              << std::setw(12) << "z" << '\n';
    for (std::size_t b = 0; b < world.spec.bodies.size(); ++b)
    {
        const Eigen::Vector3d p = 1000.0 * state.bodies[b].pose.translation();
        std::cout << std::left << std::setw(32) << world.spec.bodies[b].name << std::right << std::setprecision(3)
                  << std::setw(12) << p.x() << std::setw(12) << p.y() << std::setw(12) << p.z() << '\n';
    }
    std::cout << '\n' << std::left << std::setw(32) << "joint" << std::right << std::setw(12) << "value"
              << std::setw(16) << "tracking error" << '\n';
    for (std::size_t j = 0; j < world.spec.joints.size(); ++j)
        std::cout << std::left << std::setw(32) << jointName(j) << std::right << std::setprecision(5) << std::setw(12)
                  << world.jointValueInModelUnits(static_cast<int>(j), state.joints[j].position) << std::setw(16)
                  << world.jointValueInModelUnits(static_cast<int>(j), trackingError[j]) << '\n';
    if (drawn)
        std::cout << "\nwrote " << frame << " frames to " << std::filesystem::absolute(framesDir).string() << '\n';
    return 0;
}

} // namespace simox::tool
