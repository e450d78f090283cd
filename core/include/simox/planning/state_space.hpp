#pragma once
// The space planners search: a box of real coordinates in which some dimensions wrap around
// (limitless revolute joints), with a weighted metric and interpolation along the shorter arc.

#include <simox/core/export.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace simox::planning
{

/// A state: one value per dimension (joint values in rad or mm, or any coordinates).
using State = Eigen::VectorXd;

/// The random engine of every planner: 64-bit, its sequence fixed by the standard.
using Rng = std::mt19937_64;

/// A uniform double in [0, 1) from 53 bits of a 64-bit engine. Written out (not
/// std::uniform_real_distribution, whose algorithm the standard leaves open) so that a seed gives
/// the same samples with every standard library.
template <class Generator> double uniformUnit(Generator& generator)
{
    static_assert(sizeof(typename Generator::result_type) == 8, "expected a 64-bit engine");
    return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

/// One dimension of a StateSpace.
struct StateDimension
{
    std::string name;
    double lower = 0.0;
    double upper = 0.0;
    /// Scales this dimension in distance(), e.g. to make a prismatic mm comparable with a rad.
    double weight = 1.0;
    /// A limitless revolute joint: values are angles, upper - lower is one turn (2 pi), and
    /// differences and interpolation take the shorter way around.
    bool wraps = false;
};

/// Immutable after construction, so planners on several threads share one.
class SIMOX_CORE_EXPORT StateSpace
{
  public:
    /// Throws simox::Exception for a non-finite bound, lower > upper, a weight that is not
    /// positive, or a wrapping dimension whose range is not one turn.
    explicit StateSpace(std::vector<StateDimension> dimensions);

    /// A box without wrapping dimensions; `weights` empty: all 1.
    StateSpace(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
               const Eigen::VectorXd& weights = {});

    int dimension() const { return static_cast<int>(dimensions_.size()); }
    const std::vector<StateDimension>& dimensions() const { return dimensions_; }
    const Eigen::VectorXd& lower() const { return lower_; }
    const Eigen::VectorXd& upper() const { return upper_; }
    const Eigen::VectorXd& weights() const { return weights_; }
    bool anyWraps() const { return anyWraps_; }

    /// to - from per dimension; for a wrapping one the shortest signed angle, in [-pi, pi).
    State difference(const State& from, const State& to) const;

    /// The weighted metric sqrt(sum w_i^2 d_i^2) over difference(a, b).
    double distance(const State& a, const State& b) const;
    /// The same without weights.
    double unweightedDistance(const State& a, const State& b) const;

    /// The state a fraction t in [0, 1] of the way from `from` to `to` (the shorter arc for a
    /// wrapping dimension, wrapped back into its bounds).
    State interpolate(const State& from, const State& to, double t) const;
    void interpolate(const State& from, const State& to, double t, State& out) const;

    /// Of the right size, finite, and inside the bounds; a wrapping dimension takes any finite
    /// angle (it is the same joint position as its wrapped value).
    bool satisfiesBounds(const State& state) const;

    /// Clamps into the box; a wrapping dimension is wrapped into [lower, upper).
    State enforceBounds(const State& state) const;

    /// Uniform in the box, from uniformUnit() so that a seed gives the same states everywhere.
    template <class Generator> State sampleUniform(Generator& generator) const
    {
        State state(lower_.size());
        for (Eigen::Index i = 0; i < state.size(); ++i)
            state[i] = lower_[i] + (upper_[i] - lower_[i]) * uniformUnit(generator);
        return state;
    }

    /// A state within `radius` (per dimension, in the dimension's units) of `near`, in bounds.
    template <class Generator>
    State sampleUniformNear(const State& near, double radius, Generator& generator) const
    {
        State state(lower_.size());
        for (Eigen::Index i = 0; i < state.size(); ++i)
            state[i] = near[i] + radius * (2.0 * uniformUnit(generator) - 1.0);
        return enforceBounds(state);
    }

    /// "expected a state of N values, got M" when the size differs.
    void checkSize(const State& state, const char* who) const;

  private:
    std::vector<StateDimension> dimensions_;
    Eigen::VectorXd lower_;
    Eigen::VectorXd upper_;
    Eigen::VectorXd weights_;
    std::vector<char> wraps_;
    bool anyWraps_ = false;
};

} // namespace simox::planning
