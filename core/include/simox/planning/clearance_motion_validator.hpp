#pragma once
// A motion validator that certifies whole edges instead of sampling them: the clearance of a
// state (its distance to the nearest collision) bounds how far it can move before anything can
// touch, so a motion is covered by balls of free space and has no grazes between checked states.

#include <simox/core/export.hpp>
#include <simox/planning/motion_validator.hpp>

#include <Eigen/Core>

#include <memory>

namespace simox::planning
{

/// What a ClearanceMotionValidator needs of a problem. Const and thread-safe.
class SIMOX_CORE_EXPORT ClearanceFunction
{
  public:
    virtual ~ClearanceFunction() = default;
    /// The distance (workspace units, e.g. mm) from the state's geometry to the nearest
    /// collision, 0 in collision. May return any value >= `enough` when the clearance is at least
    /// `enough` (so that a distance query can stop early).
    virtual double clearance(const State& state, double enough) const = 0;
    /// L (one entry >= 0 per dimension): on a straight motion of the space by dq
    /// (StateSpace::difference), no point of the geometry moves farther than sum_i L_i |dq_i|.
    virtual const Eigen::VectorXd& displacementBounds() const = 0;
};

/// checkMotion(a, b): from a, a state s at fraction t has clearance d; nothing can touch while
/// the motion stays within d / (sum_i L_i |b_i - a_i|) of t, so the next state checked lies
/// there, until the end is covered. A state with less than `minClearance` ends the motion as
/// invalid (the certificate would need ever smaller steps); a motion is therefore accepted
/// only when it keeps at least about minClearance away from every obstacle. The states checked
/// are also checked by the checker (bounds, constraints) and counted.
///
/// walkMotion walks the same way and stops at the last state whose ball it could not leave.
/// resolution() is only the final re-check's reference (a quarter of it): certified paths pass
/// any discrete re-check of the same geometry.
class SIMOX_CORE_EXPORT ClearanceMotionValidator final : public MotionValidator
{
  public:
    /// Throws simox::Exception for null arguments, a resolution or minClearance that is not
    /// positive and finite, or displacement bounds of the wrong size or negative.
    ClearanceMotionValidator(std::shared_ptr<const StateSpace> space,
                             std::shared_ptr<const StateValidityChecker> checker,
                             std::shared_ptr<const ClearanceFunction> clearance, double resolution,
                             double minClearance);

    bool checkMotion(const State& from, const State& to, CheckCounter* counter) const override;
    MotionProgress walkMotion(const State& from, const State& to,
                              CheckCounter* counter) const override;
    double resolution() const override { return resolution_; }
    double minClearance() const { return minClearance_; }

    /// The most states one motion checks before it gives up (as invalid).
    static constexpr long kMaxSteps = 100000;

  private:
    /// Walks from `from` to `to`; returns the last certified fraction and whether it reached 1.
    MotionProgress walk(const State& from, const State& to, CheckCounter* counter) const;

    std::shared_ptr<const StateSpace> space_;
    std::shared_ptr<const StateValidityChecker> checker_;
    std::shared_ptr<const ClearanceFunction> clearance_;
    double resolution_;
    double minClearance_;
};

} // namespace simox::planning
