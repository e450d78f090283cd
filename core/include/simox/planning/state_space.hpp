#pragma once

#include <Eigen/Core>
#include <simox/core/exception.hpp>
#include <random>
#include <string>

namespace simox::planning
{

/// A state: one value per dimension (joint values in rad or mm, or any coordinates).
using State = Eigen::VectorXd;

/// A real vector space bounded by a box, with a weighted Euclidean metric. Immutable after
/// construction, so planners on several threads may share one.
class StateSpace
{
  public:
    /// `lower` and `upper` give the box; `weights` (empty: all 1) scale each dimension in
    /// distance(), e.g. to make a prismatic mm comparable with a revolute rad.
    StateSpace(Eigen::VectorXd lower, Eigen::VectorXd upper, Eigen::VectorXd weights = {})
        : lower_(std::move(lower)), upper_(std::move(upper)), weights_(std::move(weights))
    {
        if (weights_.size() == 0)
            weights_ = Eigen::VectorXd::Ones(lower_.size());
        if (upper_.size() != lower_.size() || weights_.size() != lower_.size())
            throw simox::Exception(
                "StateSpace: expected bounds and weights of one size, got lower " +
                std::to_string(lower_.size()) + ", upper " + std::to_string(upper_.size()) +
                ", weights " + std::to_string(weights_.size()));
        if ((upper_.array() < lower_.array()).any())
            throw simox::Exception(
                "StateSpace: a lower bound exceeds its upper bound");
    }

    int dimension() const { return static_cast<int>(lower_.size()); }
    const Eigen::VectorXd& lower() const { return lower_; }
    const Eigen::VectorXd& upper() const { return upper_; }
    const Eigen::VectorXd& weights() const { return weights_; }

    double distance(const State& a, const State& b) const
    {
        return (weights_.array() * (a - b).array()).matrix().norm();
    }

    /// The state a fraction t in [0, 1] of the way from `from` to `to`.
    State interpolate(const State& from, const State& to, double t) const
    {
        return from + t * (to - from);
    }

    bool satisfiesBounds(const State& state) const
    {
        return state.size() == lower_.size() && (state.array() >= lower_.array()).all() &&
               (state.array() <= upper_.array()).all();
    }

    State enforceBounds(const State& state) const
    {
        return state.cwiseMax(lower_).cwiseMin(upper_);
    }

    /// A state drawn uniformly from the box.
    template <class Generator> State sampleUniform(Generator& generator) const
    {
        State state(lower_.size());
        for (Eigen::Index i = 0; i < state.size(); ++i)
            state[i] = std::uniform_real_distribution<double>(lower_[i], upper_[i])(generator);
        return state;
    }

  private:
    Eigen::VectorXd lower_;
    Eigen::VectorXd upper_;
    Eigen::VectorXd weights_;
};

} // namespace simox::planning
