#pragma once

#include <map>
#include <VirtualRobot/export.h>
#include <string>
#include <utility>
#include <vector>

namespace VirtualRobot
{

/// Data paths and command-line values shared by a program (the library's one piece of global
/// state, guarded by a mutex).
///
/// Initialised on first use from SIMOX_DATA_PATH and VIRTUAL_ROBOT_DATA_PATH (each one
/// directory) and the project's own data folder (spec §2.1).
class SIMOX_FACADE_EXPORT RuntimeEnvironment
{
  public:
    RuntimeEnvironment() = delete;

    /// Adds an existing directory (others are ignored, with a message unless `quiet`).
    /// Returns true when the path was added or already known.
    static bool addDataPath(const std::string& path, bool quiet = false);
    static std::vector<std::string> getDataPaths();

    /// Reads `--data-path DIR` (repeatable) and, for keys registered with considerKey(),
    /// `--key value` and `--key=value`. Other arguments are left alone.
    static void processCommandLine(int argc, char* argv[]);
    static void considerKey(const std::string& key, const std::string& description = "");
    static std::vector<std::string> getConsideredKeys();
    static bool hasValue(const std::string& key);
    /// "" when the key has no value.
    static std::string getValue(const std::string& key, const std::string& defaultValue = "");
    static std::map<std::string, std::string> getKeyValues();
    static void addKeyValuePair(const std::string& key, const std::string& value);

    /// Makes `fileName` absolute: as given (relative to the working directory, or absolute;
    /// must be a regular file), else each data path joined with the name without its leading
    /// '/'. Returns false, leaving `fileName` unchanged, when no file exists.
    static bool getDataFileAbsolute(std::string& fileName);

    /// `package://NAME/...` in URDF files resolves below `folder` (`simox --package NAME=DIR`);
    /// tried before ROS_PACKAGE_PATH. False (nothing added) when the folder does not exist.
    static bool addPackagePath(const std::string& name, const std::string& folder);
    static std::vector<std::pair<std::string, std::string>> getPackagePaths();

    static void print();
    /// Forgets paths, keys and values; the next use initialises from the environment again.
    static void cleanup();
    static void reset() { cleanup(); }
};

} // namespace VirtualRobot
