#include <VirtualRobot/XML/ObjectIO.h>

#include "object_facade.hpp"
#include "object_reader.hpp"
#include "object_writer.hpp"
#include "robot_reader.hpp"

#include <VirtualRobot/ManipulationObject.h>
#include <VirtualRobot/Obstacle.h>
#include <VirtualRobot/RuntimeEnvironment.h>
#include <VirtualRobot/VirtualRobotException.h>

#include <simox/core/atomic_file.hpp>

#include <filesystem>

namespace VirtualRobot
{
namespace fs = std::filesystem;

namespace
{
xmlio::ObjectReadOptions readOptionsOf(const ObjectIO::LoadOptions& options)
{
    return {options.strict, options.warnings ? options.warnings : simox::stderrWarningSink(),
            options.meshLoaders};
}

xmlio::ObjectSpec readObjectFile(const std::string& xmlFile, xmlio::ObjectKind kind,
                                 const ObjectIO::LoadOptions& options)
{
    std::string resolved = xmlFile;
    if (!RuntimeEnvironment::getDataFileAbsolute(resolved))
        throw VirtualRobotException(xmlFile, 0,
                                    std::string("cannot open ") + xmlio::rootTagOf(kind) +
                                        " file: no such file (also searched the data paths)");
    const simox::xml::Document document = simox::xml::Document::parseFile(resolved);
    xmlio::MeshCache meshes;
    xmlio::ObjectReader reader(readOptionsOf(options), &meshes);
    xmlio::ObjectSpec object = reader.readDocument(
        document, kind, xmlio::PathContext{fs::path(resolved).parent_path().string()}, resolved);
    reader.loadMeshes(object);
    return object;
}

xmlio::ObjectSpec readObjectString(const std::string& xml, const std::string& basePath,
                                   xmlio::ObjectKind kind)
{
    const simox::xml::Document document = simox::xml::Document::parse(xml, "<string>");
    xmlio::MeshCache meshes;
    ObjectIO::LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    xmlio::ObjectReader reader(readOptionsOf(options), &meshes);
    xmlio::ObjectSpec object =
        reader.readDocument(document, kind, xmlio::PathContext{basePath}, "");
    reader.loadMeshes(object);
    return object;
}

// `kind` decides the root tag: saveObstacle() of a manipulation object writes an obstacle.
std::string documentOf(const Obstacle& object, xmlio::ObjectKind kind)
{
    xmlio::ObjectSpec spec = xmlio::describeObject(object, simox::stderrWarningSink());
    spec.kind = kind;
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + xmlio::writeObject(spec, "");
}

bool save(const Obstacle* object, xmlio::ObjectKind kind, const std::string& xmlFile)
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
        readObjectFile(xmlFile, xmlio::ObjectKind::ManipulationObject, options));
}

ObstaclePtr ObjectIO::loadObstacle(const std::string& xmlFile)
{
    LoadOptions options;
    options.strict = xmlio::defaultStrictMeshLoading();
    return loadObstacle(xmlFile, options);
}

ObstaclePtr ObjectIO::loadObstacle(const std::string& xmlFile, const LoadOptions& options)
{
    return xmlio::makeObstacle(readObjectFile(xmlFile, xmlio::ObjectKind::Obstacle, options));
}

ManipulationObjectPtr ObjectIO::createManipulationObjectFromString(const std::string& xml,
                                                                   const std::string& basePath)
{
    return xmlio::makeManipulationObject(
        readObjectString(xml, basePath, xmlio::ObjectKind::ManipulationObject));
}

ObstaclePtr ObjectIO::createObstacleFromString(const std::string& xml, const std::string& basePath)
{
    return xmlio::makeObstacle(readObjectString(xml, basePath, xmlio::ObjectKind::Obstacle));
}

bool ObjectIO::saveManipulationObject(ManipulationObjectPtr object, const std::string& xmlFile)
{
    return save(object.get(), xmlio::ObjectKind::ManipulationObject, xmlFile);
}

bool ObjectIO::saveObstacle(ObstaclePtr object, const std::string& xmlFile)
{
    return save(object.get(), xmlio::ObjectKind::Obstacle, xmlFile);
}

std::string ObjectIO::toXML(const ManipulationObject& object)
{
    return documentOf(object, xmlio::ObjectKind::ManipulationObject);
}

std::string ObjectIO::toXML(const Obstacle& object)
{
    return documentOf(object, xmlio::ObjectKind::Obstacle);
}

} // namespace VirtualRobot
