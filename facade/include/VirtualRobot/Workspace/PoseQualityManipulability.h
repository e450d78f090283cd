#pragma once
// The manual's manipulability measure (spec simox-algorithms.md 1.9): Yoshikawa's product of the
// singular values or their min/max ratio (the default) of the TCP-frame Jacobian, position rows
// in m/rad and rotation rows times 0.15, optionally penalised near joint limits.

#include <VirtualRobot/VirtualRobot.h>
#include <VirtualRobot/export.h>

#include <simox/workspace/manipulability.hpp>

#include <memory>
#include <string>

namespace VirtualRobot
{

class PoseQualityManipulability;
using PoseQualityManipulabilityPtr = std::shared_ptr<PoseQualityManipulability>;

class SIMOX_FACADE_EXPORT PoseQualityManipulability
{
  public:
    enum ManipulabilityIndexType
    {
        eMultiplySV, ///< prod sigma_i (Yoshikawa)
        eMinMaxRatio ///< sigma_min / sigma_max
    };

    explicit PoseQualityManipulability(RobotNodeSetPtr rns, ManipulabilityIndexType i = eMinMaxRatio);
    virtual ~PoseQualityManipulability();

    /// The measure at the robot's current configuration.
    virtual float getPoseQuality();
    /// The directional measure |J^T d| (world-frame Jacobian, d 3- or 6-dimensional).
    virtual float getPoseQuality(const Eigen::VectorXf& direction);
    float getManipulability(ManipulabilityIndexType i, int considerFirstSV = -1);
    Eigen::VectorXf getSingularValues();

    void penalizeJointLimits(bool enable, float k = 50.0f);
    void setPenalizeRotationFactor(float f) { options_.penalizeRotationFactor = f; }
    void considerFirstSV(int k) { options_.considerFirstSV = k; }
    bool consideringJointLimits() const { return options_.penalizeJointLimits; }
    virtual std::string getName() const { return "PoseQualityManipulability"; }

    RobotNodeSetPtr getRobotNodeSet() const { return rns_; }
    /// The engine's options (what the fill evaluates).
    const simox::workspace::ManipulabilityOptions& options() const { return options_; }

  protected:
    RobotNodeSetPtr rns_;
    simox::workspace::ManipulabilityOptions options_;
};

} // namespace VirtualRobot
