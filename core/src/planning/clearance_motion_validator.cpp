#include <simox/planning/clearance_motion_validator.hpp>

#include <simox/core/exception.hpp>

#include <cmath>
#include <string>
#include <utility>

namespace simox::planning
{

ClearanceMotionValidator::ClearanceMotionValidator(
    std::shared_ptr<const StateSpace> space, std::shared_ptr<const StateValidityChecker> checker,
    std::shared_ptr<const ClearanceFunction> clearance, double resolution, double minClearance)
    : space_(std::move(space)), checker_(std::move(checker)), clearance_(std::move(clearance)),
      resolution_(resolution), minClearance_(minClearance)
{
    if (!space_ || !checker_ || !clearance_)
        throw Exception("ClearanceMotionValidator: expected a space, a checker and a clearance "
                        "function, got null");
    if (!(resolution_ > 0.0) || !std::isfinite(resolution_))
        throw Exception("ClearanceMotionValidator: expected a resolution > 0, got " +
                        std::to_string(resolution_));
    if (!(minClearance_ > 0.0) || !std::isfinite(minClearance_))
        throw Exception("ClearanceMotionValidator: expected a minimum clearance > 0, got " +
                        std::to_string(minClearance_));
    const Eigen::VectorXd& bounds = clearance_->displacementBounds();
    if (bounds.size() != space_->dimension())
        throw Exception("ClearanceMotionValidator: expected " +
                        std::to_string(space_->dimension()) + " displacement bounds, got " +
                        std::to_string(bounds.size()));
    for (Eigen::Index i = 0; i < bounds.size(); ++i)
        if (!(bounds[i] >= 0.0) || !std::isfinite(bounds[i]))
            throw Exception("ClearanceMotionValidator: expected displacement bounds >= 0, got " +
                            std::to_string(bounds[i]) + " for dimension " + std::to_string(i));
}

MotionProgress ClearanceMotionValidator::walk(const State& from, const State& to,
                                              CheckCounter* counter) const
{
    MotionProgress progress;
    progress.lastValid = from;
    // Workspace distance per unit of the motion's fraction.
    const double speed =
        clearance_->displacementBounds().dot(space_->difference(from, to).cwiseAbs());
    State state = from;
    double t = 0.0;
    // The last state whose ball was certified, and how far (in t) the ball reaches.
    double lastReach = 0.0;
    // When a state fails, the walk ends inside the previous ball, minClearance short of its
    // edge (a certified state; the checker still checks it).
    auto stopInsideLastBall = [&]
    {
        if (lastReach > progress.fraction && speed > 0.0)
        {
            State inside = space_->interpolate(from, to, lastReach);
            if (counter)
                ++counter->states;
            if (checker_->isValid(inside))
            {
                progress.lastValid = std::move(inside);
                progress.fraction = lastReach;
            }
        }
        return progress;
    };
    for (long step = 0; step < kMaxSteps; ++step)
    {
        if (step > 0)
        {
            if (counter)
                ++counter->states;
            if (!checker_->isValid(state))
                return stopInsideLastBall();
        }
        const double rest = speed * (1.0 - t);
        // The clearance is needed only up to what is left of the motion.
        const double d = clearance_->clearance(state, rest + minClearance_);
        if (step == 0 && counter)
            ++counter->states;
        if (!(d >= minClearance_))
            return stopInsideLastBall();
        progress.lastValid = state;
        progress.fraction = t;
        if (d > rest)
        {
            // The ball around this state holds the rest of the motion; the end is still checked
            // by the checker (constraints) unless it is this state.
            if (t < 1.0)
            {
                if (counter)
                    ++counter->states;
                if (!checker_->isValid(to))
                    return progress;
            }
            progress.lastValid = to;
            progress.fraction = 1.0;
            progress.reachedEnd = true;
            return progress;
        }
        lastReach = t + (d - minClearance_) / speed;
        t += d / speed;
        space_->interpolate(from, to, t, state);
    }
    return progress;
}

bool ClearanceMotionValidator::checkMotion(const State& from, const State& to,
                                           CheckCounter* counter) const
{
    return walk(from, to, counter).reachedEnd;
}

MotionProgress ClearanceMotionValidator::walkMotion(const State& from, const State& to,
                                                    CheckCounter* counter) const
{
    return walk(from, to, counter);
}

} // namespace simox::planning
