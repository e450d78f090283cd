#include <simox/planning/robot_grasp_evaluator.hpp>

#include <simox/core/exception.hpp>
#include <simox/geometry/primitives.hpp>
#include <simox/grasping/close_actors.hpp>
#include <simox/grasping/grasp_contact.hpp>
#include <simox/kinematics/jacobian.hpp>
#include <simox/kinematics/pseudo_inverse.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <limits>

namespace simox::planning
{

namespace
{

/// Position error + 3 * orientation error (Simox's "reached" distance, mm + 3 rad).
double poseDistance(const kinematics::Vector6d& error)
{
    return error.head<3>().norm() + 3.0 * error.tail<3>().norm();
}

} // namespace

/// One approach: the target pose, and the robot's data and Jacobian buffers of this approach.
class RobotGraspEvaluator::Approach final : public GraspApproach
{
  public:
    Approach(const RobotGraspEvaluator& owner, model::RobotData data, const Pose& target)
        : owner_(owner), data_(std::move(data)), target_(target),
          group_(*owner.hand_->modelPtr(), owner.checker_->joints()), jacobian_(6, group_.size())
    {
    }

    ApproachStep step(const State& current, State& next) override
    {
        const model::RobotModel& model = owner_.hand_->model();
        const RobotGraspEvaluatorOptions& options = owner_.options_;
        group_.setValues(model, data_, current);
        const kinematics::Vector6d error =
            kinematics::poseError(data_.globalPose(owner_.gcp_), target_);
        const double distance = poseDistance(error);
        if (distance > best_ + options.trappedIncrease)
            return ApproachStep::Trapped;
        best_ = std::min(best_, distance);

        // The Cartesian delta, scaled uniformly to at most the position and orientation step.
        double scale = 1.0;
        const double position = error.head<3>().norm();
        const double orientation = error.tail<3>().norm();
        if (position > options.positionStep)
            scale = std::min(scale, options.positionStep / position);
        if (orientation > options.orientationStep)
            scale = std::min(scale, options.orientationStep / orientation);
        kinematics::computeJacobian(model, data_, group_, owner_.gcp_, jacobian_);
        inverse_.compute(jacobian_, kinematics::InverseMethod::SVD, 0.0, inverseJacobian_);
        next = current + inverseJacobian_ * (scale * error);
        if (!next.allFinite() || !group_.withinLimits(next))
            return ApproachStep::Trapped;

        group_.setValues(model, data_, next);
        const double reached =
            poseDistance(kinematics::poseError(data_.globalPose(owner_.gcp_), target_));
        return reached <= options.reachedTolerance ? ApproachStep::Reached : ApproachStep::Moved;
    }

