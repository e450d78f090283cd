#pragma once
// What the Simox XML readers (robots, objects, scenes) take from outside the file: the
// readers read no global state, so everything they depend on is here.

#include <simox/core/diagnostics.hpp>
#include <simox/core/export.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace simox::geometry
{
class MeshLoaderSet;
}

namespace simox::io
{

/// How much of a robot to load (Simox's RobotIO::RobotDescription).
enum class RobotDescription
{
    Full,           ///< everything
    CollisionModel, ///< collision models; visuals are rebuilt from them
    Structure       ///< kinematics, physics, node sets and end effectors only, no meshes
};

struct LoadOptions
{
    /// Folders searched in order for a file name that exists neither as given nor relative to
    /// the file naming it (the facade passes RuntimeEnvironment's data paths).
    std::vector<std::filesystem::path> dataPaths;
    /// What to load of a robot (a robot file, or each robot of a scene); objects ignore it.
    RobotDescription robotDescription = RobotDescription::Full;
    /// A mesh that cannot be loaded is an error instead of a warning.
    bool strict = false;
    /// Where warnings go; empty means stderr.
    WarningSink warnings;
    /// Mesh loaders to use (must outlive the load); null means the built-in STL/OBJ loaders.
    const geometry::MeshLoaderSet* meshLoaders = nullptr;
    /// `package://NAME/...` in URDF and MJCF files (docs/file-formats.md): NAME -> its folder,
    /// tried first (`simox --package NAME=DIR`).
    std::vector<std::pair<std::string, std::filesystem::path>> packages;
    /// Folders that hold packages as subfolders, tried next (the facade passes ROS_PACKAGE_PATH).
    std::vector<std::filesystem::path> packageSearchPaths;
    /// The SRDF to apply to a URDF robot; empty: `NAME.srdf` beside the URDF or in ../srdf/
    /// when there is one.
    std::filesystem::path srdf;
    /// Do not look for an SRDF beside a URDF when `srdf` is empty.
    bool noSrdf = false;
};

/// The file `name` names: as given when it is a regular file (made absolute), else the first
/// data path below which it is one (a leading '/' is dropped first, as Simox's Boost.Filesystem
/// join did). nullopt when there is none.
SIMOX_CORE_EXPORT std::optional<std::filesystem::path>
findDataFile(const std::string& name, const std::vector<std::filesystem::path>& dataPaths);

/// Why findDataFile() found nothing for `name`: what the path is when it exists but is no
/// regular file ("is a folder, not a file", "is a FIFO ...", whyNotARegularFile), else
/// "no such file (also searched the data paths)".
SIMOX_CORE_EXPORT std::string dataFileNotFoundReason(const std::string& name);

} // namespace simox::io
