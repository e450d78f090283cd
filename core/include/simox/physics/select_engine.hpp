#pragma once
// Which physics engine a program uses: the one asked for, else the config's `[physics] backend`,
// else the first available of bullet, ode, any other. There is no built-in engine, so no default
// in the config: every default of the config runs without optional plugins.

#include <simox/core/export.hpp>
#include <simox/physics/physics_engine.hpp>
#include <simox/plugin/config.hpp>
#include <simox/plugin/plugin_registry.hpp>

#include <memory>
#include <string>

namespace simox::physics
{

/// The engine's name by the rule above; throws simox::Exception naming the engines found (and
/// the config's FILE:LINE when the config names a missing one) when there is none to use.
SIMOX_CORE_EXPORT std::string selectEngineName(const plugin::PluginRegistry& registry,
                                               const plugin::Config& config,
                                               const std::string& requested = "");

/// A new engine by selectEngineName, with the config's [physics.NAME] parameters applied.
SIMOX_CORE_EXPORT std::shared_ptr<PhysicsEngine> createEngine(plugin::PluginRegistry& registry,
                                                              const plugin::Config& config,
                                                              const std::string& requested = "");

} // namespace simox::physics
