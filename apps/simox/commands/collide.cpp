// simox collide FILE [--set NODE=V ...] [--backend NAME] [--distance] [--json]: the colliding pairs
// and the minimum distance of a robot (self-collision) or a scene, through the collision world.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"
#include "option_values.hpp"

#include <VirtualRobot/CollisionDetection/CollisionChecker.h>
#include <VirtualRobot/CollisionDetection/SceneCollisionWorld.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/collision/collision_world.hpp>
#include <simox/model/kinematics.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <iomanip>
#include <iostream>

namespace simox::tool
{
namespace
{

constexpr const char* kHelp =
    R"(usage: simox collide FILE [--set NODE=VALUE ...] [--backend NAME] [--distance]
                     [--data-path DIR] [--config FILE] [--json]

Checks a robot (its self-collision) or a scene (its first robot against itself, the obstacles,
the other robots and the objects; objects against everything) for collisions through the
collision world: every pair that is not allowed (adjacent links, the file's IgnoreCollision
lists, bodies that cannot move relative to each other). --set gives the robot's joint values
(radians or mm, clamped to the limits). --distance also computes the minimum distance over the
checked pairs and its witness points. --backend picks the collision backend (default: the
config's [collision] backend, else pqp).

Exit status: 0 free, 1 in collision, 2 bad input. --json prints {"in_collision", "pairs":
[[A, B], ...], "min_distance_mm" (null without --distance or without pairs), "witness": {"pair",
"first", "second"} (mm), "checked_pairs", "backend"}.
)";

bool plainName(const std::string& name)
{
    if (name.empty())
        return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
            return false;
    return true;
}

nlohmann::json point(const Eigen::Vector3d& p)
{
    return nlohmann::json::array({p.x(), p.y(), p.z()});
}

} // namespace

int runCollide(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    std::string file, backendName;
    bool withDistance = false;
    std::vector<std::pair<std::string, double>> assignments;
    for (std::size_t i = 0; i < options.rest.size(); ++i)
    {
        const std::string& a = options.rest[i];
        auto value = [&](const char* what) -> std::string
        {
            if (i + 1 >= options.rest.size())
                throw UsageError("collide: " + a + " needs " + what);
            return options.rest[++i];
        };
        if (a == "--set")
            assignments.push_back(parseJointAssignment(value("NODE=VALUE")));
        else if (a.rfind("--set=", 0) == 0)
            assignments.push_back(parseJointAssignment(a.substr(6)));
        else if (a == "--backend")
            backendName = value("a collision backend name");
        else if (a.rfind("--backend=", 0) == 0)
            backendName = a.substr(10);
        else if (a == "--distance")
            withDistance = true;
        else if (a.rfind("--", 0) == 0)
            throw UsageError("collide: unknown option '" + a + "'");
        else if (file.empty())
            file = a;
        else
            throw UsageError("collide: unexpected argument '" + a + "'");
    }
    if (file.empty())
        throw UsageError("collide: which robot or scene? (simox collide FILE)");
    if (!backendName.empty() && !plainName(backendName))
        throw UsageError("collide: '" + backendName + "' is not a backend name");

    plugin::Config config = loadToolConfig(options);
    if (!backendName.empty())
        config.mergeText("[collision]\nbackend = \"" + backendName + "\"\n", "--backend");
    const VirtualRobot::CollisionCheckerPtr checker =
        VirtualRobot::CollisionChecker::fromConfig(config);

    VirtualRobot::RobotPtr robot;
    VirtualRobot::ScenePtr scene;
    collision::CollisionWorldPtr world;
    const ModelFileKind kind = detectModelFileKind(file);
    if (kind == ModelFileKind::Robot)
        robot = VirtualRobot::RobotIO::loadRobot(file, VirtualRobot::RobotIO::eCollisionModel);
    else if (kind == ModelFileKind::Scene)
    {
        scene = VirtualRobot::SceneIO::loadScene(file);
        if (!scene->getRobots().empty())
            robot = scene->getRobots().front();
    }
    else
        throw UsageError("collide: " + file + " is an object file; give a robot or a scene");
    if (!assignments.empty() && !robot)
        throw UsageError("collide: --set needs a robot, and " + file + " has none");
    for (const auto& [name, value] : assignments)
    {
        const model::NodeIndex node = robot->model().findNode(name);
        if (node == model::kNoIndex)
            throw UsageError("collide: the robot has no node '" + name + "'");
        if (robot->model().node(node).jointIndex == model::kNoIndex)
            throw UsageError("collide: node '" + name + "' is fixed; it has no joint value");
        model::setJointValue(robot->model(), robot->data(), node, value);
    }
    world = scene ? VirtualRobot::buildCollisionWorld(*scene, checker->getBackend())
                  : VirtualRobot::buildCollisionWorld(*robot, checker->getBackend());
    const model::RobotData data = robot ? robot->data() : model::RobotData();

    collision::WorldCollisionRequest request;
    request.stopAtFirst = false;
    const collision::WorldCollisionResult hits = world->collide(data, request);
    collision::WorldDistanceResult nearest;
    if (withDistance)
        nearest = world->distance(data);

    auto name = [&](collision::BodyIndex body) { return world->body(body).name; };
    if (options.json)
    {
        nlohmann::json pairs = nlohmann::json::array();
        for (const collision::BodyPair& pair : hits.pairs)
            pairs.push_back({name(pair.first), name(pair.second)});
        nlohmann::json out{{"in_collision", hits.collision},
                           {"pairs", pairs},
                           {"checked_pairs", world->allPairs().size()},
                           {"backend", world->backend().name()},
                           {"min_distance_mm", nullptr},
                           {"witness", nullptr}};
        if (nearest.found())
        {
            out["min_distance_mm"] = nearest.distance;
            out["witness"] = {{"pair", {name(nearest.pair.first), name(nearest.pair.second)}},
                              {"first", point(nearest.pointOnFirst)},
                              {"second", point(nearest.pointOnSecond)}};
        }
        std::cout << jsonText(out) << '\n';
    }
    else
    {
        std::cout << (hits.collision
                          ? "in collision: " + std::to_string(hits.pairs.size()) + " pair(s)"
                          : std::string("collision-free"))
                  << " (" << world->allPairs().size() << " pairs checked, "
                  << world->backend().name() << ")\n";
        for (const collision::BodyPair& pair : hits.pairs)
            std::cout << "  " << name(pair.first) << "  <->  " << name(pair.second) << '\n';
        if (withDistance)
        {
            if (nearest.found())
                std::cout << std::fixed << std::setprecision(3)
                          << "minimum distance: " << nearest.distance << " mm between "
                          << name(nearest.pair.first) << " and " << name(nearest.pair.second)
                          << " (at " << nearest.pointOnFirst.transpose() << " and "
                          << nearest.pointOnSecond.transpose() << ")\n";
            else
                std::cout << "minimum distance: no pair to measure\n";
        }
    }
    return hits.collision ? 1 : 0;
}

} // namespace simox::tool
