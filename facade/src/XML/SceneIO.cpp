#include <VirtualRobot/XML/SceneIO.h>

#include "object_facade.hpp"
#include "robot_reader.hpp"
#include "scene_reader.hpp"
#include "scene_writer.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RobotConfig.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/Scene.h>
#include <VirtualRobot/SceneObjectSet.h>
#include <VirtualRobot/Trajectory.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/atomic_file.hpp>

#include <filesystem>

namespace VirtualRobot
{
namespace fs = std::filesystem;

namespace
{
xmlio::SceneReadOptions readOptionsOf(const SceneIO::LoadOptions& options)
{
    return {options.robotDescription, options.strict,
            options.warnings ? options.warnings : simox::stderrWarningSink(), options.meshLoaders};
}

// Everything in `spec` has been checked; building the facade objects cannot fail on input.
ScenePtr buildScene(const xmlio::SceneSpec& spec)
{
    auto scene = std::make_shared<Scene>(spec.name);
    std::vector<RobotPtr> robots;
    for (const xmlio::SceneRobotSpec& r : spec.robots)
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
    for (const xmlio::ObjectSpec& o : spec.obstacles)
        scene->addObstacle(xmlio::makeObstacle(o));
    for (const xmlio::ObjectSpec& o : spec.manipulationObjects)
        scene->addManipulationObject(xmlio::makeManipulationObject(o));
    for (const xmlio::SceneObjectSetSpec& s : spec.sceneObjectSets)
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
    for (const xmlio::TrajectorySpec& t : spec.trajectories)
    {
        auto trajectory =
            std::make_shared<Trajectory>(robots[t.robot]->getRobotNodeSet(t.nodeSet), t.name);
        for (const Eigen::VectorXd& point : t.points)
            trajectory->addPoint(point.cast<float>());
        scene->addTrajectory(trajectory);
    }
    return scene;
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
    std::string resolved = xmlFile;
    if (!RuntimeEnvironment::getDataFileAbsolute(resolved))
        throw VirtualRobotException(
            xmlFile, 0, "cannot open scene file: no such file (also searched the data paths)");
    const simox::xml::Document document = simox::xml::Document::parseFile(resolved);
    return buildScene(
        xmlio::readScene(document, xmlio::PathContext{fs::path(resolved).parent_path().string()},
                         readOptionsOf(options)));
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
    const simox::xml::Document document = simox::xml::Document::parse(xml, "<string>");
    return buildScene(
        xmlio::readScene(document, xmlio::PathContext{basePath}, readOptionsOf(options)));
}

std::string SceneIO::toXML(const Scene& scene)
{
    return xmlio::writeScene(scene, simox::stderrWarningSink());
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
