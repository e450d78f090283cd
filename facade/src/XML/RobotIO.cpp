#include <VirtualRobot/XML/RobotIO.h>

#include "robot_reader.hpp"
#include "robot_writer.hpp"

#include <VirtualRobot/Robot.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/atomic_file.hpp>

#include <filesystem>

namespace VirtualRobot
{
namespace fs = std::filesystem;

namespace
{
simox::WarningSink sinkOf(const RobotIO::LoadOptions& options)
{
    return options.warnings ? options.warnings : simox::stderrWarningSink();
}
} // namespace

std::shared_ptr<const simox::model::RobotModel> RobotIO::loadRobotModel(const std::string& filename,
                                                                        const LoadOptions& options)
{
    std::string resolved = filename;
    if (!RuntimeEnvironment::getDataFileAbsolute(resolved))
        throw VirtualRobotException(filename, 0, "cannot open robot file: no such file (also searched the data paths)");
    const simox::xml::Document document = simox::xml::Document::parseFile(resolved);
    xmlio::RobotReader reader(options, sinkOf(options));
    return reader.read(document, fs::path(resolved).parent_path().string(), resolved);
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
    const simox::xml::Document document = simox::xml::Document::parse(xml, "<string>");
    xmlio::RobotReader reader(options, sinkOf(options));
    return Robot::create(reader.read(document, basePath, ""));
}

std::string RobotIO::toXML(const Robot& robot, bool storeEEF, bool storeRNS, bool storeSensors)
{
    return xmlio::writeRobot(robot.model(), robot.data(), {storeEEF, storeRNS, storeSensors});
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
