#pragma once
// The robot side of the ClearanceMotionValidator: the clearance of a joint state is the collision
// world's minimum distance over the validity checker's pairs, and the displacement bounds are the
// joints' lever arms (how far a point of the moving links can lie from each joint axis).

#include <simox/core/export.hpp>
#include <simox/planning/clearance_motion_validator.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>

#include <memory>

namespace simox::planning
{

/// Over the checker's world, joints, reference and pairs. Bounds: for a revolute joint, the
/// largest distance from the joint's origin (on its axis) to a point of a body below it,
/// bounded over all configurations by the node offsets along the chain plus the body's box
/// (mm per rad); for a prismatic joint, 1 (mm per mm). Thread-safe.
class SIMOX_CORE_EXPORT RobotClearance final : public ClearanceFunction
{
  public:
    /// Throws simox::Exception for a null checker or a robot whose joints propagate values
    /// (<PropagateJointValue>: a joint would move others the bounds do not account for).
    explicit RobotClearance(std::shared_ptr<const RobotStateValidityChecker> checker);

    double clearance(const State& state, double enough) const override;
    const Eigen::VectorXd& displacementBounds() const override { return bounds_; }

  private:
    std::shared_ptr<const RobotStateValidityChecker> checker_;
    Eigen::VectorXd bounds_;
};

} // namespace simox::planning
