#pragma once
// Everything a planner knows of its problem's space: the state space, which states are valid
// (bounds, the validity checker, optional constraints) and which motions are (the motion
// validator). Robot-agnostic, immutable, shared by planners on several threads.

#include <simox/core/export.hpp>
#include <simox/planning/configuration_constraint.hpp>
#include <simox/planning/motion_validator.hpp>
#include <simox/planning/state_space.hpp>
#include <simox/planning/state_validity_checker.hpp>

#include <memory>
#include <vector>

namespace simox::planning
{

class SIMOX_CORE_EXPORT SpaceInformation
{
  public:
    /// Simox's CSpaceSampled default DCD step (rad / mm in the space's metric).
    static constexpr double kDefaultResolution = 0.1;

    /// Edges checked by a DiscreteMotionValidator of `resolution`. Throws simox::Exception for
    /// a null space or checker or a resolution that is not positive.
    SpaceInformation(std::shared_ptr<const StateSpace> space,
                     std::shared_ptr<const StateValidityChecker> checker,
                     double resolution = kDefaultResolution,
                     std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints = {});

    /// With a motion validator of one's own (e.g. continuous collision checking).
    SpaceInformation(std::shared_ptr<const StateSpace> space,
                     std::shared_ptr<const StateValidityChecker> checker,
                     std::shared_ptr<const MotionValidator> motionValidator,
                     std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints = {});

    const StateSpace& space() const { return *space_; }
    const std::shared_ptr<const StateSpace>& spacePtr() const { return space_; }
    const StateValidityChecker& checker() const { return *checker_; }
    const MotionValidator& motionValidator() const { return *motion_; }
    const std::vector<std::shared_ptr<const ConfigurationConstraint>>& constraints() const
    {
        return constraints_;
    }
    double resolution() const { return motion_->resolution(); }
    /// The step of the final re-check of every returned path (planners and post-processing):
    /// a quarter of the motion validator's resolution.
    double recheckResolution() const { return motion_->resolution() / 4.0; }

    /// In bounds, valid by the checker and satisfying every constraint.
    bool isValid(const State& state, CheckCounter* counter = nullptr) const;
    bool checkMotion(const State& from, const State& to, CheckCounter* counter = nullptr) const
    {
        return motion_->checkMotion(from, to, counter);
    }
    MotionProgress walkMotion(const State& from, const State& to,
                              CheckCounter* counter = nullptr) const
    {
        return motion_->walkMotion(from, to, counter);
    }

  private:
    std::shared_ptr<const StateSpace> space_;
    std::shared_ptr<const StateValidityChecker> checker_;
    std::shared_ptr<const MotionValidator> motion_;
    std::vector<std::shared_ptr<const ConfigurationConstraint>> constraints_;
};

using SpaceInformationPtr = std::shared_ptr<const SpaceInformation>;

} // namespace simox::planning
