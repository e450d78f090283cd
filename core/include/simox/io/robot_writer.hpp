#pragma once
// RobotModel + RobotData -> Simox robot XML text.

#include <simox/core/export.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>

#include <functional>
#include <string>

namespace simox::io
{

struct RobotWriteOptions
{
    bool endEffectors = true;
    bool nodeSets = true;
    bool sensors = true;
    /// When set, the path written for each mesh file (given the path it was loaded from);
    /// `simox convert --copy-meshes` points it at the copies. Unset: the loaded path.
    std::function<std::string(const std::string&)> meshFile;
};

/// The model as a Simox XML document; the data's joint values become the nodes' initial values
/// and the transforms are written as exact Matrix4x4 (shortest round-trip decimal form). Mesh
/// files are referenced by the paths they were loaded from.
SIMOX_CORE_EXPORT std::string writeRobot(const model::RobotModel& model, const model::RobotData& data,
                                         const RobotWriteOptions& options = {});

} // namespace simox::io
