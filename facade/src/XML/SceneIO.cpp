#include <VirtualRobot/XML/SceneIO.h>

#include "load_defaults.hpp"
#include "object_facade.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RobotNodeSet.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/atomic_file.hpp>
#include <simox/io/scene_reader.hpp>
#include <simox/io/scene_writer.hpp>
#include <simox/model/kinematics.hpp>

#include <algorithm>

namespace VirtualRobot
{

namespace
{
simox::io::LoadOptions engineOptionsOf(const SceneIO::LoadOptions& options)
{
    simox::io::LoadOptions engine =
        xmlio::engineLoadOptions(options.strict, options.warnings, options.meshLoaders);
    engine.robotDescription = xmlio::toEngine(options.robotDescription);
    return engine;
}

// Everything in `spec` has been checked; building the facade objects cannot fail on input.
ScenePtr buildScene(const simox::io::SceneSpec& spec)
{
    auto scene = std::make_shared<Scene>(spec.name);
    std::vector<RobotPtr> robots;
    for (const simox::io::SceneRobotSpec& r : spec.robots)
    {
        RobotPtr robot = Robot::create(r.model);
        robot->setName(r.name); // quirk 9 fixed: the scene's name is the robot's name
        robot->setGlobalPose(simox::math::toMatrix4f(r.globalPose));
        for (const simox::model::ConfigurationSpec& c : r.configurations)
        {
            std::vector<RobotConfig::Configuration> values;
            for (const auto& [node, value] : c.values)
                values.push_back({node, static_cast<float>(value)});
            auto config = std::make_shared<RobotConfig>(robot, c.name, values, c.tcp);
            scene->addRobotConfig(robot, config);
            if (c.name == r.initConfig)
                robot->setConfig(config);
        }
        scene->addRobot(robot);
        robots.push_back(robot);
    }
    for (const simox::io::ObjectSpec& o : spec.obstacles)
        scene->addObstacle(xmlio::makeObstacle(o));
    for (const simox::io::ObjectSpec& o : spec.manipulationObjects)
        scene->addManipulationObject(xmlio::makeManipulationObject(o));
    for (const simox::io::SceneObjectSetSpec& s : spec.sceneObjectSets)
    {
        auto set = std::make_shared<SceneObjectSet>(s.name);
        for (const std::string& member : s.members)
        {
            SceneObjectPtr object = scene->getObstacle(member);
            if (!object)
                object = scene->getManipulationObject(member);
            set->addSceneObject(object);
        }
        scene->addSceneObjectSet(set);
    }
    for (const simox::io::TrajectorySpec& t : spec.trajectories)
    {
        auto trajectory =
            std::make_shared<Trajectory>(robots[t.robot]->getRobotNodeSet(t.nodeSet), t.name);
        for (const Eigen::VectorXd& point : t.points)
            trajectory->addPoint(point.cast<float>());
        scene->addTrajectory(trajectory);
    }
    return scene;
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
std::vector<std::string> sceneNodeSets(const Robot& robot, const simox::WarningSink& warnings)
{
    std::vector<std::string> added;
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
            added.push_back(s.name);
    return added;
}

simox::io::SceneRobotSpec describeRobot(const Scene& scene, const RobotPtr& robot,
                                        const simox::WarningSink& warnings)
{
    simox::io::SceneRobotSpec spec;
    spec.name = robot->getName();
    spec.model = robot->modelPtr();
    for (const RobotConfigPtr& c : scene.getRobotConfigs(robot))
        spec.configurations.push_back(specOf(*c));
    // initConfig restores the current joint values: a matching configuration, or a new one.
    for (const simox::model::ConfigurationSpec& c : spec.configurations)
        if (restoresCurrentState(*robot, c))
        {
            spec.initConfig = c.name;
            break;
        }
    const simox::model::ConfigurationSpec none;
    if (spec.initConfig.empty() && !restoresCurrentState(*robot, none))
    {
        simox::model::ConfigurationSpec current = specOf(*robot->getConfig());
        current.name = uniqueName("current", spec.configurations);
        current.tcp.clear();
        spec.initConfig = current.name;
        spec.configurations.push_back(std::move(current));
    }
    spec.sceneNodeSets = sceneNodeSets(*robot, warnings);
    spec.globalPose = simox::math::fromMatrix4f(robot->getGlobalPose());
    return spec;
}

// What the engine's scene writer needs of a facade Scene; warnings in the order of the file.
simox::io::SceneSpec describeScene(const Scene& scene, const simox::WarningSink& warnings)
{
    simox::io::SceneSpec spec;
    spec.name = scene.getName();
    std::vector<RobotPtr> written; // spec.robots[i] describes written[i]
    for (const RobotPtr& robot : scene.getRobots())
    {
        if (robot->getFilename().empty())
        {
            if (warnings)
                warnings(simox::Warning{
                    "", 0,
                    "scene robot <" + robot->getName() +
                        "> was not loaded from a file and cannot be referenced: not written"});
            continue;
        }
        spec.robots.push_back(describeRobot(scene, robot, warnings));
        written.push_back(robot);
    }
    for (const ObstaclePtr& o : scene.getObstacles())
        spec.obstacles.push_back(xmlio::describeObject(*o, warnings));
    for (const ManipulationObjectPtr& o : scene.getManipulationObjects())
        spec.manipulationObjects.push_back(xmlio::describeObject(*o, warnings));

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
        simox::io::SceneObjectSetSpec setSpec{set->getName(), {}};
        for (const SceneObjectPtr& member : set->getSceneObjects())
        {
            if (isSceneObject(member))
                setSpec.members.push_back(member->getName());
            else if (warnings)
                warnings(simox::Warning{
                    "", 0,
                    "SceneObjectSet <" + set->getName() + ">: member <" + member->getName() +
                        "> is no obstacle or manipulation object of the scene: not written"});
        }
        spec.sceneObjectSets.push_back(std::move(setSpec));
    }
    for (const TrajectoryPtr& t : scene.getTrajectories())
    {
        const RobotNodeSetPtr set = t->getRobotNodeSet();
        const RobotPtr robot = set ? set->getRobot() : nullptr;
        if (!robot)
            continue;
        simox::io::TrajectorySpec trajectory;
        trajectory.name = t->getName();
        trajectory.robot = static_cast<std::size_t>(
            std::find(written.begin(), written.end(), robot) - written.begin());
        trajectory.robotType = robot->getType();
        trajectory.nodeSet = set->getName();
        trajectory.dimension = t->getDimension();
        for (unsigned int i = 0; i < t->getNumberOfPoints(); ++i)
            trajectory.points.push_back(t->getPoint(i).cast<double>());
        spec.trajectories.push_back(std::move(trajectory));
    }
    return spec;
}
} // namespace

ScenePtr SceneIO::loadScene(const std::string& xmlFile)
{
    LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return loadScene(xmlFile, options);
}

ScenePtr SceneIO::loadScene(const std::string& xmlFile, const LoadOptions& options)
{
    return buildScene(simox::io::loadScene(xmlFile, engineOptionsOf(options)));
}

ScenePtr SceneIO::createSceneFromString(const std::string& xml, const std::string& basePath)
{
    LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return createSceneFromString(xml, basePath, options);
}

ScenePtr SceneIO::createSceneFromString(const std::string& xml, const std::string& basePath,
                                        const LoadOptions& options)
{
    return buildScene(simox::io::loadSceneFromString(xml, basePath, engineOptionsOf(options)));
}

std::string SceneIO::toXML(const Scene& scene)
{
    const simox::WarningSink warnings = simox::stderrWarningSink();
    return simox::io::writeScene(describeScene(scene, warnings), warnings);
}

bool SceneIO::saveScene(ScenePtr scene, const std::string& xmlFile)
{
    if (!scene)
        return false;
    try
    {
        simox::writeFileAtomically(xmlFile, toXML(*scene));
    }
    catch (const VirtualRobotException& e)
    {
        simox::stderrWarningSink()(simox::Warning{xmlFile, 0, e.what()});
        return false;
    }
    return true;
}

} // namespace VirtualRobot
