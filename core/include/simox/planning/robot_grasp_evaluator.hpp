#pragma once
// GraspRrt's robot side (spec/simox-algorithms.md 2.5): approaches an object with a hand by a
// pseudo-inverse Jacobian of the grasp centre point in Cartesian steps, closes the hand and rates
// the grasp with a quality measure. States are the values of the validity checker's joints.

#include <simox/core/export.hpp>
#include <simox/grasping/contact_info.hpp>
#include <simox/grasping/grasp_quality_measure.hpp>
#include <simox/grasping/hand_world.hpp>
#include <simox/math/pose.hpp>
#include <simox/planning/planners/grasp_rrt.hpp>
#include <simox/planning/robot_state_validity_checker.hpp>

#include <cmath>
#include <memory>
#include <vector>

namespace simox::planning
{

struct RobotGraspEvaluatorOptions
{
    /// Longest Cartesian step of the grasp centre (mm) and turn (rad); a step is scaled down
    /// uniformly to keep both (Simox's cartSamplingPosStepSize / OriStepSize).
    double positionStep = 10.0;
    double orientationStep = 0.17453292519943295; // 10 degrees
    /// The target is reached when position error + 3 * orientation error (mm + 3 rad) is at most
    /// this.
    double reachedTolerance = 1.0;
    /// An approach is trapped when that pose distance grows by more than this over the best so
    /// far.
    double trappedIncrease = 20.0;
    /// Fewer contacts on the object score 0 (Simox's minGraspContacts).
    std::size_t minContacts = 3;
    /// closeActors' joint step (rad, or mm).
    double closeStepSize = 0.02;
};

/// What a rated grasp looked like (GraspScore::record indexes these).
struct RobotGraspRecord
{
    /// The object's pose in the TCP's frame (Simox's handToObjectTransform).
    Pose objectInTcp = Pose::Identity();
    double score = 0.0;
    bool forceClosure = false;
    /// The contacts on the object after closing.
    std::vector<grasping::ContactInfo> contacts;
    /// Why the quality is 0, if it is.
    std::string reason;
};

/// The hand is `hand`'s end effector on the checker's robot; target `objectTarget` of the hand
/// world is the object (its pose there is the object's), the other targets are the further
/// graspCollisionObjects the fingers close against (their contacts are dropped). The grasp
/// centre is the end effector's GCP (its TCP without one).
class SIMOX_CORE_EXPORT RobotGraspEvaluator final : public GraspHypothesisEvaluator
{
  public:
    /// Throws simox::Exception for null arguments, a hand world of another model, an object
    /// target out of range, or a grasp object and measure missing.
    RobotGraspEvaluator(std::shared_ptr<const RobotStateValidityChecker> checker,
                        std::shared_ptr<const grasping::HandWorld> hand, std::size_t objectTarget,
                        std::shared_ptr<const grasping::GraspQualityMeasure> measure,
                        grasping::GraspObjectPtr object, RobotGraspEvaluatorOptions options = {});

    void reset() override { records_.clear(); }
    double distanceToObject(const State& state) const override;
    std::unique_ptr<GraspApproach> beginApproach(const State& from) const override;
    GraspScore score(const State& state) override;

    /// Closes the hand at `state` and rates it (what score() does, without keeping a record).
    RobotGraspRecord rate(const State& state) const;

    const std::vector<RobotGraspRecord>& records() const { return records_; }
    const RobotGraspEvaluatorOptions& options() const { return options_; }
    model::NodeIndex graspCenter() const { return gcp_; }
    model::NodeIndex tcp() const { return tcp_; }

    /// The object point nearest the grasp centre in `data` (world, mm) and its distance.
    std::pair<Eigen::Vector3d, double> closestObjectPoint(const model::RobotData& data) const;

  private:
    class Approach;

    std::shared_ptr<const RobotStateValidityChecker> checker_;
    std::shared_ptr<const grasping::HandWorld> hand_;
    std::size_t objectTarget_;
    std::shared_ptr<const grasping::GraspQualityMeasure> measure_;
    grasping::GraspObjectPtr object_;
    RobotGraspEvaluatorOptions options_;
    model::NodeIndex gcp_ = model::kNoIndex;
    model::NodeIndex tcp_ = model::kNoIndex;
    /// A 1 mm box placed at the grasp centre for the distance query (as Simox).
    std::shared_ptr<const collision::CollisionModel> probe_;
    std::vector<RobotGraspRecord> records_;
};

} // namespace simox::planning
