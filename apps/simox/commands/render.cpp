// simox render FILE [--set NODE=VALUE ...] [--mode ...] [--backend ...] [--camera ...] -o out.png:
// a picture of a robot, object or scene without a window (visualization plugins).
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "numeric_option.hpp"
#include "option_values.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Nodes/RobotNode.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/Grasping/Grasp.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>
#include <VirtualRobot/Workspace/Reachability.h>
#include <VirtualRobot/Workspace/WorkspaceGrid.h>

#include <simox/model/kinematics.hpp>
#include <simox/plugin/plugin_discovery.hpp>
#include <simox/visualization/camera.hpp>
#include <simox/visualization/image.hpp>
#include <simox/visualization/planning_drawing.hpp>
#include <simox/visualization/workspace_drawing.hpp>
#include <simox/workspace/workspace_file.hpp>
#include <VirtualRobot/Visualization/SceneDrawing.h>
#include <simox/visualization/visualization_backend.hpp>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp = R"(usage: simox render FILE -o OUT.png [--set NODE=VALUE ...] [--mode full|collision|colldata]
                    [--backend osg|coin] [--camera EX EY EZ CX CY CZ] [--width W] [--height H]
                    [--frames] [--data-path DIR] [--config FILE]
                    [--trajectory NAME [--ghosts N] [--tcp NODE]]
                    [--grasps SET|all [--eef ROBOT.xml:EEF [--hands N] [--contacts [--mu MU]]]]
                    [--reach MAP.bin [--reach-cut x|y|z=MM] [--reach-min-entry N]
                                     [--placement OBJECT.xml[:SET] [--object-at X Y Z]]]

