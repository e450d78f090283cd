#pragma once
// Simox scene XML (<Scene>; spec/simox-xml-format.md sections 8, 9) -> a SceneSpec with every
// robot model, object and mesh loaded and every cross reference checked.

#include <simox/core/export.hpp>
#include <simox/io/load_options.hpp>
#include <simox/io/scene_spec.hpp>

#include <filesystem>
#include <string>

namespace simox::io
{

/// Loads a scene file. The name is tried as given, then below each data path; the robot,
/// object and mesh files it names resolve from its folder, then from the data paths. Throws
/// simox::Exception (`FILE:LINE: message`) on any error, returning nothing half-loaded.
SIMOX_CORE_EXPORT SceneSpec loadScene(const std::filesystem::path& file, const LoadOptions& options);

/// Parses a scene from a string; relative file names resolve from `basePath`.
SIMOX_CORE_EXPORT SceneSpec loadSceneFromString(const std::string& xml,
                                                const std::filesystem::path& basePath,
                                                const LoadOptions& options);

} // namespace simox::io
