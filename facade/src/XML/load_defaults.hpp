#pragma once
// What the facade's loads pass to the engine readers (simox::io) when the caller does not say:
// RuntimeEnvironment's data paths, the config's mesh loaders and strictness. Internal to the
// facade.

#include <VirtualRobot/XML/RobotIO.h>

#include <simox/io/load_options.hpp>

namespace VirtualRobot::xmlio
{

/// The mesh loaders the manual's default calls use: built-ins plus default-location plugins.
const simox::geometry::MeshLoaderSet& defaultMeshLoaders();
/// The config's `[mesh-loader] strict` (false when not set).
bool defaultStrictMeshLoading();

simox::io::RobotDescription toEngine(RobotIO::RobotDescription description);

/// The engine's options of a facade load: RuntimeEnvironment's data paths, and
/// defaultMeshLoaders() when `meshLoaders` is null (looked up only when `loadsMeshes`, so that a
/// structure-only load does not read the config).
simox::io::LoadOptions engineLoadOptions(bool strict, const simox::WarningSink& warnings,
                                         const simox::geometry::MeshLoaderSet* meshLoaders,
                                         bool loadsMeshes = true);

} // namespace VirtualRobot::xmlio
