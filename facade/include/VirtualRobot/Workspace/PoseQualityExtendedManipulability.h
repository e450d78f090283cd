#pragma once
// The extended, joint-limit-weighted measure (Vahrenkamp et al.; spec 1.9): the Jacobian's
// entries weighted per direction quadrant by the joints' gradient-based limit weights, the
// minimum over the 64 quadrants. Obstacle (self-distance) weighting is not implemented.

#include <VirtualRobot/Workspace/PoseQualityManipulability.h>

namespace VirtualRobot
{

class PoseQualityExtendedManipulability;
using PoseQualityExtendedManipulabilityPtr = std::shared_ptr<PoseQualityExtendedManipulability>;

class SIMOX_FACADE_EXPORT PoseQualityExtendedManipulability : public PoseQualityManipulability
{
  public:
    explicit PoseQualityExtendedManipulability(RobotNodeSetPtr rns, ManipulabilityIndexType i = eMinMaxRatio);
    std::string getName() const override { return "PoseQualityExtendedManipulability_JLWeightsQuadrants"; }
};

} // namespace VirtualRobot
