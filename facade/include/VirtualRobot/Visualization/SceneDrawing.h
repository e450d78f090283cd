#pragma once
// Drawing the manual's objects (robots, obstacles, scenes, grasps, contacts) into a DrawList: the
// facade's part of the drawing, over the engine's (model, data) drawing
// (<simox/visualization/model_drawing.hpp>). Same namespace, so callers read alike.

#include <VirtualRobot/export.h>
#include <VirtualRobot/EndEffector/EndEffector.h>
#include <VirtualRobot/SceneObject.h>
#include <VirtualRobot/VirtualRobot.h>
#include <simox/visualization/draw_list.hpp>
#include <simox/visualization/model_drawing.hpp>

#include <vector>

namespace simox::visualization
{

/// The robot at its current joint values (its model at its RobotData, under its own name): one
/// mesh item per node that has geometry for the mode, named "<robot>/<node>", plus frames.
SIMOX_FACADE_EXPORT void addRobot(DrawList& list, const VirtualRobot::Robot& robot,
                                const DrawOptions& options = {});

/// An obstacle or manipulation object at its global pose.
SIMOX_FACADE_EXPORT void addSceneObject(DrawList& list, const VirtualRobot::SceneObject& object,
                                      const DrawOptions& options = {});

/// Every robot, obstacle and manipulation object of the scene.
SIMOX_FACADE_EXPORT void addScene(DrawList& list, const VirtualRobot::Scene& scene,
                                const DrawOptions& options = {});

/// The TCP frame of each grasp of `grasps` for an object at `objectPose` (global, mm).
SIMOX_FACADE_EXPORT void addGraspFrames(DrawList& list, const VirtualRobot::GraspSet& grasps,
                                      const Eigen::Matrix4f& objectPose, double frameLength = 30.0);

/// The end effector's meshes as they would be when its TCP is at `grasp` on an object at
/// `objectPose` (the hand drawn at the grasp), using the grasp's preshape when the end effector
/// has it. The robot is not changed: the meshes are placed from a clone.
SIMOX_FACADE_EXPORT void addHandAtGrasp(DrawList& list, const VirtualRobot::EndEffector& eef,
                                      const VirtualRobot::Grasp& grasp,
                                      const Eigen::Matrix4f& objectPose,
                                      const DrawOptions& options = {});

/// Contact points as spheres (at the contact on the object) with the approach direction as a line.
SIMOX_FACADE_EXPORT void
addContacts(DrawList& list, const std::vector<VirtualRobot::EndEffector::ContactInfo>& contacts,
            double radius = 4.0, const geometry::Color& color = {1.0f, 0.1f, 0.1f, 1.0f});

/// The friction cone at each contact: the forces the finger can apply, half-angle atan(mu) about
/// its approach direction, drawn from the contact point out of the object, `length` mm long, as
/// `generators` side lines and a rim. Throws simox::Exception for mu < 0, length <= 0 or fewer
/// than 3 generators.
SIMOX_FACADE_EXPORT void
addFrictionCones(DrawList& list, const std::vector<VirtualRobot::EndEffector::ContactInfo>& contacts,
                 double mu = 0.35, double length = 25.0, int generators = 8,
                 const geometry::Color& color = {0.95f, 0.6f, 0.1f, 1.0f});

} // namespace simox::visualization
