#pragma once
// RobotModel + RobotData -> URDF text (docs/file-formats.md says what maps to what).

#include <simox/core/export.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/model/robot_model.hpp>

#include <filesystem>
#include <string>
#include <functional>
#include <utility>
#include <vector>

namespace simox::io
{

struct UrdfWriteOptions
{
    /// Mesh files below one of these folders are written as package://NAME/REST.
    std::vector<std::pair<std::string, std::filesystem::path>> packages;
    /// Other mesh files are written relative to this folder (the URDF's) when set, else absolute.
    std::filesystem::path relativeTo;
    /// When set, where each mesh file is (given the path it was loaded from), before the rules
    /// above: `simox convert --copy-meshes` points it at the copies.
    std::function<std::string(const std::string&)> meshFile;
};

/// The model as a URDF document: a <link> per node (named like it, its frame the node frame), a
/// <joint> per non-root node (the joint's own name when it has one, else the node's), lengths in
/// metres. A joint offset is folded into the joint's origin, a propagation becomes a <mimic>,
/// a limitless revolute joint a continuous one. The root's own transform, which URDF cannot
/// hold, becomes a fixed joint below an extra link "<root>_base". Mesh files are referenced, not
/// copied. Throws simox::Exception for what URDF cannot hold: a node with two propagations
/// into it, or a mesh with a mirrored scale.
SIMOX_CORE_EXPORT std::string writeUrdf(const model::RobotModel& model, const UrdfWriteOptions& options = {});

} // namespace simox::io
