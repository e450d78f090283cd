#pragma once

#include <simox/core/export.hpp>

namespace simox::plugin
{

/// Keeps the shared library that contains `addressInLibrary` mapped until the process ends,
/// whatever dlclose calls follow (RTLD_NODELETE).
///
/// For plugins whose dependencies cannot be unloaded safely: GL drivers and scene-graph
/// libraries (OpenSceneGraph, Coin3D) register exit handlers and keep static state that would
/// run after an unload and crash the process at exit. A plugin calls this once, from its own
/// code, when it first needs such a dependency. Returns false when the library is unknown.
SIMOX_CORE_EXPORT bool keepLibraryLoaded(const void* addressInLibrary);

} // namespace simox::plugin
