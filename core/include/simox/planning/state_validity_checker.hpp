#pragma once

#include <functional>
#include <simox/planning/state_space.hpp>
#include <utility>

namespace simox::planning
{

/// Says whether a state is allowed (collision-free, within task constraints). isValid() is
/// const and must be thread-safe: parallel planners call it from several threads at once.
class StateValidityChecker
{
  public:
    virtual ~StateValidityChecker() = default;
    virtual bool isValid(const State& state) const = 0;
};

/// A checker made from a function, for tests and small tools. The function must itself be
/// thread-safe.
class FunctionValidityChecker final : public StateValidityChecker
{
  public:
    explicit FunctionValidityChecker(std::function<bool(const State&)> isValid)
        : isValid_(std::move(isValid))
    {
    }
    bool isValid(const State& state) const override { return isValid_(state); }

  private:
    std::function<bool(const State&)> isValid_;
};

} // namespace simox::planning