  private:
    const RobotGraspEvaluator& owner_;
    model::RobotData data_;
    Pose target_;
    kinematics::JointGroup group_;
    Eigen::MatrixXd jacobian_;
    kinematics::PseudoInverse inverse_;
    Eigen::MatrixXd inverseJacobian_;
    double best_ = std::numeric_limits<double>::infinity();
};

RobotGraspEvaluator::RobotGraspEvaluator(
    std::shared_ptr<const RobotStateValidityChecker> checker,
    std::shared_ptr<const grasping::HandWorld> hand, std::size_t objectTarget,
    std::shared_ptr<const grasping::GraspQualityMeasure> measure, grasping::GraspObjectPtr object,
    RobotGraspEvaluatorOptions options)
    : checker_(std::move(checker)), hand_(std::move(hand)), objectTarget_(objectTarget),
      measure_(std::move(measure)), object_(std::move(object)), options_(options)
{
    if (!checker_ || !hand_ || !measure_ || !object_)
        throw Exception("RobotGraspEvaluator: expected a validity checker, a hand world, a "
                        "quality measure and a grasp object, got null");
    if (checker_->world().robot().get() != &hand_->model())
        throw Exception("RobotGraspEvaluator: expected the hand world of the checker's robot "
                        "model, got another model");
    if (objectTarget_ >= hand_->numberOfTargets())
        throw Exception("RobotGraspEvaluator: expected an object target below " +
                        std::to_string(hand_->numberOfTargets()) + ", got " +
                        std::to_string(objectTarget_));
    if (!(options_.positionStep > 0.0) || !(options_.orientationStep > 0.0) ||
        !(options_.closeStepSize > 0.0))
        throw Exception("RobotGraspEvaluator: expected Cartesian and closing steps > 0");
    tcp_ = hand_->endEffector().tcp;
    gcp_ = hand_->endEffector().gcp != model::kNoIndex ? hand_->endEffector().gcp : tcp_;
    if (gcp_ == model::kNoIndex)
        throw Exception("RobotGraspEvaluator: the end effector '" + hand_->endEffector().name +
                        "' has neither a GCP nor a TCP");
    if (tcp_ == model::kNoIndex)
        tcp_ = gcp_;
    geometry::PlacedPrimitive box;
    box.shape = geometry::Box{1.0f, 1.0f, 1.0f};
    probe_ = hand_->contactBackend().createModel(std::vector<geometry::PlacedPrimitive>{box});
}

std::pair<Eigen::Vector3d, double>
RobotGraspEvaluator::closestObjectPoint(const model::RobotData& data) const
{
    const Pose probePose = math::translation(data.globalPose(gcp_).translation());
    const collision::DistanceResult d = hand_->contactBackend().distance(
        *probe_, probePose, hand_->contactModel(hand_->targetBody(objectTarget_)),
        hand_->target(objectTarget_).pose, {});
    return {d.pointOnB, d.distance};
}

double RobotGraspEvaluator::distanceToObject(const State& state) const
{
    return closestObjectPoint(checker_->dataAt(state)).second;
}

std::unique_ptr<GraspApproach> RobotGraspEvaluator::beginApproach(const State& from) const
{
    model::RobotData data = checker_->dataAt(from);
    const Pose gcpPose = data.globalPose(gcp_);
    const Eigen::Vector3d point = closestObjectPoint(data).first;
    const Eigen::Vector3d towards = point - gcpPose.translation();
    if (!(towards.norm() > 1e-6))
        return nullptr;
    // The target: the GCP at the object point, its z-axis turned towards that point.
    const Eigen::Quaterniond turn =
        Eigen::Quaterniond::FromTwoVectors(gcpPose.linear().col(2), towards.normalized());
    Pose target = Pose::Identity();
    target.linear() = (turn * Eigen::Quaterniond(gcpPose.linear())).normalized().toRotationMatrix();
    target.translation() = point;
    return std::make_unique<Approach>(*this, std::move(data), target);
}

RobotGraspRecord RobotGraspEvaluator::rate(const State& state) const
{
    RobotGraspRecord record;
    model::RobotData data = checker_->dataAt(state);
    const Pose& objectPose = hand_->target(objectTarget_).pose;
    record.objectInTcp = data.globalPose(tcp_).inverse() * objectPose;
    collision::WorldScratch scratch;
    const grasping::CloseActorsResult closed =
        grasping::closeActors(*hand_, data, options_.closeStepSize, scratch);
    for (const grasping::ContactInfo& contact : closed.contacts)
        if (contact.target == objectTarget_)
            record.contacts.push_back(contact);
    if (record.contacts.size() < options_.minContacts)
    {
        record.reason = std::to_string(record.contacts.size()) + " contacts on the object, " +
                        "expected at least " + std::to_string(options_.minContacts);
        return record;
    }
    grasping::GraspQualityInput input;
    input.contacts = grasping::toGraspContacts(record.contacts, objectPose);
    input.object = object_.get();
    const grasping::GraspQualityResult quality = measure_->evaluate(input);
    record.forceClosure = quality.forceClosure;
    record.score = quality.forceClosure ? quality.quality : 0.0;
    record.reason = quality.forceClosure ? quality.reason : "no force closure";
    return record;
}

GraspScore RobotGraspEvaluator::score(const State& state)
{
    RobotGraspRecord record = rate(state);
    GraspScore result{record.score, record.forceClosure, records_.size()};
    records_.push_back(std::move(record));
    return result;
}

} // namespace simox::planning
