#pragma once

#include <simox/core/diagnostics.hpp>
#include <VirtualRobot/export.h>
#include <simox/model/robot_model.hpp>

#include <memory>
#include <string>

namespace simox::geometry
{
class MeshLoaderSet;
}

namespace VirtualRobot
{

class Robot;
using RobotPtr = std::shared_ptr<Robot>;

/// Reads and writes Simox robot XML files (spec/simox-xml-format.md sections 1-4).
class SIMOX_FACADE_EXPORT RobotIO
{
public:
    /// What to load (Simox's RobotIO::RobotDescription).
    enum RobotDescription
    {
        eFull,           ///< everything
        eCollisionModel, ///< collision models; visuals are rebuilt from them
        eStructure       ///< kinematics, physics, node sets and end effectors only
    };

    /// How to load. The defaults are what the manual's one-argument call does.
    struct LoadOptions
    {
        RobotDescription description = eFull;
        /// A mesh that cannot be loaded is an error instead of a warning. The manual's calls
        /// (loadRobot(file), loadRobotModel(file)) take it from the config: [mesh-loader] strict.
        bool strict = false;
        /// Where warnings go; empty means stderr.
        simox::WarningSink warnings;
        /// Mesh loaders to use; null means the built-in STL/OBJ loaders plus the mesh-loader
        /// plugins found in the default plugin locations.
        const simox::geometry::MeshLoaderSet* meshLoaders = nullptr;
    };

    /// Loads a robot. The file name is tried as given, then below each data path.
    /// Throws VirtualRobotException (`FILE:LINE: message`) on any error; never returns null.
    static RobotPtr loadRobot(const std::string& filename, RobotDescription loadMode = eFull);
    static RobotPtr loadRobot(const std::string& filename, const LoadOptions& options);

    /// Parses a robot from a string; relative file names are resolved from `basePath`.
    static RobotPtr createRobotFromString(const std::string& xml, const std::string& basePath = "",
                                          RobotDescription loadMode = eFull);

    /// The engine-level load: the immutable model only.
    static std::shared_ptr<const simox::model::RobotModel> loadRobotModel(const std::string& filename,
                                                                          const LoadOptions& options);
    static std::shared_ptr<const simox::model::RobotModel> loadRobotModel(const std::string& filename);

    /// Writes the robot (its model and the current joint values as initial values) to
    /// `basePath/filename`, atomically (temp file + rename). Mesh files are referenced by
    /// absolute path (storeModelFiles is accepted for compatibility; files are not copied).
    /// Returns false and leaves no partial file when writing fails.
    static bool saveXML(RobotPtr robot, const std::string& filename, const std::string& basePath,
                        const std::string& modelDir = "models", bool storeEEF = true, bool storeRNS = true,
                        bool storeSensors = true, bool storeModelFiles = false);

    /// The robot as Simox XML text (what saveXML writes).
    static std::string toXML(const Robot& robot, bool storeEEF = true, bool storeRNS = true,
                             bool storeSensors = true);
};

} // namespace VirtualRobot
