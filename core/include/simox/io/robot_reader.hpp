#pragma once
// Simox robot XML (spec/simox-xml-format.md sections 1-4) -> an immutable RobotModel.

#include <simox/core/export.hpp>
#include <simox/io/load_options.hpp>
#include <simox/model/robot_model.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace simox::io
{

/// Loads a robot file. The name is tried as given, then below each of options.dataPaths; the
/// files it names resolve from its folder, then from the data paths. Throws simox::Exception
/// (`FILE:LINE: message`) on any error; never returns null.
SIMOX_CORE_EXPORT std::shared_ptr<const model::RobotModel>
loadRobotModel(const std::filesystem::path& file, const LoadOptions& options);

/// Parses a robot from a string; relative file names resolve from `basePath`, then from the
/// data paths. The model has no file name.
SIMOX_CORE_EXPORT std::shared_ptr<const model::RobotModel>
loadRobotModelFromString(const std::string& xml, const std::filesystem::path& basePath,
                         const LoadOptions& options);

} // namespace simox::io
