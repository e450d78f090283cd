#pragma once
// What the grasp-planning panel does, without the GUI: an end effector of a robot and an object
// where they are (the object's collision model as the grasp target), the engine's planner
// (surface-normal approaches, closeActors, the config's grasp-quality measure, force closure
// required) run for N grasps with a time limit and a seed, and each planned grasp shown: the
// robot moved so that its TCP is at the grasp and its hand closed as planned, the contacts and
// friction cones drawn.

#include <VirtualRobot/VirtualRobot.h>

#include <simox/grasping/grasp.hpp>
#include <simox/grasping/grasp_planner.hpp>
#include <simox/model/robot_data.hpp>
#include <simox/plugin/config.hpp>
#include <simox/visualization/draw_list.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace simox::viewer
{

struct GraspPlanSettings
{
    /// Grasps wanted (> 0).
    std::size_t count = 10;
    /// Wall-clock seconds (> 0).
    double timeLimitSeconds = 10.0;
    std::uint64_t seed = 0;
    /// A preshape of the end effector; "" opens every actor joint to its limit.
    std::string preshape;
    /// Threads evaluating candidates (> 0).
    unsigned threads = 2;
    /// Grasps rated below this are rejected.
    double minQuality = 0.0;
};

struct GraspPlanOutcome
{
    /// False when the settings were refused (error says why); nothing was planned then.
    bool ran = false;
    std::string error;
    std::size_t wanted = 0;
    grasping::GraspPlannerStatistics stats;
    bool cancelled = false;
    /// "7 of 10 grasps in 412 ms (230 attempts)", or the error.
    std::string summary() const;
};

class GraspPlanningSession
{
  public:
    /// `robot`'s end effector `endEffector` grasps `object` (at their current poses). The grasp
    /// quality measure and the collision backend come from `config` (as `simox grasp plan`
    /// reads it). Throws simox::Exception for a null robot or object, an unknown end effector
    /// (naming the known ones), an object without a collision model, an unknown measure.
    GraspPlanningSession(VirtualRobot::RobotPtr robot, const std::string& endEffector,
                         VirtualRobot::SceneObjectPtr object, const plugin::Config& config);

    const VirtualRobot::RobotPtr& robot() const { return robot_; }
    const VirtualRobot::SceneObjectPtr& object() const { return object_; }
    const std::string& endEffector() const { return endEffector_; }
    /// The end effector's preshapes, in the file's order.
    std::vector<std::string> preshapes() const;
    /// The quality measure's name and friction coefficient (0 when it has none).
    std::string qualityMeasure() const;
    double mu() const;

    /// Plans with the settings from the robot's joint values in `start` (a copy of
    /// robot()->data() taken by the caller, so that the GUI may move the robot meanwhile),
    /// bounded by the time limit, or sooner when `cancel` turns true; `progress` gets the
    /// statistics after each attempt, from a planning thread. The planned grasps replace the
    /// earlier ones. Bad settings (count 0, a time limit <= 0 or not finite, 0 threads, an
    /// unknown preshape) give an outcome with the error, never an exception. Not to be called
    /// from two threads at once; the robot is not touched (grasps() changes when it returns).
    GraspPlanOutcome plan(const GraspPlanSettings& settings, const model::RobotData& start,
                          const std::atomic<bool>* cancel = nullptr,
                          std::function<void(const grasping::GraspPlannerStatistics&)> progress = {});

    /// The grasps of the last plan, in attempt order.
    const std::vector<grasping::Grasp>& grasps() const { return grasps_; }
    void clearGrasps() { grasps_.clear(); }

    /// Moves the robot so that its TCP is at grasp `index` on the object where it is now, with
    /// the hand's joints at the grasp's values. Throws simox::Exception for an index out of
    /// range.
    void showGrasp(std::size_t index) const;
    /// "Grasp 3 (2 of 10): quality 0.1234, force closure, 5 contacts". Throws as showGrasp.
    std::string describe(std::size_t index) const;
    /// Grasp `index`'s contacts on the object (points and friction cones of half-angle atan mu,
    /// out of the object) into `list`. Throws as showGrasp.
    void drawGrasp(std::size_t index, visualization::DrawList& list) const;

  private:
    const grasping::Grasp& at(std::size_t index) const;

    VirtualRobot::RobotPtr robot_;
    VirtualRobot::SceneObjectPtr object_;
    std::string endEffector_;
    std::shared_ptr<const grasping::GraspQualityMeasure> quality_;
    grasping::HandWorldPtr hand_;
    grasping::GraspObjectPtr graspObject_;
    std::vector<grasping::Grasp> grasps_;
};

} // namespace simox::viewer
