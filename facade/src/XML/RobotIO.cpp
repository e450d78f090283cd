#include <VirtualRobot/XML/RobotIO.h>

#include "load_defaults.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/atomic_file.hpp>
#include <simox/io/robot_reader.hpp>
#include <simox/io/robot_writer.hpp>

#include <filesystem>

namespace VirtualRobot
{
namespace fs = std::filesystem;

namespace
{
simox::io::LoadOptions engineOptionsOf(const RobotIO::LoadOptions& options)
{
    simox::io::LoadOptions engine = xmlio::engineLoadOptions(
        options.strict, options.warnings, options.meshLoaders, options.description != RobotIO::eStructure);
    engine.robotDescription = xmlio::toEngine(options.description);
    return engine;
}
} // namespace

std::shared_ptr<const simox::model::RobotModel> RobotIO::loadRobotModel(const std::string& filename,
                                                                        const LoadOptions& options)
{
    return simox::io::loadRobotModel(filename, engineOptionsOf(options));
}

std::shared_ptr<const simox::model::RobotModel> RobotIO::loadRobotModel(const std::string& filename)
{
    LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return loadRobotModel(filename, options);
}

RobotPtr RobotIO::loadRobot(const std::string& filename, const LoadOptions& options)
{
    return Robot::create(loadRobotModel(filename, options));
}

RobotPtr RobotIO::loadRobot(const std::string& filename, RobotDescription loadMode)
{
    LoadOptions options;
    options.description = loadMode;
    options.strict = xmlio::defaultStrictMeshLoading();
    return loadRobot(filename, options);
}

RobotPtr RobotIO::createRobotFromString(const std::string& xml, const std::string& basePath,
                                       RobotDescription loadMode)
{
    LoadOptions options;
    options.description = loadMode;
    options.strict = xmlio::defaultStrictMeshLoading();
    return Robot::create(simox::io::loadRobotModelFromString(xml, basePath, engineOptionsOf(options)));
}

std::string RobotIO::toXML(const Robot& robot, bool storeEEF, bool storeRNS, bool storeSensors)
{
    simox::io::RobotWriteOptions options;
    options.endEffectors = storeEEF;
    options.nodeSets = storeRNS;
    options.sensors = storeSensors;
    return simox::io::writeRobot(robot.model(), robot.data(), options);
}

bool RobotIO::saveXML(RobotPtr robot, const std::string& filename, const std::string& basePath,
                      const std::string& /*modelDir*/, bool storeEEF, bool storeRNS, bool storeSensors,
                      bool /*storeModelFiles*/)
{
    if (!robot)
        return false;
    const std::string path = basePath.empty() ? filename : (fs::path(basePath) / filename).string();
    try
    {
        simox::writeFileAtomically(path, toXML(*robot, storeEEF, storeRNS, storeSensors));
    }
    catch (const VirtualRobotException& e)
    {
        simox::stderrWarningSink()(simox::Warning{path, 0, e.what()});
        return false;
    }
    return true;
}

} // namespace VirtualRobot
