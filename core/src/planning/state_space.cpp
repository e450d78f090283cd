#include <simox/planning/state_space.hpp>

#include <simox/core/exception.hpp>
#include <simox/model/joint.hpp>

#include <cmath>

namespace simox::planning
{

namespace
{

constexpr double kTurn = 2.0 * M_PI;

/// The shortest signed angle from `from` to `to`, in [-pi, pi).
double angleDifference(double from, double to)
{
    double d = std::fmod(to - from + M_PI, kTurn);
    if (d < 0.0)
        d += kTurn;
    return d - M_PI;
}

std::vector<StateDimension> boxDimensions(const Eigen::VectorXd& lower,
                                          const Eigen::VectorXd& upper,
                                          const Eigen::VectorXd& weights)
{
    if (upper.size() != lower.size() || (weights.size() != 0 && weights.size() != lower.size()))
        throw Exception("StateSpace: expected bounds and weights of one size, got lower " +
                        std::to_string(lower.size()) + ", upper " + std::to_string(upper.size()) +
                        ", weights " + std::to_string(weights.size()));
    std::vector<StateDimension> dimensions(static_cast<std::size_t>(lower.size()));
    for (Eigen::Index i = 0; i < lower.size(); ++i)
    {
        StateDimension& dimension = dimensions[static_cast<std::size_t>(i)];
        dimension.name = "q" + std::to_string(i);
        dimension.lower = lower[i];
        dimension.upper = upper[i];
        dimension.weight = weights.size() == 0 ? 1.0 : weights[i];
    }
    return dimensions;
}

} // namespace

StateSpace::StateSpace(std::vector<StateDimension> dimensions) : dimensions_(std::move(dimensions))
{
    const auto n = static_cast<Eigen::Index>(dimensions_.size());
    lower_.resize(n);
    upper_.resize(n);
    weights_.resize(n);
    wraps_.resize(dimensions_.size());
    for (Eigen::Index i = 0; i < n; ++i)
    {
        const StateDimension& d = dimensions_[static_cast<std::size_t>(i)];
        const std::string which = "StateSpace: dimension " + std::to_string(i) + " ('" + d.name + "')";
        if (!std::isfinite(d.lower) || !std::isfinite(d.upper))
            throw Exception(which + ": expected finite bounds, got [" + std::to_string(d.lower) +
                            ", " + std::to_string(d.upper) + "]");
        if (d.lower > d.upper)
            throw Exception(which + ": a lower bound exceeds its upper bound (" +
                            std::to_string(d.lower) + " > " + std::to_string(d.upper) + ")");
        if (!(d.weight > 0.0) || !std::isfinite(d.weight))
            throw Exception(which + ": expected a positive weight, got " + std::to_string(d.weight));
        if (d.wraps && std::abs(d.upper - d.lower - kTurn) > 1e-9)
            throw Exception(which + ": a wrapping dimension spans one turn (2 pi), got " +
                            std::to_string(d.upper - d.lower));
        lower_[i] = d.lower;
        upper_[i] = d.upper;
        weights_[i] = d.weight;
        wraps_[static_cast<std::size_t>(i)] = d.wraps;
        anyWraps_ = anyWraps_ || d.wraps;
    }
}

StateSpace::StateSpace(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       const Eigen::VectorXd& weights)
    : StateSpace(boxDimensions(lower, upper, weights))
{
}

void StateSpace::checkSize(const State& state, const char* who) const
{
    if (state.size() != lower_.size())
        throw Exception(std::string(who) + ": expected a state of " +
                        std::to_string(lower_.size()) + " values, got " +
                        std::to_string(state.size()));
}

State StateSpace::difference(const State& from, const State& to) const
{
    State d = to - from;
    if (anyWraps_)
        for (Eigen::Index i = 0; i < d.size(); ++i)
            if (wraps_[static_cast<std::size_t>(i)])
                d[i] = angleDifference(from[i], to[i]);
    return d;
}

double StateSpace::distance(const State& a, const State& b) const
{
    double sum = 0.0;
    for (Eigen::Index i = 0; i < a.size(); ++i)
    {
        const double d = wraps_[static_cast<std::size_t>(i)] ? angleDifference(a[i], b[i])
                                                              : b[i] - a[i];
        sum += weights_[i] * weights_[i] * d * d;
    }
    return std::sqrt(sum);
}

double StateSpace::unweightedDistance(const State& a, const State& b) const
{
    return difference(a, b).norm();
}

void StateSpace::interpolate(const State& from, const State& to, double t, State& out) const
{
    out.resize(from.size());
    for (Eigen::Index i = 0; i < from.size(); ++i)
    {
        if (wraps_[static_cast<std::size_t>(i)])
            out[i] = model::wrapTowardsLimits(from[i] + t * angleDifference(from[i], to[i]),
                                              lower_[i], upper_[i]);
        else
            out[i] = from[i] + t * (to[i] - from[i]);
    }
}

State StateSpace::interpolate(const State& from, const State& to, double t) const
{
    State out;
    interpolate(from, to, t, out);
    return out;
}

bool StateSpace::satisfiesBounds(const State& state) const
{
    if (state.size() != lower_.size())
        return false;
    for (Eigen::Index i = 0; i < state.size(); ++i)
    {
        if (!std::isfinite(state[i]))
            return false;
        if (!wraps_[static_cast<std::size_t>(i)] && (state[i] < lower_[i] || state[i] > upper_[i]))
            return false;
    }
    return true;
}

State StateSpace::enforceBounds(const State& state) const
{
    State out(state.size());
    for (Eigen::Index i = 0; i < state.size(); ++i)
        out[i] = model::limitJointValue(state[i], lower_[i], upper_[i],
                                        wraps_[static_cast<std::size_t>(i)]);
    return out;
}

} // namespace simox::planning
