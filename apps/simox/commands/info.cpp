// simox info FILE [--json]: a summary of a robot, object, obstacle or scene file.
#include "command_line.hpp"
#include "commands.hpp"
#include "model_files.hpp"

#include <VirtualRobot/CollisionDetection/CollisionModel.h>
#include <VirtualRobot/Grasping/GraspSet.h>
#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/XML/ObjectIO.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <VirtualRobot/XML/SceneIO.h>

#include <simox/model/robot_model.hpp>

#include "json_output.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace simox::tool
{
namespace
{
using nlohmann::json;

constexpr const char* kHelp = R"(usage: simox info FILE [--data-path DIR] [--json]

Summarises a Simox robot, manipulation object, obstacle or scene file: nodes, joints with their
limits, node sets, end effectors, grasp sets, scene contents. JSON keys: kind ("robot" |
"object" | "obstacle" | "scene"), type, name, nodes (count), joints (count), node_sets (names),
end_effectors (names), plus details (joint_list, grasp_sets, robots, obstacles, objects, ...).
)";

json robotJson(const VirtualRobot::Robot& robot)
{
    const model::RobotModel& m = robot.model();
    json j{{"kind", "robot"}, {"type", m.type()}, {"name", robot.getName()}, {"file", m.filename()},
           {"nodes", m.numberOfNodes()}, {"joints", m.numberOfJoints()}, {"nq", m.nq()}, {"nv", m.nv()},
           {"root", m.node(m.root()).name}};
    json joints = json::array();
    for (model::NodeIndex n : m.jointNodes())
    {
        const model::Node& node = m.node(n);
        joints.push_back({{"name", node.name},
                          {"type", model::toString(node.joint.type)},
                          {"lo", node.joint.limits.lo},
                          {"hi", node.joint.limits.hi},
                          {"limitless", node.joint.limits.limitless},
                          {"unit", node.joint.type == model::JointType::Prismatic ? "mm" : "rad"}});
    }
    j["joint_list"] = joints;
    j["node_sets"] = json::array();
    json sets = json::array();
    for (const model::NodeSetSpec& s : m.nodeSets())
    {
        j["node_sets"].push_back(s.name);
        json nodes = json::array();
        for (model::NodeIndex n : s.nodes)
            nodes.push_back(m.node(n).name);
        json configurations = json::array();
        for (const model::ConfigurationSpec& c : s.configurations)
            configurations.push_back(c.name);
        sets.push_back({{"name", s.name},
                        {"nodes", nodes},
                        {"kinematic_root", m.node(s.kinematicRoot).name},
                        {"tcp", s.tcp == model::kNoIndex ? json() : json(m.node(s.tcp).name)},
                        {"configurations", configurations}});
    }
    j["node_set_list"] = sets;
    j["end_effectors"] = json::array();
    json eefs = json::array();
    for (const model::EndEffectorSpec& e : m.endEffectors())
    {
        j["end_effectors"].push_back(e.name);
        json actors = json::array(), preshapes = json::array();
        for (const model::ActorSpec& a : e.actors)
            actors.push_back(a.name);
        for (const model::ConfigurationSpec& p : e.preshapes)
            preshapes.push_back(p.name);
        eefs.push_back({{"name", e.name},
                        {"base", m.node(e.base).name},
                        {"tcp", m.node(e.tcp).name},
                        {"gcp", m.node(e.gcp).name},
                        {"actors", actors},
                        {"preshapes", preshapes}});
    }
    j["end_effector_list"] = eefs;
    json sensors = json::array();
    for (const model::SensorSpec& s : m.sensors())
        sensors.push_back({{"name", s.name}, {"type", model::toString(s.type)}, {"node", m.node(s.node).name}});
    j["sensors"] = sensors;
    return j;
}

json graspSetsJson(const VirtualRobot::ManipulationObject& object)
{
    json sets = json::array();
    for (const VirtualRobot::GraspSetPtr& gs : object.getGraspSets())
        sets.push_back({{"name", gs->getName()},
                        {"robot_type", gs->getRobotType()},
                        {"end_effector", gs->getEndEffector()},
                        {"grasps", gs->getSize()}});
    return sets;
}

json objectJson(const VirtualRobot::Obstacle& object, const char* kind)
{
    json j{{"kind", kind}, {"type", kind}, {"name", object.getName()}, {"nodes", 0}, {"joints", 0},
           {"node_sets", json::array()}, {"end_effectors", json::array()}};
    if (const auto* m = dynamic_cast<const VirtualRobot::ManipulationObject*>(&object))
        j["grasp_sets"] = graspSetsJson(*m);
    const auto col = object.getCollisionModel();
    j["collision_triangles"] = col && col->getTriMeshModel() ? col->getTriMeshModel()->numberOfTriangles() : 0;
    return j;
}

json sceneJson(const VirtualRobot::Scene& scene)
{
    json j{{"kind", "scene"}, {"type", "scene"}, {"name", scene.getName()}, {"node_sets", json::array()},
           {"end_effectors", json::array()}};
    std::size_t nodes = 0;
    int joints = 0;
    json robots = json::array();
    for (const VirtualRobot::RobotPtr& r : scene.getRobots())
    {
        nodes += r->model().numberOfNodes();
        joints += r->model().numberOfJoints();
        json configs = json::array();
        for (const VirtualRobot::RobotConfigPtr& c : scene.getRobotConfigs(r))
            configs.push_back(c->getName());
        robots.push_back({{"name", r->getName()}, {"type", r->getType()}, {"configurations", configs}});
        for (const model::NodeSetSpec& s : r->model().nodeSets())
            j["node_sets"].push_back(s.name);
        for (const model::EndEffectorSpec& e : r->model().endEffectors())
            j["end_effectors"].push_back(e.name);
    }
    j["nodes"] = nodes;
    j["joints"] = joints;
    j["robots"] = robots;
    json obstacles = json::array(), objects = json::array(), sets = json::array(), trajectories = json::array();
    for (const VirtualRobot::ObstaclePtr& o : scene.getObstacles())
        obstacles.push_back(o->getName());
    for (const VirtualRobot::ManipulationObjectPtr& o : scene.getManipulationObjects())
        objects.push_back({{"name", o->getName()}, {"grasp_sets", graspSetsJson(*o)}});
    for (const VirtualRobot::SceneObjectSetPtr& s : scene.getSceneObjectSets())
        sets.push_back({{"name", s->getName()}, {"size", s->getSize()}});
    for (const VirtualRobot::TrajectoryPtr& t : scene.getTrajectories())
        trajectories.push_back({{"name", t->getName()}, {"points", t->getNumberOfPoints()}});
    j["obstacles"] = obstacles;
    j["manipulation_objects"] = objects;
    j["scene_object_sets"] = sets;
    j["trajectories"] = trajectories;
    return j;
}

void printNames(const char* label, const json& names)
{
    std::cout << label << ":";
    if (names.empty())
        std::cout << " -";
    for (const json& n : names)
        std::cout << " '" << (n.is_string() ? n.get<std::string>() : n.at("name").get<std::string>()) << "'";
    std::cout << '\n';
}

void printText(const json& j)
{
    std::cout << j.at("kind").get<std::string>() << " '" << j.at("name").get<std::string>() << "'";
    if (j.at("kind") == "robot")
        std::cout << " of type '" << j.at("type").get<std::string>() << "'";
    std::cout << '\n';
    if (j.contains("joint_list"))
    {
        std::cout << "nodes: " << j.at("nodes") << ", joints: " << j.at("joints") << ", root: '"
                  << j.at("root").get<std::string>() << "'\n";
        for (const json& joint : j.at("joint_list"))
            std::cout << "  joint " << joint.at("name").get<std::string>() << " ("
                      << joint.at("type").get<std::string>() << ") [" << joint.at("lo").get<double>() << ", "
                      << joint.at("hi").get<double>() << "] " << joint.at("unit").get<std::string>()
                      << (joint.at("limitless").get<bool>() ? " limitless" : "") << '\n';
    }
    printNames("node sets", j.at("node_sets"));
    printNames("end effectors", j.at("end_effectors"));
    for (const char* key : {"robots", "obstacles", "manipulation_objects", "scene_object_sets", "trajectories"})
        if (j.contains(key))
            printNames(key, j.at(key));
    if (j.contains("grasp_sets"))
        for (const json& gs : j.at("grasp_sets"))
            std::cout << "grasp set '" << gs.at("name").get<std::string>() << "' for "
                      << gs.at("robot_type").get<std::string>() << " / " << gs.at("end_effector").get<std::string>()
                      << ": " << gs.at("grasps") << " grasps\n";
}

} // namespace

