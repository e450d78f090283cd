#pragma once
// Saba::BiRrt (spec/simox-algorithms.md 2.3) over the engine's "birrt" planner.

#include <MotionPlanning/Planner/Rrt.h>

namespace Saba
{

class SIMOX_FACADE_EXPORT BiRrt : public MotionPlanner
{
  public:
    BiRrt(CSpaceSampledPtr cspace, Rrt::RrtMethod modeA = Rrt::eConnect,
          Rrt::RrtMethod modeB = Rrt::eConnect);

    bool plan(bool quiet = false) override;
    /// The start tree and the goal tree of the last plan().
    CSpaceTreePtr getTree() const;
    CSpaceTreePtr getTree2() const;

  protected:
    BiRrt(CSpaceSampledPtr cspace, std::shared_ptr<simox::planning::Planner> planner);
};

} // namespace Saba
