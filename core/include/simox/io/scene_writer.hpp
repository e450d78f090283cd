#pragma once
// Scene descriptions -> Simox scene XML (spec sections 8, 9).

#include <simox/core/diagnostics.hpp>
#include <simox/core/export.hpp>
#include <simox/io/scene_spec.hpp>

#include <string>

namespace simox::io
{

/// The scene as a Simox XML document. Robots are written as links to their model's file, with
/// their configurations, initConfig, the node sets named in sceneNodeSets and their base pose;
/// objects are written inline. A robot whose model has no file cannot be referenced: it is left
/// out with a warning.
SIMOX_CORE_EXPORT std::string writeScene(const SceneSpec& scene, const WarningSink& warnings);

} // namespace simox::io
