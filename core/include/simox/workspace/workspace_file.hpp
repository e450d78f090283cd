#pragma once
// Simox's workspace binary files (spec simox-xml-format.md section 12). Reading takes every
// version Simox reads (1.0, 1.2, 1.3, 2.0-2.9); writing produces 2.9 (bzip2 data) by default,
// or one of the older layouts for compatibility tests. Errors name the file and the byte offset.

#include <simox/core/export.hpp>
#include <simox/workspace/workspace_map.hpp>

#include <cstdint>
#include <string>

namespace simox::workspace
{

struct FileVersion
{
    int major = 2;
    int minor = 9;
};

/// The orientation parametrisation a file version implies.
SIMOX_CORE_EXPORT OrientationType orientationOfVersion(FileVersion version);

/// The bytes of the file. Throws simox::Exception when the map's orientation type differs from the
/// one `version` implies, or for a version Simox does not write/read.
SIMOX_CORE_EXPORT std::string serializeWorkspace(const WorkspaceMap& map, FileVersion version = {});
/// Parses the bytes of a file; `name` is used in messages ("NAME: byte N: ..."). A grid is
/// refused before anything is allocated when its data cannot hold it, or when it needs more
/// than `memoryLimitBytes` (0: the memory this machine has available).
SIMOX_CORE_EXPORT WorkspaceMap parseWorkspace(const std::string& bytes, const std::string& name,
                                              FileVersion* versionRead = nullptr,
                                              std::uint64_t memoryLimitBytes = 0);

/// Writes atomically (temporary file + rename): on failure the old file is untouched.
SIMOX_CORE_EXPORT void saveWorkspace(const WorkspaceMap& map, const std::string& path, FileVersion version = {});
SIMOX_CORE_EXPORT WorkspaceMap loadWorkspace(const std::string& path, FileVersion* versionRead = nullptr);

} // namespace simox::workspace
