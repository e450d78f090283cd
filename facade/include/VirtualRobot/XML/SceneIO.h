#pragma once

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/XML/RobotIO.h>
#include <simox/core/diagnostics.hpp>
#include <VirtualRobot/export.h>

#include <string>

namespace simox::geometry
{
class MeshLoaderSet;
}

namespace VirtualRobot
{

/// Reads and writes Simox scene files: robots with configurations and node sets, obstacles,
/// manipulation objects, scene object sets and trajectories (spec sections 8 and 9).
class SIMOX_FACADE_EXPORT SceneIO
{
  public:
    /// How to load. The defaults are what the manual's one-argument call does.
    struct LoadOptions
    {
        /// What to load of each robot.
        RobotIO::RobotDescription robotDescription = RobotIO::eFull;
        /// A mesh that cannot be loaded is an error instead of a warning.
        bool strict = false;
        /// Where warnings go; empty means stderr.
        simox::WarningSink warnings;
        /// Mesh loaders to use; null means the built-in loaders plus the default-location plugins.
        const simox::geometry::MeshLoaderSet* meshLoaders = nullptr;
    };

    /// Loads a scene. The name is tried as given, then below each data path; the robot, object
    /// and mesh files it names resolve from the scene's folder, then from the data paths.
    /// Everything is loaded and checked before the scene is built: on any error a
    /// VirtualRobotException (`FILE:LINE: message`) is thrown and nothing is returned.
    static ScenePtr loadScene(const std::string& xmlFile);
    static ScenePtr loadScene(const std::string& xmlFile, const LoadOptions& options);
    /// Parses a scene from a string; relative file names resolve from `basePath`.
    static ScenePtr createSceneFromString(const std::string& xml, const std::string& basePath = "");
    static ScenePtr createSceneFromString(const std::string& xml, const std::string& basePath,
                                          const LoadOptions& options);

    /// Writes the scene atomically. Robots are written as links to their files, with the
    /// scene's configurations, their base pose, the node sets the robot file does not define,
    /// and an initConfig that restores the current joint values. Objects are written inline.
    /// Returns false, leaving any existing file untouched, when writing fails.
    static bool saveScene(ScenePtr scene, const std::string& xmlFile);

    /// What saveScene writes.
    static std::string toXML(const Scene& scene);
};

} // namespace VirtualRobot
