#pragma once

#include <VirtualRobot/export.h>

#include <ostream>
#include <string>

namespace GraspStudio
{

/// What a plan() did (Simox's GraspPlannerEvaluation).
struct SIMOX_FACADE_EXPORT GraspPlannerEvaluation
{
    int nrGraspsGenerated = 0;
    int nrGraspsValid = 0;
    int nrGraspsInvalidCollision = 0; ///< no free approach, or the hand touched an obstacle
    int nrGraspsInvalidContacts = 0;
    int nrGraspsInvalidFC = 0;
    int nrGraspsInvalidQuality = 0;
    /// Wall-clock time of the plan, and per generated grasp (ms).
    float timeMs = 0.0f;
    float timePerGraspMs = 0.0f;

    std::string toString() const;
    void print() const;
};

} // namespace GraspStudio