Draws a robot, object, obstacle or scene file offscreen (no window, no X server needed with the
osg backend) and writes a PNG (atomically). --set gives joint values (radians or mm; for a scene,
of the first robot that has the node). --mode: full (visual meshes, default), collision
(collision meshes), colldata (collision meshes as wireframe). --camera: eye and centre in world
mm, z up; default: the camera that frames everything from the front right. --width/--height:
pixels (default 800 x 600). --frames: a frame at every robot node. --backend: a visualization
plugin (default: the config's [visualization] backend, else osg).
--trajectory: a scene's <Trajectory> NAME: the TCP's trace along it (a blue line through the
points, with a sphere at each) and its robot as N translucent ghosts evenly spaced along it (first
and last point included, the last one green; --ghosts, default 3; 0: the robot solid at the first
point). --tcp: the traced node (default: the node set's TCP, else its last node).
--grasps (an object file): the TCP frame of every grasp of the object's grasp set SET (or of all
its sets). --eef: the end effector EEF of robot ROBOT.xml drawn at the first N grasps (--hands,
default 3) in their preshapes; --contacts: the hand closed at each of them on the object, the
contacts as red spheres and their friction cones (half-angle atan MU, default 0.35) in orange.
--reach (a robot or scene file): the workspace map MAP.bin (simox reach build) over the robot of
its robot type, at the map's base node: every position whose orientation cells hold entries as a
translucent voxel, coloured blue (low) to red (the highest sum of entries over the orientations).
--reach-cut: only the layer of cells through x, y or z = MM (in the map's base frame), opaque.
--reach-min-entry: ignore orientation cells with entries below N (1-255, default 1).
--placement: the base-placement grid of the map for the grasps of OBJECT.xml (its grasp set SET,
or all of its sets), the object at its file's pose or moved to --object-at (world mm): the
candidate positions of the robot's root as a heat map on the robot's floor (instead of voxels).
)";

/// --ghosts, --hands: a count in [0, 100].
std::size_t parseGhostCount(const std::string& option, const std::string& text)
{
    return parseIntegerOption<std::size_t>(option, text, 0, 100);
}

/// The trajectory's TCP trace and ghosts (or its robot at the first point), plus the rest of the
/// scene as addScene draws it.
void addSceneWithTrajectory(visualization::DrawList& content, const VirtualRobot::Scene& scene,
                            const std::string& name, std::size_t ghosts, const std::string& tcpName,
                            const visualization::DrawOptions& drawOptions)
{
    const VirtualRobot::TrajectoryPtr trajectory = scene.getTrajectory(name);
    if (!trajectory)
    {
        std::string names;
        for (const VirtualRobot::TrajectoryPtr& t : scene.getTrajectories())
            names += (names.empty() ? "" : ", ") + t->getName();
        throw UsageError("render: the scene has no trajectory '" + name + "' (it has: " +
                         (names.empty() ? std::string("none") : names) + ")");
    }
    const VirtualRobot::RobotNodeSetPtr rns = trajectory->getRobotNodeSet();
    const VirtualRobot::RobotPtr robot = rns->getRobot();
    const model::RobotModel& model = robot->model();
    std::vector<model::NodeIndex> joints;
    for (const VirtualRobot::RobotNodePtr& node : rns->getAllRobotNodes())
        joints.push_back(node->getIndex());
    model::NodeIndex tcp = model::kNoIndex;
    if (!tcpName.empty())
    {
        tcp = model.findNode(tcpName);
        if (tcp == model::kNoIndex)
            throw UsageError("render: --tcp: robot " + robot->getName() + " has no node '" + tcpName + "'");
    }
    else if (rns->getSpec().tcp != model::kNoIndex)
        tcp = rns->getSpec().tcp;
    else if (!joints.empty())
        tcp = joints.back();
    planning::Path path;
    for (const Eigen::VectorXf& point : trajectory->getPoints())
        path.push_back(point.cast<double>());

    for (const VirtualRobot::RobotPtr& other : scene.getRobots())
        if (other != robot)
            visualization::addRobot(content, *other, drawOptions);
    for (const VirtualRobot::ObstaclePtr& obstacle : scene.getObstacles())
        visualization::addSceneObject(content, *obstacle, drawOptions);
    for (const VirtualRobot::ManipulationObjectPtr& object : scene.getManipulationObjects())
        visualization::addSceneObject(content, *object, drawOptions);
    if (path.empty())
        throw UsageError("render: trajectory '" + name + "' has no points");
    if (ghosts == 0)
    {
        model::RobotData start = robot->data();
        model::setJointValues(model, start, joints, path.front());
        visualization::addRobot(content, model, start, drawOptions, robot->getName());
    }
    else
    {
        visualization::GhostStyle ghostStyle;
        ghostStyle.mode = drawOptions.mode;
        ghostStyle.name = robot->getName();
        visualization::addGhosts(content, model, robot->data(), joints, path, ghosts, ghostStyle);
    }
    visualization::PathStyle pathStyle;
    pathStyle.nodeRadius = 8.0;
    visualization::addTcpTrace(content, model, robot->data(), joints, tcp, path, pathStyle);
}

/// The grasps of `object`'s set `setName` (or all sets): TCP frames; with `eefText`
/// (ROBOT.xml:EEF) the hand at the first `hands` grasps, and with `contacts` the hand closed there
/// on the object, its contacts and friction cones.
void addGrasps(visualization::DrawList& content, const VirtualRobot::ManipulationObjectPtr& object,
               const std::string& setName, const std::string& eefText, std::size_t hands,
               bool contacts, double mu, const visualization::DrawOptions& drawOptions)
{
    std::vector<VirtualRobot::GraspSetPtr> sets;
    for (const VirtualRobot::GraspSetPtr& set : object->getGraspSets())
        if (setName == "all" || set->getName() == setName)
            sets.push_back(set);
    if (sets.empty())
    {
        std::string names;
        for (const VirtualRobot::GraspSetPtr& set : object->getGraspSets())
            names += (names.empty() ? "" : ", ") + set->getName();
        throw UsageError("render: --grasps: object '" + object->getName() + "' has no grasp set '" +
                         setName + "' (it has: " + (names.empty() ? std::string("none") : names) + ")");
    }
    const Eigen::Matrix4f objectPose = object->getGlobalPose();
    for (const VirtualRobot::GraspSetPtr& set : sets)
        visualization::addGraspFrames(content, *set, objectPose, 30.0);
    if (eefText.empty())
        return;
    const auto colon = eefText.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == eefText.size())
        throw UsageError("render: --eef expects ROBOT.xml:EEF, got '" + eefText + "'");
    const VirtualRobot::RobotPtr robot = VirtualRobot::RobotIO::loadRobot(eefText.substr(0, colon));
    const std::string eefName = eefText.substr(colon + 1);
    const VirtualRobot::EndEffectorPtr eef = robot->getEndEffector(eefName);
    if (!eef)
        throw UsageError("render: --eef: robot '" + robot->getName() + "' has no end effector '" + eefName + "'");
    std::size_t drawn = 0;
    for (const VirtualRobot::GraspSetPtr& set : sets)
        for (const VirtualRobot::GraspPtr& grasp : set->getGrasps())
        {
            if (drawn++ >= hands)
                return;
            visualization::addHandAtGrasp(content, *eef, *grasp, objectPose, drawOptions);
            if (!contacts)
                continue;
            const VirtualRobot::RobotPtr hand = robot->clone();
            const VirtualRobot::EndEffectorPtr closing = hand->getEndEffector(eefName);
            if (!grasp->getPreshapeName().empty())
                closing->setPreshape(grasp->getPreshapeName());
            hand->setGlobalPoseForRobotNode(closing->getTcp(), grasp->getTcpPoseGlobal(objectPose));
            const auto found = closing->closeActors(object);
            visualization::addContacts(content, found, 4.0);
            visualization::addFrictionCones(content, found, mu);
        }
}

