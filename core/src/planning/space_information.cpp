#include <simox/planning/space_information.hpp>

#include <simox/core/exception.hpp>

#include <utility>

namespace simox::planning
{

namespace
{

/// Bounds, the user's checker and the constraints as one checker, so that the motion validator
/// checks the same rule as isValid().
class CombinedValidityChecker final : public StateValidityChecker
{
  public:
    CombinedValidityChecker(std::shared_ptr<const StateSpace> space,
                            std::shared_ptr<const StateValidityChecker> checker,
                            std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints)
        : space_(std::move(space)), checker_(std::move(checker)),
          constraints_(std::move(constraints))
    {
    }

    bool isValid(const State& state) const override
    {
        if (!space_->satisfiesBounds(state) || !checker_->isValid(state))
            return false;
        for (const auto& constraint : constraints_)
            if (!constraint->isSatisfied(state))
                return false;
        return true;
    }

  private:
    std::shared_ptr<const StateSpace> space_;
    std::shared_ptr<const StateValidityChecker> checker_;
    std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints_;
};

void checkInputs(const std::shared_ptr<const StateSpace>& space,
                 const std::shared_ptr<const StateValidityChecker>& checker,
                 const std::vector<std::shared_ptr<const ConfigurationConstraint>>& constraints)
{
    if (!space || !checker)
        throw Exception("SpaceInformation: expected a space and a checker, got null");
    for (const auto& constraint : constraints)
        if (!constraint)
            throw Exception("SpaceInformation: expected constraints, got a null one");
}

} // namespace

SpaceInformation::SpaceInformation(
    std::shared_ptr<const StateSpace> space, std::shared_ptr<const StateValidityChecker> checker,
    double resolution, std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints)
    : space_(std::move(space)), constraints_(std::move(constraints))
{
    checkInputs(space_, checker, constraints_);
    checker_ = std::make_shared<CombinedValidityChecker>(space_, std::move(checker), constraints_);
    motion_ = std::make_shared<DiscreteMotionValidator>(space_, checker_, resolution);
}

SpaceInformation::SpaceInformation(
    std::shared_ptr<const StateSpace> space, std::shared_ptr<const StateValidityChecker> checker,
    std::shared_ptr<const MotionValidator> motionValidator,
    std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints)
    : space_(std::move(space)), motion_(std::move(motionValidator)),
      constraints_(std::move(constraints))
{
    checkInputs(space_, checker, constraints_);
    if (!motion_)
        throw Exception("SpaceInformation: expected a motion validator, got null");
    checker_ = std::make_shared<CombinedValidityChecker>(space_, std::move(checker), constraints_);
}

bool SpaceInformation::isValid(const State& state, CheckCounter* counter) const
{
    if (counter)
        ++counter->states;
    return checker_->isValid(state);
}

} // namespace simox::planning
