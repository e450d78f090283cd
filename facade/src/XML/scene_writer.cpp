#include "scene_writer.hpp"

#include "object_facade.hpp"
#include "object_writer.hpp"
#include "robot_writer.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>
#include <VirtualRobot/XML/RobotIO.h>

#include <simox/model/kinematics.hpp>

#include <algorithm>
#include <sstream>

namespace VirtualRobot::xmlio
{

namespace
{
const std::string kIn1 = "    ", kIn2 = "        ", kIn3 = "            ";

std::string attribute(const std::string& name, const std::string& value)
{
    return " " + name + "=\"" + xmlEscape(value) + "\"";
}

simox::model::ConfigurationSpec specOf(const RobotConfig& config)
{
    simox::model::ConfigurationSpec spec;
    spec.name = config.getName();
    spec.tcp = config.getTCPName();
    for (const std::string& node : config.getNodeNames())
        spec.values.emplace_back(node, config.getConfig(node));
    return spec;
}

/// True when loading the robot and applying `config` gives exactly the robot's current joint
/// values.
bool restoresCurrentState(const Robot& robot, const simox::model::ConfigurationSpec& config)
{
    const simox::model::RobotModel& model = robot.model();
    simox::model::RobotData fresh(model);
    for (const auto& [node, value] : config.values)
        if (const simox::model::NodeIndex i = model.findNode(node); i != simox::model::kNoIndex)
            simox::model::setJointValue(model, fresh, i, static_cast<float>(value));
    return fresh.q.size() == robot.data().q.size() &&
           (fresh.q - robot.data().q).cwiseAbs().maxCoeff() <= 1e-6;
}

std::string uniqueName(const std::string& base,
                       const std::vector<simox::model::ConfigurationSpec>& taken)
{
    std::string name = base;
    for (int i = 1;
         std::any_of(taken.begin(), taken.end(), [&](const auto& c) { return c.name == name; });
         ++i)
        name = base + "_" + std::to_string(i);
    return name;
}

/// The node sets of the robot that its file does not define (the scene added them).
std::vector<const simox::model::NodeSetSpec*> sceneNodeSets(const Robot& robot,
                                                            const simox::WarningSink& warnings)
{
    std::vector<const simox::model::NodeSetSpec*> added;
    std::shared_ptr<const simox::model::RobotModel> fileModel;
    try
    {
        RobotIO::LoadOptions options;
        options.description = RobotIO::eStructure;
        options.warnings = [](const simox::Warning&) {
        }; // its warnings were shown when it was loaded
        fileModel = RobotIO::loadRobotModel(robot.getFilename(), options);
    }
    catch (const VirtualRobotException& e)
    {
        if (warnings)
            warnings(simox::Warning{robot.getFilename(), 0,
                                    "cannot reread the robot file to tell its node sets from the "
                                    "scene's, writing all: " +
                                        std::string(e.what())});
    }
    for (const simox::model::NodeSetSpec& s : robot.model().nodeSets())
        if (!fileModel || !fileModel->findNodeSet(s.name))
            added.push_back(&s);
    return added;
}

void writeRobot(std::ostringstream& out, const Scene& scene, const RobotPtr& robot,
                const simox::WarningSink& warnings)
{
    if (robot->getFilename().empty())
    {
        if (warnings)
            warnings(simox::Warning{
                "", 0,
                "scene robot <" + robot->getName() +
                    "> was not loaded from a file and cannot be referenced: not written"});
        return;
    }
    std::vector<simox::model::ConfigurationSpec> configs;
    for (const RobotConfigPtr& c : scene.getRobotConfigs(robot))
        configs.push_back(specOf(*c));
    // initConfig restores the current joint values: a matching configuration, or a new one.
    std::string initConfig;
    for (const simox::model::ConfigurationSpec& c : configs)
        if (restoresCurrentState(*robot, c))
        {
            initConfig = c.name;
            break;
        }
    const simox::model::ConfigurationSpec none;
    if (initConfig.empty() && !restoresCurrentState(*robot, none))
    {
        simox::model::ConfigurationSpec current = specOf(*robot->getConfig());
        current.name = uniqueName("current", configs);
        current.tcp.clear();
        initConfig = current.name;
        configs.push_back(std::move(current));
    }

    const simox::model::RobotModel& model = robot->model();
    out << kIn1 << "<Robot" << attribute("name", robot->getName());
    if (!initConfig.empty())
        out << attribute("initConfig", initConfig);
    out << ">\n" << kIn2 << "<File>" << xmlEscape(robot->getFilename()) << "</File>\n";
    for (const simox::model::ConfigurationSpec& c : configs)
        out << configurationXml(c, "Configuration", kIn2);
    for (const simox::model::NodeSetSpec* s : sceneNodeSets(*robot, warnings))
    {
        out << kIn2 << "<RobotNodeSet" << attribute("name", s->name)
            << attribute("kinematicRoot", model.node(s->kinematicRoot).name);
        if (s->tcp != simox::model::kNoIndex)
            out << attribute("tcp", model.node(s->tcp).name);
        out << ">\n";
        for (simox::model::NodeIndex n : s->nodes)
            out << kIn3 << "<Node" << attribute("name", model.node(n).name) << "/>\n";
        out << kIn2 << "</RobotNodeSet>\n";
    }
    const simox::Pose base = simox::math::fromMatrix4f(robot->getGlobalPose());
    if (base.matrix() != Eigen::Matrix4d::Identity())
        out << kIn2 << "<GlobalPose>\n" << matrix4x4Xml(base, kIn3) << kIn2 << "</GlobalPose>\n";
    out << kIn1 << "</Robot>\n";
}
} // namespace

std::string writeScene(const Scene& scene, const simox::WarningSink& warnings)
{
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out << "<Scene" << attribute("name", scene.getName()) << ">\n";
    for (const RobotPtr& robot : scene.getRobots())
        writeRobot(out, scene, robot, warnings);
    for (const ObstaclePtr& o : scene.getObstacles())
    {
        ObjectSpec spec = describeObject(*o, warnings);
        spec.kind = ObjectKind::Obstacle;
        out << writeObject(spec, kIn1);
    }
    for (const ManipulationObjectPtr& o : scene.getManipulationObjects())
        out << writeObject(describeObject(*o, warnings), kIn1);

    auto isSceneObject = [&](const SceneObjectPtr& member)
    {
        const auto& obstacles = scene.getObstacles();
        const auto& objects = scene.getManipulationObjects();
        return std::any_of(obstacles.begin(), obstacles.end(),
                           [&](const auto& o) { return o == member; }) ||
               std::any_of(objects.begin(), objects.end(),
                           [&](const auto& o) { return o == member; });
    };
    for (const SceneObjectSetPtr& set : scene.getSceneObjectSets())
    {
        out << kIn1 << "<SceneObjectSet" << attribute("name", set->getName()) << ">\n";
        for (const SceneObjectPtr& member : set->getSceneObjects())
        {
            if (isSceneObject(member))
                out << kIn2 << "<SceneObject" << attribute("name", member->getName()) << "/>\n";
            else if (warnings)
                warnings(simox::Warning{
                    "", 0,
                    "SceneObjectSet <" + set->getName() + ">: member <" + member->getName() +
                        "> is no obstacle or manipulation object of the scene: not written"});
        }
        out << kIn1 << "</SceneObjectSet>\n";
    }
    for (const TrajectoryPtr& t : scene.getTrajectories())
    {
        const RobotNodeSetPtr set = t->getRobotNodeSet();
        const RobotPtr robot = set ? set->getRobot() : nullptr;
        if (!robot)
            continue;
        out << kIn1 << "<Trajectory" << attribute("Robot", robot->getType())
            << attribute("RobotNodeSet", set->getName()) << attribute("name", t->getName())
            << attribute("dim", std::to_string(t->getDimension())) << ">\n";
        for (unsigned int i = 0; i < t->getNumberOfPoints(); ++i)
        {
            out << kIn2 << "<Point" << attribute("id", std::to_string(i)) << ">";
            const Eigen::VectorXf& p = t->getPoint(i);
            for (Eigen::Index k = 0; k < p.size(); ++k)
                out << "<c" << attribute("value", formatNumber(p[k])) << "/>";
            out << "</Point>\n";
        }
        out << kIn1 << "</Trajectory>\n";
    }
    out << "</Scene>\n";
    return out.str();
}

} // namespace VirtualRobot::xmlio
