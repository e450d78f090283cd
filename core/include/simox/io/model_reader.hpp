#pragma once
// Robot description formats: a reader per format, chosen by the file's content (never by its
// extension: MJCF files are .xml like Simox's). loadRobotModel goes through these, so every
// caller that loads a robot (RobotIO::loadRobot, the `simox` commands, the viewer) takes URDF
// and MJCF files as well as Simox XML. docs/file-formats.md says what each reader maps to what.

#include <simox/core/export.hpp>
#include <simox/io/load_options.hpp>
#include <simox/model/robot_model.hpp>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace simox::xml
{
class Document;
}

namespace simox::io
{

enum class ModelFormat
{
    SimoxXml, ///< <Robot RootNode=...> (spec/simox-xml-format.md)
    Urdf,     ///< <robot name=...> with <link>s and <joint>s
    Mjcf      ///< <mujoco>
};

/// "simox", "urdf", "mjcf".
SIMOX_CORE_EXPORT const char* toString(ModelFormat format);

/// The format of a parsed document, judged by its first element: <mujoco> is MJCF; a <robot>
/// spelled in lower case with no RootNode attribute and with a <link> child is URDF; everything
/// else is Simox XML (whose reader then says what is wrong with it).
SIMOX_CORE_EXPORT ModelFormat detectModelFormat(const xml::Document& document);

/// Reads one robot description format into a RobotModel.
class SIMOX_CORE_EXPORT ModelReader
{
public:
    virtual ~ModelReader();
    virtual ModelFormat format() const = 0;
    /// Reads the robot of `document`, which was read from `file` (the folder relative names
    /// resolve from; "" for a string). Throws simox::Exception `FILE:LINE: ...` on any error.
    virtual std::shared_ptr<const model::RobotModel> read(const xml::Document& document,
                                                          const std::filesystem::path& file,
                                                          const LoadOptions& options) const = 0;
};

/// The built-in reader of each format.
SIMOX_CORE_EXPORT const ModelReader& modelReader(ModelFormat format);

/// The format of a file (parsed to look at its first element); throws simox::Exception naming
/// the file when it cannot be found (data paths included) or parsed.
SIMOX_CORE_EXPORT ModelFormat detectModelFileFormat(const std::filesystem::path& file,
                                                    const LoadOptions& options);

} // namespace simox::io
