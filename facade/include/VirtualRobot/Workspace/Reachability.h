#pragma once
// The manual's reachability map (3.2.6): each cell counts the poses that fell into it, up to
// 255 (Simox's halving rule on overflow); isReachable(pose) is entry > 0.

#include <VirtualRobot/Workspace/WorkspaceRepresentation.h>

namespace VirtualRobot
{

class Reachability;
using ReachabilityPtr = std::shared_ptr<Reachability>;

class SIMOX_FACADE_EXPORT Reachability : public WorkspaceRepresentation
{
  public:
    explicit Reachability(RobotPtr robot);

    /// The grasps of `grasps` whose TCP pose for the object's current pose, G_obj * T^-1, is
    /// reachable (a new set with the same name, robot type and end effector).
    GraspSetPtr getReachableGrasps(GraspSetPtr grasps, ManipulationObjectPtr object) const;

  protected:
    simox::workspace::MapKind kind() const override { return simox::workspace::MapKind::Reachability; }
    void fill(const simox::workspace::FillRequest& request) override;
};

} // namespace VirtualRobot
