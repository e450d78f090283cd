#pragma once
// How the viewer draws the loaded model (the View menu and the grasp panel).

#include <VirtualRobot/Visualization/SceneDrawing.h>

namespace simox::viewer
{

struct ViewSettings
{
    /// Which grasp sets to draw.
    static constexpr int kNoGraspSets = -2;
    static constexpr int kAllGraspSets = -1;

    /// Full / Collision / CollisionData and the frames.
    simox::visualization::DrawOptions drawing;
    /// kNoGraspSets, kAllGraspSets, or an index into LoadedModel::graspSets().
    int graspSet = kNoGraspSets;
    /// Draw the end effector at each grasp, not only the TCP frame.
    bool showHand = false;
};

} // namespace simox::viewer
