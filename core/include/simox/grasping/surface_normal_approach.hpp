#pragma once
// Simox's ApproachMovementSurfaceNormal as a const generator over (hand world, data): a random
// point of the object's surface, the hand's grasp centre point on it facing into the object,
// moved back along the normal until the open hand no longer touches the object.

#include <simox/collision/collision_world.hpp>
#include <simox/core/export.hpp>
#include <simox/grasping/hand_world.hpp>
#include <simox/model/robot_data.hpp>

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

namespace simox::grasping
{

struct SurfaceNormalApproachSettings
{
    /// The preshape the hand opens to ("" : every actor joint at its opening limit).
    std::string preshape;
    /// After backing off, a further uniform random retreat in [0, this] mm, kept when free.
    double maxRetreatDistance = 0.0;
    /// Choose faces by area (a uniform point of the surface) instead of uniformly by face.
    bool useFaceAreaDistribution = false;
    /// Back-off step (mm) and the most steps before giving up (Simox: 1 mm, 1000).
    double backOffStep = 1.0;
    int maxBackOffSteps = 1000;
};

/// One approach: where the hand's grasp centre point went, the surface point and its normal
/// (world frame; the normal points out of the object).
struct Approach
{
    bool found = false;
    Pose gcpPose = Pose::Identity();
    Eigen::Vector3d surfacePoint = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Approaches target 0 of the hand world (the object), along its outward face normals. The hand is moved by its data's base
/// pose, so the world's robot may be a standalone hand or a whole robot.
class SIMOX_CORE_EXPORT SurfaceNormalApproach
{
  public:
    /// Throws simox::Exception for a null hand world, one without a target, or an unknown
    /// preshape ("expected one of ...").
    SurfaceNormalApproach(HandWorldPtr hand, SurfaceNormalApproachSettings settings = {});

    const HandWorld& hand() const { return *hand_; }
    const HandWorldPtr& handPtr() const { return hand_; }
    const SurfaceNormalApproachSettings& settings() const { return settings_; }
    /// The node whose pose a grasp is stored relative to: the preshape's TCP when it names one,
    /// else the end effector's TCP.
    model::NodeIndex tcp() const { return tcp_; }
    /// The grasp centre point (the TCP when the end effector has none).
    model::NodeIndex gcp() const { return gcp_; }

    /// Applies the preshape, or opens every actor joint to its limit.
    void openHand(model::RobotData& data) const;
    /// Moves the hand (the data's base pose) so that node `node` is at `pose`.
    void placeNode(model::RobotData& data, model::NodeIndex node, const Pose& pose) const;
    /// True when the hand in `data` touches the object.
    bool touchesObject(const model::RobotData& data, collision::WorldScratch& scratch) const;

    /// Opens the hand and places it on a random surface point (see the file comment);
    /// `found` is false when backing off 1000 steps never freed the hand.
    Approach sample(model::RobotData& data, std::mt19937_64& random,
                    collision::WorldScratch& scratch) const;
    /// The hand's GCP at `surfacePoint` facing along -`normal`, turned by `angle` about its z
    /// axis, then backed off as sample() does (without the random retreat).
    Approach approachAt(model::RobotData& data, const Eigen::Vector3d& surfacePoint,
                        const Eigen::Vector3d& normal, double angle,
                        collision::WorldScratch& scratch) const;

  private:
    HandWorldPtr hand_;
    SurfaceNormalApproachSettings settings_;
    model::NodeIndex tcp_ = model::kNoIndex;
    model::NodeIndex gcp_ = model::kNoIndex;
    std::vector<model::NodeIndex> preshapeNodes_;
    Eigen::VectorXd preshapeValues_;
    std::vector<double> faceAreaCumulative_;
    std::vector<Eigen::Vector3d> faceNormals_; ///< outwardFaceNormals of the object
};

} // namespace simox::grasping