int runInfo(int argc, char** argv)
{
    CommonOptions options = parseCommonOptions(argc, argv);
    if (options.help)
    {
        std::cout << kHelp;
        return 0;
    }
    takeDataPaths(options.rest);
    rejectUnknownOptions(options.rest, "info");
    if (options.rest.size() != 1)
        throw UsageError(options.rest.empty() ? "info: which file? (simox info FILE)"
                                              : "info: unexpected argument '" + options.rest[1] + "'");
    const std::string& file = options.rest.front();
    json j;
    switch (detectModelFileKind(file))
    {
    case ModelFileKind::Robot:
        j = robotJson(*VirtualRobot::RobotIO::loadRobot(file, VirtualRobot::RobotIO::eStructure));
        break;
    case ModelFileKind::ManipulationObject:
        j = objectJson(*VirtualRobot::ObjectIO::loadManipulationObject(file), "object");
        break;
    case ModelFileKind::Obstacle:
        j = objectJson(*VirtualRobot::ObjectIO::loadObstacle(file), "obstacle");
        break;
    case ModelFileKind::Scene:
        j = sceneJson(*VirtualRobot::SceneIO::loadScene(file));
        break;
    }
    if (options.json)
        std::cout << jsonText(j) << '\n';
    else
        printText(j);
    return 0;
}

} // namespace simox::tool