/// What --reach and its options ask for.
struct ReachRequest
{
    std::string map;
    std::string cut; ///< "z=150"; "" -> voxels
    int minEntry = 1;
    std::string placement; ///< OBJECT.xml[:SET]
    std::vector<double> objectAt;
};

/// The map over the robot of its type among `robots` (a cut, the voxels, or the base-placement
/// heat map of a grasp set). Errors name the map file.
void addReach(visualization::DrawList& content, const std::vector<VirtualRobot::RobotPtr>& robots,
              const std::string& file, const ReachRequest& request, const visualization::DrawOptions& drawOptions)
{
    if (robots.empty())
        throw UsageError("render: --reach needs a robot or scene file (" + file + " has no robot)");
    const workspace::WorkspaceMap map = workspace::loadWorkspace(request.map);
    const std::string& type = map.info().robotType;
    VirtualRobot::RobotPtr robot;
    std::string types;
    for (const VirtualRobot::RobotPtr& r : robots)
    {
        if (!robot && r->getType() == type)
            robot = r;
        types += (types.empty() ? "'" : ", '") + r->getType() + "'";
    }
    if (!robot)
        throw UsageError(request.map + ": the map is of robot type '" + type + "', " + file + " has robot type " + types);
    Pose base = Pose::Identity();
    if (!map.info().base.empty())
    {
        const VirtualRobot::RobotNodePtr node = robot->getRobotNode(map.info().base);
        if (!node)
            throw UsageError(request.map + ": the map's base node '" + map.info().base + "' is not a node of robot " +
                             robot->getName());
        base = math::fromMatrix4f(node->getGlobalPose());
    }
    visualization::WorkspaceStyle style;
    style.minEntry = request.minEntry;
    if (!request.placement.empty())
    {
        std::string objectFile = request.placement, setName;
        const auto colon = objectFile.rfind(':');
        if (colon != std::string::npos && colon > 0 && colon + 1 < objectFile.size() &&
            objectFile.find('/', colon) == std::string::npos)
        {
            setName = objectFile.substr(colon + 1);
            objectFile = objectFile.substr(0, colon);
        }
        const VirtualRobot::ManipulationObjectPtr object = VirtualRobot::ObjectIO::loadManipulationObject(objectFile);
        if (request.objectAt.size() == 3)
        {
            Eigen::Matrix4f pose = object->getGlobalPose();
            for (int k = 0; k < 3; ++k)
                pose(k, 3) = static_cast<float>(request.objectAt[static_cast<std::size_t>(k)]);
            object->setGlobalPose(pose);
        }
        std::vector<VirtualRobot::GraspSetPtr> sets;
        for (const VirtualRobot::GraspSetPtr& set : object->getGraspSets())
            if (setName.empty() || set->getName() == setName)
                sets.push_back(set);
        if (sets.empty())
            throw UsageError("render: --placement: object '" + object->getName() + "' (" + objectFile +
                             ") has no grasp set" + (setName.empty() ? std::string() : " '" + setName + "'"));
        const auto reach = std::make_shared<VirtualRobot::Reachability>(robot);
        reach->load(request.map);
        Eigen::Vector3f minBB, maxBB;
        reach->getWorkspaceExtends(minBB, maxBB);
        VirtualRobot::WorkspaceGrid grid(minBB.x(), maxBB.x(), minBB.y(), maxBB.y(),
                                         reach->getDiscretizeParameterTranslation());
        const Eigen::Matrix4f objectPose = object->getGlobalPose();
        grid.setGridPosition(objectPose(0, 3), objectPose(1, 3));
        for (const VirtualRobot::GraspSetPtr& set : sets)
            for (const VirtualRobot::GraspPtr& grasp : set->getGrasps())
                grid.fillGridData(reach, object, grasp, robot->getRootNode());
        visualization::addSceneObject(content, *object, drawOptions);
        const visualization::WorkspaceDrawing d = visualization::addWorkspaceGridHeatMap(
            content, grid.grid(), static_cast<double>(robot->getGlobalPose()(2, 3)) + 1.0, style);
        std::cout << "base placement: " << d.cells << " candidate cells, best entry " << d.maxValue << "\n";
        return;
    }
    if (!request.cut.empty())
    {
        const std::string& c = request.cut;
        if (c.size() < 3 || c[1] != '=' || (c[0] != 'x' && c[0] != 'y' && c[0] != 'z'))
            throw UsageError("render: --reach-cut expects x=MM, y=MM or z=MM, got '" + c + "'");
        const double at = parseNumberOption("--reach-cut", c.substr(2));
        const visualization::WorkspaceDrawing d =
            visualization::addReachabilityCut(content, map, base, c[0] - 'x', at, style);
        std::cout << "reachability cut " << c << ": " << d.cells << " cells\n";
        return;
    }
    style.alpha = 0.5f;
    const visualization::WorkspaceDrawing d = visualization::addReachabilityVoxels(content, map, base, style);
    std::cout << "reachability: " << d.cells << " voxels\n";
}

