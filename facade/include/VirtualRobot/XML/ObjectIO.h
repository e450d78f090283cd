#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <simox/core/diagnostics.hpp>
#include <VirtualRobot/export.h>

#include <string>

namespace simox::geometry
{
class MeshLoaderSet;
}

namespace VirtualRobot
{

/// Reads and writes Simox object files: <ManipulationObject> (with grasp sets) and <Obstacle>
/// (spec/simox-xml-format.md sections 6 and 7).
class SIMOX_FACADE_EXPORT ObjectIO
{
  public:
    /// How to load. The defaults are what the manual's one-argument calls do.
    struct LoadOptions
    {
        /// A mesh that cannot be loaded is an error instead of a warning.
        bool strict = false;
        /// Where warnings go; empty means stderr.
        simox::WarningSink warnings;
        /// Mesh loaders to use; null means the built-in loaders plus the default-location plugins.
        const simox::geometry::MeshLoaderSet* meshLoaders = nullptr;
    };

    /// Loads a <ManipulationObject> file. The name is tried as given, then below each data path;
    /// relative names inside resolve from the file's folder, then from the data paths.
    /// Throws VirtualRobotException (`FILE:LINE: message`) on any error; never returns null.
    static ManipulationObjectPtr loadManipulationObject(const std::string& xmlFile);
    static ManipulationObjectPtr loadManipulationObject(const std::string& xmlFile,
                                                        const LoadOptions& options);
    /// Loads an <Obstacle> file (same rules).
    static ObstaclePtr loadObstacle(const std::string& xmlFile);
    static ObstaclePtr loadObstacle(const std::string& xmlFile, const LoadOptions& options);

    /// Parses an object from a string; relative file names resolve from `basePath`.
    static ManipulationObjectPtr
    createManipulationObjectFromString(const std::string& xml, const std::string& basePath = "");
    static ObstaclePtr createObstacleFromString(const std::string& xml,
                                                const std::string& basePath = "");

    /// Writes the object (geometry as file references, physics, global pose, grasp sets)
    /// atomically. Returns false, leaving any existing file untouched, when writing fails.
    static bool saveManipulationObject(ManipulationObjectPtr object, const std::string& xmlFile);
    static bool saveObstacle(ObstaclePtr object, const std::string& xmlFile);

    /// What the save functions write.
    static std::string toXML(const ManipulationObject& object);
    static std::string toXML(const Obstacle& object);
};

} // namespace VirtualRobot
