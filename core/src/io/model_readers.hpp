#pragma once
// The built-in model readers and what they share (package:// and relative paths, vectors of
// numbers with FILE:LINE errors). Internal to simox::io.

#include <simox/core/diagnostics.hpp>
#include <simox/io/load_options.hpp>
#include <simox/io/model_reader.hpp>
#include <simox/xml/xml_document.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace simox::model
{
class RobotModelBuilder;
}

namespace simox::io::detail
{

const ModelReader& simoxXmlReader();

/// `options` with the warning sink defaulted to stderr when it has none (what every reader
/// entry point gives its reader).
LoadOptions withWarningSink(const LoadOptions& options);
const ModelReader& urdfReader();
const ModelReader& mjcfReader();

/// The file a URDF/MJCF/SRDF names: `package://NAME/REST` (LoadOptions::packages, then
/// packageSearchPaths/NAME, then dataPaths/NAME, then the nearest folder above `baseDir` named
/// NAME, then the nearest folder above `baseDir` below which REST exists), `file://PATH`, an
/// absolute path, or a path relative to `baseDir` and then to each data path. nullopt when no
/// such file exists; `searched` then lists where it looked.
std::optional<std::filesystem::path> resolveModelFile(const std::string& uri, const std::filesystem::path& baseDir,
                                                      const LoadOptions& options, std::string* searched = nullptr);

/// `count` numbers separated by white space (URDF's "x y z"), each finite; throws
/// `FILE:LINE: <tag> attribute 'name': expected N numbers, got "..."` otherwise.
std::vector<double> parseNumbers(const simox::xml::Element& e, const simox::xml::Attribute& a, std::size_t count);
Eigen::Vector3d parseVector3(const simox::xml::Element& e, const simox::xml::Attribute& a);

/// The SRDF `file` applied to the builder of a URDF robot: groups become node sets, end
/// effectors end effectors, disabled collision pairs the nodes' ignore lists. Joint names are
/// mapped to the nodes they move through `jointNodes` (URDF joint name -> child link name).
void applySrdf(const std::filesystem::path& file, simox::model::RobotModelBuilder& builder,
               const std::vector<std::pair<std::string, std::string>>& jointNodes,
               const std::vector<std::pair<std::string, std::string>>& jointParents, const LoadOptions& options);

} // namespace simox::io::detail