/// Sets `node` = `value` on the first of `robots` that has a joint of that name.
void applyAssignment(const std::vector<VirtualRobot::RobotPtr>& robots, const std::string& node, double value)
{
    for (const VirtualRobot::RobotPtr& robot : robots)
    {
        const VirtualRobot::RobotNodePtr robotNode = robot->getRobotNode(node);
        if (!robotNode)
            continue;
        if (!robotNode->isJoint())
            throw UsageError("render: node '" + node + "' of " + robot->getName() + " is fixed; it has no joint value");
        robot->setJointValue(robotNode, static_cast<float>(value));
        return;
    }
    if (robots.empty())
        throw UsageError("render: --set " + node + ": the file has no robot");
    throw UsageError("render: no robot of the file has a node '" + node + "'");
}

} // namespace

int runRender(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string file;
    std::string output;
    std::string backendName;
    std::vector<std::pair<std::string, double>> assignments;
    visualization::DrawOptions drawOptions;
    visualization::RenderOptions renderOptions;
    std::vector<double> camera;
    std::string trajectoryName;
    std::size_t ghosts = 3;
    std::string tcpName;
    std::string graspSetName, eefText;
    std::size_t hands = 3;
    bool withContacts = false;
    double mu = 0.35;
    ReachRequest reachRequest;
    const std::vector<std::string>& rest = options.rest;
    for (std::size_t i = 0; i < rest.size(); ++i)
    {
        const std::string& a = rest[i];
        auto value = [&](const char* what) -> const std::string& {
            if (i + 1 >= rest.size())
                throw UsageError("render: " + a + " needs " + what);
            return rest[++i];
        };
        if (a == "--set")
            assignments.push_back(parseJointAssignment(value("NODE=VALUE")));
        else if (a.rfind("--set=", 0) == 0)
            assignments.push_back(parseJointAssignment(a.substr(6)));
        else if (a == "--mode")
            drawOptions.mode = parseVisualizationMode(value("full, collision or colldata"));
        else if (a == "--backend")
            backendName = value("a plugin name");
        else if (a == "--width")
            renderOptions.width = parsePixelSize(a, value("a number of pixels"));
        else if (a == "--height")
            renderOptions.height = parsePixelSize(a, value("a number of pixels"));
        else if (a == "--frames")
            drawOptions.allFrames = true;
        else if (a == "--trajectory")
            trajectoryName = value("a trajectory name");
        else if (a == "--ghosts")
            ghosts = parseGhostCount(a, value("a count"));
        else if (a == "--tcp")
            tcpName = value("a node name");
        else if (a == "--grasps")
            graspSetName = value("a grasp set name or all");
        else if (a == "--eef")
            eefText = value("ROBOT.xml:EEF");
        else if (a == "--hands")
            hands = parseGhostCount(a, value("a count"));
        else if (a == "--contacts")
            withContacts = true;
        else if (a == "--mu")
        {
            mu = parseNumberOption(a, value("a friction coefficient"), NumberRange::nonNegative());
        }
        else if (a == "--reach")
            reachRequest.map = value("a workspace map file");
        else if (a == "--reach-cut")
            reachRequest.cut = value("x=MM, y=MM or z=MM");
        else if (a == "--reach-min-entry")
            reachRequest.minEntry = parseIntegerOption<int>(a, value("an entry"), 1, 255);
        else if (a == "--placement")
            reachRequest.placement = value("OBJECT.xml[:SET]");
        else if (a == "--object-at")
        {
            reachRequest.objectAt.clear();
            for (int k = 0; k < 3; ++k)
            {
                if (i + 1 >= rest.size())
                    throw UsageError("render: --object-at needs 3 numbers (X Y Z)");
                reachRequest.objectAt.push_back(parseNumberOption(a, rest[++i]));
            }
        }
        else if (a == "-o" || a == "--output")
            output = value("a file name");
        else if (a == "--camera")
        {
            for (int k = 0; k < 6; ++k)
            {
                if (i + 1 >= rest.size())
                    throw UsageError("render: --camera needs 6 numbers (EX EY EZ CX CY CZ)");
                camera.push_back(parseNumberOption(a, rest[++i]));
            }
        }
        else if (a.rfind("-", 0) == 0)
            throw UsageError("render: unknown option '" + a + "'");
        else if (file.empty())
            file = a;
        else
            throw UsageError("render: unexpected argument '" + a + "'");
    }
    if (file.empty())
        throw UsageError("render: which file? (simox render FILE -o OUT.png)");
    if (output.empty())
        throw UsageError("render: where to? (-o OUT.png)");

    // Load and pose the content before any GL work, so file and --set mistakes come first.
    visualization::DrawList content;
    std::vector<VirtualRobot::RobotPtr> robots;
    VirtualRobot::ScenePtr scene;
    switch (detectModelFileKind(file))
    {
    case ModelFileKind::Robot:
        robots.push_back(VirtualRobot::RobotIO::loadRobot(file));
        break;
    case ModelFileKind::ManipulationObject:
    {
        const VirtualRobot::ManipulationObjectPtr object = VirtualRobot::ObjectIO::loadManipulationObject(file);
        visualization::addSceneObject(content, *object, drawOptions);
        if (!graspSetName.empty())
            addGrasps(content, object, graspSetName, eefText, hands, withContacts, mu, drawOptions);
        break;
    }
    case ModelFileKind::Obstacle:
        visualization::addSceneObject(content, *VirtualRobot::ObjectIO::loadObstacle(file), drawOptions);
        break;
    case ModelFileKind::Scene:
        scene = VirtualRobot::SceneIO::loadScene(file);
        robots = scene->getRobots();
        break;
    }
    for (const auto& [node, jointValue] : assignments)
        applyAssignment(robots, node, jointValue);
    if (!graspSetName.empty() && detectModelFileKind(file) != ModelFileKind::ManipulationObject)
        throw UsageError("render: --grasps needs a manipulation object file (" + file + " is not one)");
    if (graspSetName.empty() && (!eefText.empty() || withContacts))
        throw UsageError("render: --eef and --contacts go with --grasps");
    if (!trajectoryName.empty() && !scene)
        throw UsageError("render: --trajectory needs a scene file (" + file + " is not one)");
    if (scene && !trajectoryName.empty())
        addSceneWithTrajectory(content, *scene, trajectoryName, ghosts, tcpName, drawOptions);
    else if (scene)
        visualization::addScene(content, *scene, drawOptions);
    else
        for (const VirtualRobot::RobotPtr& robot : robots)
            visualization::addRobot(content, *robot, drawOptions);
    if (reachRequest.map.empty() && (!reachRequest.cut.empty() || reachRequest.minEntry != 1 || !reachRequest.placement.empty()))
        throw UsageError("render: --reach-cut, --reach-min-entry and --placement go with --reach MAP.bin");
    if (!reachRequest.objectAt.empty() && reachRequest.placement.empty())
        throw UsageError("render: --object-at goes with --placement");
    if (!reachRequest.placement.empty() && !reachRequest.cut.empty())
        throw UsageError("render: --placement draws the base-placement grid; it does not go with --reach-cut");
    if (!reachRequest.map.empty())
        addReach(content, robots, file, reachRequest, drawOptions);
    if (content.empty())
        throw UsageError("render: " + file + " has nothing to draw in this mode");

    const double aspect = static_cast<double>(renderOptions.width) / renderOptions.height;
    visualization::Camera view;
    if (camera.empty())
        view = visualization::frameBox(visualization::bounds(content), aspect);
    else
    {
        view = visualization::lookAt({camera[0], camera[1], camera[2]}, {camera[3], camera[4], camera[5]});
        // The scene's extent sets the far plane, so distant cameras still see it.
        const Eigen::AlignedBox3d box = visualization::bounds(content);
        const double reach = (view.eye() - box.center()).norm() + box.diagonal().norm();
        view.farPlane = std::max(view.farPlane, 2.0 * reach);
    }

    const plugin::Config config = loadToolConfig(options);
    if (backendName.empty())
        backendName = config.backend(visualization::VisualizationBackend::kPluginKind);
    // The built-in config names no visualization backend (nothing is built in); render's
    // default is osg, the backend that needs no X server.
    if (backendName.empty())
        backendName = "osg";
    plugin::PluginRegistry registry = plugin::discoverPlugins(config);
    std::shared_ptr<visualization::VisualizationBackend> backend =
        plugin::createConfigured<visualization::VisualizationBackend>(registry, config, backendName);

    // render() (guardedCall) rethrows plugin errors as exceptions made here, so they outlive the plugin.
    const visualization::Image image = backend->render(content, view, renderOptions);
    visualization::writePng(output, image);
    std::cout << "wrote " << std::filesystem::absolute(output).string() << " (" << image.width << "x" << image.height
              << ", " << backendName << ")\n";
    return 0;
}

} // namespace simox::tool
