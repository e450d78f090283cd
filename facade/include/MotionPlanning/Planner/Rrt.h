#pragma once
// Saba::Rrt (spec/simox-algorithms.md 2.2) over the engine's "rrt" planner.

#include <MotionPlanning/Planner/MotionPlanner.h>

namespace Saba
{

class SIMOX_FACADE_EXPORT Rrt : public MotionPlanner
{
  public:
    enum RrtMethod
    {
        eExtend,
        eConnect,
        eConnectCompletePath
    };

    /// `probabilityExtendToGoal` is clamped as Simox does (<= 0 becomes 0.1, >= 1 becomes 0.9);
    /// `samplingSize` <= 0 takes the CSpaceSampled's sampling size (0.1 for a plain CSpace).
    Rrt(CSpaceSampledPtr cspace, RrtMethod mode = eConnect, float probabilityExtendToGoal = 0.1f,
        float samplingSize = -1.0f);

    bool plan(bool quiet = false) override;
    /// The tree of the last plan().
    CSpaceTreePtr getTree() const;

    static std::string methodName(RrtMethod mode);
};

} // namespace Saba
