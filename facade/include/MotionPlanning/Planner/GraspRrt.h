#pragma once
// Saba::GraspRrt, integrated grasp and motion planning (spec/simox-algorithms.md 2.5, the
// manual's 4.3): an RRT from the start that tries grasp hypotheses from its nodes near the
// object; no goal configuration and no grasps are needed. Over the engine's
// simox::planning::GraspRrt with the robot side in simox::planning::RobotGraspEvaluator.

#include <MotionPlanning/Planner/MotionPlanner.h>

#include <GraspPlanning/GraspStudio.h>
#include <VirtualRobot/EndEffector/EndEffector.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <memory>
#include <vector>

namespace simox::planning
{
class RobotGraspEvaluator;
class GraspGoal;
} // namespace simox::planning

namespace Saba
{

class SIMOX_FACADE_EXPORT GraspRrt : public MotionPlanner
{
  public:
    EIGEN_MAKE_ALIGNED_OPERATOR_NEW

    /// One graspable pose found while planning (Simox's GraspInfo).
    struct GraspInfo
    {
        EIGEN_MAKE_ALIGNED_OPERATOR_NEW
        /// The object's pose in the TCP's frame.
        Eigen::Matrix4f handToObjectTransform = Eigen::Matrix4f::Identity();
        /// The tree node at the grasp (getTree()'s numbering).
        int rrtNodeId = -1;
        float graspScore = 0.0f;
        /// Grasp centre to object (mm) before closing.
        float distanceToObject = 0.0f;
        /// The contacts on the object after closing the hand.
        std::vector<VirtualRobot::EndEffector::ContactInfo> contacts;
    };
    using GraspInfoVector = std::vector<GraspInfo, Eigen::aligned_allocator<GraspInfo>>;

    /// `eef` must belong to the CSpace's robot; `object` is the object to grasp, rated by
    /// `measure` (built for that object). The fingers close against the object and
    /// `graspCollisionObjects` (Simox: "the target object is handled explicitly and need not be
    /// part of these"); only contacts on the object count. `probabGraspHypothesis` outside
    /// (0, 1) becomes 0.1. Throws VirtualRobotException for a null argument, an end effector of
    /// another robot, an object without a collision model or a measure for another object.
    GraspRrt(CSpaceSampledPtr cspace, VirtualRobot::EndEffectorPtr eef,
             VirtualRobot::SceneObjectPtr object, GraspStudio::BasicGraspQualityMeasurePtr measure,
             VirtualRobot::SceneObjectSetPtr graspCollisionObjects = {},
             float probabGraspHypothesis = 0.1f, float graspQualityMinScore = 0.01f);
    ~GraspRrt() override;

    /// GraspRrt samples its goals while planning: false (Simox threw).
    bool setGoal(const Eigen::VectorXf& config) override;
    /// Plans until a grasp with at least the minimum score and force closure is reached; the
    /// solution ends at that grasp's configuration (hand as in the robot: closing is only
    /// simulated for the rating).
    bool plan(bool quiet = false) override;
    void reset() override;

    /// Every graspable pose (score > 0) of the last plan(), in the order found.
    void getGraspInfoResult(GraspInfoVector& storeGraspInfo) const;
    bool getGraspInfoResult(int index, GraspInfo& storeGraspInfo) const;
    int getNrOfGraspInfoResults() const { return static_cast<int>(grasps_.size()); }
    /// The grasp the solution ends at; false before a solution.
    bool getSolutionGrasp(GraspInfo& storeGraspInfo) const;

    /// Fewer contacts on the object score 0 (default 3).
    void setMinGraspContacts(int nr);
    /// The tree of the last plan().
    CSpaceTreePtr getTree() const;
    /// Grasp hypotheses tried in the last plan().
    unsigned int getNrOfGraspHypotheses() const;

  protected:
    simox::planning::ProblemDefinition problem() const override;
    bool needsGoal() const override { return false; }

  private:
    VirtualRobot::EndEffectorPtr eef_;
    VirtualRobot::SceneObjectPtr object_;
    GraspStudio::BasicGraspQualityMeasurePtr measure_;
    std::vector<VirtualRobot::SceneObjectPtr> closeAgainst_;
    float minScore_;
    int minContacts_ = 3;
    mutable std::shared_ptr<simox::planning::RobotGraspEvaluator> evaluator_;
    mutable std::shared_ptr<simox::planning::GraspGoal> goal_;
    GraspInfoVector grasps_;
    int solutionGrasp_ = -1;
};

using GraspRrtPtr = std::shared_ptr<GraspRrt>;

} // namespace Saba
