#include <VirtualRobot/XML/ObjectIO.h>

#include "load_defaults.hpp"
#include "object_facade.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/atomic_file.hpp>
#include <simox/io/object_reader.hpp>
#include <simox/io/object_writer.hpp>

namespace VirtualRobot
{

namespace
{
using simox::io::ObjectKind;

simox::io::LoadOptions engineOptionsOf(const ObjectIO::LoadOptions& options)
{
    return xmlio::engineLoadOptions(options.strict, options.warnings, options.meshLoaders);
}

simox::io::ObjectSpec readObjectFile(const std::string& xmlFile, ObjectKind kind,
                                     const ObjectIO::LoadOptions& options)
{
    return simox::io::loadObject(xmlFile, kind, engineOptionsOf(options));
}

simox::io::ObjectSpec readObjectString(const std::string& xml, const std::string& basePath,
                                       ObjectKind kind)
{
    ObjectIO::LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return simox::io::loadObjectFromString(xml, basePath, kind, engineOptionsOf(options));
}

// `kind` decides the root tag: saveObstacle() of a manipulation object writes an obstacle.
std::string documentOf(const Obstacle& object, ObjectKind kind)
{
    simox::io::ObjectSpec spec = xmlio::describeObject(object, simox::stderrWarningSink());
    spec.kind = kind;
    return simox::io::writeObjectDocument(spec);
}

bool save(const Obstacle* object, ObjectKind kind, const std::string& xmlFile)
{
    if (!object)
        return false;
    try
    {
        simox::writeFileAtomically(xmlFile, documentOf(*object, kind));
    }
    catch (const VirtualRobotException& e)
    {
        simox::stderrWarningSink()(simox::Warning{xmlFile, 0, e.what()});
        return false;
    }
    return true;
}
} // namespace

ManipulationObjectPtr ObjectIO::loadManipulationObject(const std::string& xmlFile)
{
    LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return loadManipulationObject(xmlFile, options);
}

ManipulationObjectPtr ObjectIO::loadManipulationObject(const std::string& xmlFile,
                                                       const LoadOptions& options)
{
    return xmlio::makeManipulationObject(
        readObjectFile(xmlFile, ObjectKind::ManipulationObject, options));
}

ObstaclePtr ObjectIO::loadObstacle(const std::string& xmlFile)
{
    LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return loadObstacle(xmlFile, options);
}

ObstaclePtr ObjectIO::loadObstacle(const std::string& xmlFile, const LoadOptions& options)
{
    return xmlio::makeObstacle(readObjectFile(xmlFile, ObjectKind::Obstacle, options));
}

ManipulationObjectPtr ObjectIO::createManipulationObjectFromString(const std::string& xml,
                                                                   const std::string& basePath)
{
    return xmlio::makeManipulationObject(
        readObjectString(xml, basePath, ObjectKind::ManipulationObject));
}

ObstaclePtr ObjectIO::createObstacleFromString(const std::string& xml, const std::string& basePath)
{
    return xmlio::makeObstacle(readObjectString(xml, basePath, ObjectKind::Obstacle));
}

bool ObjectIO::saveManipulationObject(ManipulationObjectPtr object, const std::string& xmlFile)
{
    return save(object.get(), ObjectKind::ManipulationObject, xmlFile);
}

bool ObjectIO::saveObstacle(ObstaclePtr object, const std::string& xmlFile)
{
    return save(object.get(), ObjectKind::Obstacle, xmlFile);
}

std::string ObjectIO::toXML(const ManipulationObject& object)
{
    return documentOf(object, ObjectKind::ManipulationObject);
}

std::string ObjectIO::toXML(const Obstacle& object)
{
    return documentOf(object, ObjectKind::Obstacle);
}

} // namespace VirtualRobot
