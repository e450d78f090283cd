#include <simox/core/exception.hpp>
#include <simox/grasping/grasp_pose_uncertainty.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace simox::grasping
{

PoseUncertaintyResult evaluatePoseUncertainty(const GraspPlanner& planner, const Grasp& grasp,
                                              const model::RobotData& start,
                                              const PoseUncertaintySettings& settings)
{
    SIMOX_THROW_IF(!(settings.position >= 0.0) || !(settings.angle >= 0.0) ||
                       !std::isfinite(settings.position) || !std::isfinite(settings.angle),
                   "pose uncertainty: expected finite offsets >= 0, got " +
                       std::to_string(settings.position) + " mm and " +
                       std::to_string(settings.angle) + " rad");
    SIMOX_THROW_IF(!grasp.objectInTcp.matrix().allFinite(),
                   "pose uncertainty: the grasp '" + grasp.name + "' has a pose that is not finite");
    const HandWorld& hand = planner.approach().hand();
    // The grasp's own preshape when the hand has it, else the planner's opening.
    SurfaceNormalApproachSettings opening = planner.approach().settings();
    for (const model::ConfigurationSpec& p : hand.endEffector().preshapes)
        if (p.name == grasp.preshape)
            opening.preshape = grasp.preshape;
    const SurfaceNormalApproach approach(planner.approach().handPtr(), opening);

    std::mt19937_64 random(settings.seed);
    auto offset = [&](double scale)
    {
        if (scale == 0.0)
            return 0.0;
        if (settings.normalDistribution)
            return std::normal_distribution<double>(0.0, scale)(random);
        return std::uniform_real_distribution<double>(-scale, scale)(random);
    };
    const Pose objectPose = hand.target(0).pose;
    const Pose tcpInObject = grasp.objectInTcp.inverse(Eigen::Isometry);
    PoseUncertaintyResult result;
    collision::WorldScratch scratch;
    double qualitySum = 0.0, forceClosureQualitySum = 0.0;
    for (std::size_t s = 0; s < settings.samples; ++s)
    {
        const Eigen::Vector3d shift(offset(settings.position), offset(settings.position),
                                    offset(settings.position));
        const Eigen::Vector3d turn(offset(settings.angle), offset(settings.angle), offset(settings.angle));
        Pose moved = Pose::Identity();
        if (turn.norm() > 0.0)
            moved.linear() = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
        moved.translation() = shift;
        // The object at objectPose * moved while the hand goes where the grasp says for
        // objectPose: in the object's frame the hand is off by moved^-1, which for a symmetric
        // distribution is as likely as `moved`, so the hand is moved instead of the object.
        model::RobotData data = start;
        approach.openHand(data);
        approach.placeNode(data, hand.endEffector().tcp, objectPose * moved * tcpInObject);
        ++result.samples;
        if (approach.touchesObject(data, scratch))
        {
            ++result.openHandCollisions;
            continue;
        }
        const Eigen::Vector3d towards = data.globalPose(approach.gcp()).linear().col(2);
        const GraspCandidate rated = planner.rateClosed(data, towards, scratch);
        qualitySum += rated.grasp.quality;
        if (rated.grasp.forceClosure)
        {
            ++result.forceClosure;
            forceClosureQualitySum += rated.grasp.quality;
        }
    }
    if (result.samples > 0)
    {
        result.forceClosureRate = static_cast<double>(result.forceClosure) / result.samples;
        result.averageQuality = qualitySum / result.samples;
    }
    if (result.forceClosure > 0)
        result.averageForceClosureQuality = forceClosureQualitySum / result.forceClosure;
    return result;
}

} // namespace simox::grasping
