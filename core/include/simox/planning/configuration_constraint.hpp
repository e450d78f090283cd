#pragma once
// Optional task constraints on configurations beyond collision (Simox's ConfigurationConstraint):
// e.g. keep a held cup upright.

#include <simox/planning/state_space.hpp>

#include <string>

namespace simox::planning
{

/// Const and thread-safe: planners check constraints from several threads at once.
class ConfigurationConstraint
{
  public:
    virtual ~ConfigurationConstraint() = default;
    virtual std::string name() const = 0;
    virtual bool isSatisfied(const State& state) const = 0;
};

} // namespace simox::planning
