#pragma once
// Whether the straight motion between two states is valid: edges are checked here, once, for
// every planner (a planner never steps along an edge itself).

#include <simox/core/export.hpp>
#include <simox/planning/state_space.hpp>
#include <simox/planning/state_validity_checker.hpp>

#include <cstddef>
#include <memory>

namespace simox::planning
{

/// Counts the states a query checked, for planner statistics. Each planner keeps its own, so a
/// shared validator needs no atomic counter.
struct CheckCounter
{
    std::size_t states = 0;
};

/// Where a walk along a motion stopped.
struct MotionProgress
{
    bool reachedEnd = false;
    /// The last valid state walked to (`from` when the first step was invalid).
    State lastValid;
    /// The fraction of the motion lastValid lies at, in [0, 1].
    double fraction = 0.0;
};

/// Const and thread-safe, as the validity checker under it.
class SIMOX_CORE_EXPORT MotionValidator
{
  public:
    virtual ~MotionValidator() = default;
    /// `from` is assumed valid (it is a tree node or a path state); checks the rest.
    virtual bool checkMotion(const State& from, const State& to, CheckCounter* counter) const = 0;
    /// Walks from `from` towards `to` and stops before the first invalid state.
    virtual MotionProgress walkMotion(const State& from, const State& to,
                                      CheckCounter* counter) const = 0;
    /// The longest step between two checked states (the DCD resolution), in the space's metric.
    virtual double resolution() const = 0;
};

/// Checks states at most `resolution` apart, as Simox's CSpaceSampled: a motion no longer than
/// 1.001 x resolution checks only its end; a longer one of length L checks its end first, then
/// the states k / n of the way (n = ceil(L / resolution), k = 1 .. n - 1) in bisection order
/// (the middle, then the middles of the halves, coarse to fine, so an obstacle in the middle is
/// found after a few checks). Simox bisects down to 2^k parts, up to twice the states for the
/// same spacing; these are OMPL's DiscreteMotionValidator's states (docs/planning.md).
/// walkMotion steps from `from` in steps of `resolution` (the first invalid step is wanted, so
/// it walks in order).
class SIMOX_CORE_EXPORT DiscreteMotionValidator final : public MotionValidator
{
  public:
    /// Throws simox::Exception for a resolution that is not positive and finite.
    DiscreteMotionValidator(std::shared_ptr<const StateSpace> space,
                            std::shared_ptr<const StateValidityChecker> checker, double resolution);

    bool checkMotion(const State& from, const State& to, CheckCounter* counter) const override;
    MotionProgress walkMotion(const State& from, const State& to,
                              CheckCounter* counter) const override;
    double resolution() const override { return resolution_; }

    /// The equal parts checkMotion splits a motion of `length` into (1: only its end).
    long segments(double length) const;

  private:
    bool valid(const State& state, CheckCounter* counter) const;

    std::shared_ptr<const StateSpace> space_;
    std::shared_ptr<const StateValidityChecker> checker_;
    double resolution_;
};

} // namespace simox::planning
