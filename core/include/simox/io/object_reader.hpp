#pragma once
// Simox object XML (<ManipulationObject>, <Obstacle>; spec/simox-xml-format.md sections 6, 7)
// -> a finished ObjectSpec, meshes loaded. A failed load throws before anything is built.

#include <simox/core/export.hpp>
#include <simox/io/load_options.hpp>
#include <simox/io/object_spec.hpp>

#include <filesystem>
#include <string>

namespace simox::io
{

/// Loads an object file whose root is exactly <Obstacle> or <ManipulationObject> (by `kind`).
/// The name is tried as given, then below each data path; the files it names resolve from its
/// folder, then from the data paths. Throws simox::Exception (`FILE:LINE: message`).
SIMOX_CORE_EXPORT ObjectSpec loadObject(const std::filesystem::path& file, ObjectKind kind,
                                        const LoadOptions& options);

/// Parses an object from a string; relative file names resolve from `basePath`.
SIMOX_CORE_EXPORT ObjectSpec loadObjectFromString(const std::string& xml,
                                                  const std::filesystem::path& basePath,
                                                  ObjectKind kind, const LoadOptions& options);

} // namespace simox::io
